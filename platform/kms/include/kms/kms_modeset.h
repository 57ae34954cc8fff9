// kms_modeset.h: connector, mode, CRTC and plane choice as pure functions over plain lists, so
// the kiosk's choices are tested on fake data. kms_modeset_drm.h turns real libdrm objects into
// these lists and does the atomic (or legacy) modeset. The constants mirror the kernel's uapi
// (drm_mode.h), which is ABI and never changes, so this file needs no libdrm.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pl {

// From drm_mode.h.
inline constexpr uint32_t kDrmModeTypePreferred = 1u << 3;
inline constexpr uint32_t kDrmModeFlagInterlace = 1u << 4;
inline constexpr uint32_t kDrmModeFlagDblscan = 1u << 5;
inline constexpr uint32_t kDrmPlaneTypeOverlay = 0, kDrmPlaneTypePrimary = 1, kDrmPlaneTypeCursor = 2;

struct ModeInfo {
    int width = 0, height = 0;
    uint32_t clock_khz = 0;
    int htotal = 0, vtotal = 0;
    int vscan = 0;      // lines scanned per line, 0 or 1 = normal
    uint32_t flags = 0; // DRM_MODE_FLAG_*
    uint32_t type = 0;  // DRM_MODE_TYPE_*
};

// Refresh rate in Hz the way the kernel computes it (drm_mode_vrefresh), 0 if the timings are empty.
double mode_refresh_hz(const ModeInfo& mode);
std::string describe_mode(const ModeInfo& mode); // "1920x1080@60.00"

// A configured mode: "1920x1080" or "1920x1080@60" (refresh may have decimals, "@59.94").
struct ModeRequest {
    int width = 0, height = 0; // 0 = no request: the preferred mode
    double refresh_hz = 0;     // 0 = any refresh
    bool empty() const { return width == 0; }
};
bool parse_mode_request(std::string_view text, ModeRequest* request, std::string* error);

// The configured mode if given (the refresh nearest the request, within 1 Hz so "@60" finds
// 59.94), else the preferred mode, else the largest (then the fastest; progressive first).
bool choose_mode(const std::vector<ModeInfo>& modes, const ModeRequest& request, size_t* index,
                 std::string* error);

struct ConnectorInfo {
    uint32_t id = 0;
    uint32_t type = 0;    // DRM_MODE_CONNECTOR_*
    uint32_t type_id = 0; // 1 for HDMI-A-1
    bool connected = false;
    std::vector<ModeInfo> modes;
    uint32_t encoder_id = 0;           // encoder currently driving it, 0 = none
    std::vector<uint32_t> encoder_ids; // encoders it can use
};

// The kernel's names (drm_connector_enum_list): "HDMI-A", "DSI", "Composite", ...
const char* connector_type_name(uint32_t type);
std::string connector_name(uint32_t type, uint32_t type_id); // "HDMI-A-1"
// "HDMI-A-1" -> type 11, type_id 1. Fails on an unknown type name or a missing/bad number.
bool parse_connector_name(std::string_view text, uint32_t* type, uint32_t* type_id, std::string* error);

// The configured connector (by name), else the first connected one. A configured connector
// that exists but is disconnected is an error naming it.
bool choose_connector(const std::vector<ConnectorInfo>& connectors, const std::string& configured,
                      size_t* index, std::string* error);

struct EncoderInfo {
    uint32_t id = 0;
    uint32_t crtc_id = 0;        // CRTC it drives now, 0 = none
    uint32_t possible_crtcs = 0; // bit i = the i-th CRTC of the resources
};

// The CRTC for the connector: the one its current encoder already drives (no needless modeset
// of another pipe), else the first CRTC any of its encoders can drive. crtc_ids is the
// resources' CRTC list, whose order defines the possible_crtcs bits.
bool choose_crtc(const ConnectorInfo& connector, const std::vector<EncoderInfo>& encoders,
                 const std::vector<uint32_t>& crtc_ids, uint32_t* crtc_id, int* crtc_index,
                 std::string* error);

struct PlaneInfo {
    uint32_t id = 0;
    uint32_t type = 0; // DRM_PLANE_TYPE_*, from the "type" property
    uint32_t possible_crtcs = 0;
    std::vector<uint32_t> formats; // fourcc codes
};

// The primary plane that can be on CRTC crtc_index and scan out `format` (for atomic).
bool choose_primary_plane(const std::vector<PlaneInfo>& planes, int crtc_index, uint32_t format,
                          uint32_t* plane_id, std::string* error);

// Atomic properties are found by name on each object.
struct NamedProperty {
    std::string name;
    uint32_t id = 0;
};
// 0 when the object has no property of that name.
uint32_t find_property_id(const std::vector<NamedProperty>& properties, std::string_view name);

} // namespace pl
