// kms_modeset.cpp: the pure connector / mode / CRTC / plane choice (see kms_modeset.h).
#include "kms/kms_modeset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace pl {

double mode_refresh_hz(const ModeInfo& mode) {
    if (mode.htotal <= 0 || mode.vtotal <= 0) return 0.0;
    double num = static_cast<double>(mode.clock_khz) * 1000.0;
    double den = static_cast<double>(mode.htotal) * static_cast<double>(mode.vtotal);
    if (mode.flags & kDrmModeFlagInterlace) num *= 2.0;
    if (mode.flags & kDrmModeFlagDblscan) den *= 2.0;
    if (mode.vscan > 1) den *= mode.vscan;
    return num / den;
}

std::string describe_mode(const ModeInfo& mode) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%dx%d%s@%.2f", mode.width, mode.height,
                  (mode.flags & kDrmModeFlagInterlace) ? "i" : "", mode_refresh_hz(mode));
    return buf;
}

static bool parse_int(std::string_view text, int* out) {
    if (text.empty()) return false;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, *out);
    return ec == std::errc() && ptr == end;
}

bool parse_mode_request(std::string_view text, ModeRequest* request, std::string* error) {
    *request = {};
    if (text.empty()) return true;
    auto fail = [&](const char* why) {
        if (error) *error = "mode \"" + std::string(text) + "\": " + why + " (expected WxH or WxH@Hz, e.g. 1920x1080@60)";
        return false;
    };
    size_t x = text.find('x');
    if (x == std::string_view::npos) return fail("no 'x' between width and height");
    size_t at = text.find('@', x);
    std::string_view w = text.substr(0, x);
    std::string_view h = text.substr(x + 1, at == std::string_view::npos ? std::string_view::npos : at - x - 1);
    int width = 0, height = 0;
    if (!parse_int(w, &width) || !parse_int(h, &height)) return fail("width and height must be whole numbers");
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384) return fail("width and height must be 1..16384");
    double hz = 0;
    if (at != std::string_view::npos) {
        std::string rate(text.substr(at + 1));
        if (rate.empty()) return fail("nothing after '@'");
        char* end = nullptr;
        hz = std::strtod(rate.c_str(), &end);
        if (end != rate.c_str() + rate.size() || !std::isfinite(hz)) return fail("refresh must be a number");
        if (hz <= 0 || hz > 1000) return fail("refresh must be in 0..1000 Hz");
    }
    request->width = width;
    request->height = height;
    request->refresh_hz = hz;
    return true;
}

static bool interlaced(const ModeInfo& m) { return (m.flags & kDrmModeFlagInterlace) != 0; }

// Strict ordering for the "best of these" choice: progressive, then larger, then faster.
static bool better_mode(const ModeInfo& a, const ModeInfo& b) {
    if (interlaced(a) != interlaced(b)) return !interlaced(a);
    long area_a = static_cast<long>(a.width) * a.height, area_b = static_cast<long>(b.width) * b.height;
    if (area_a != area_b) return area_a > area_b;
    return mode_refresh_hz(a) > mode_refresh_hz(b) + 1e-9;
}

static std::string list_modes(const std::vector<ModeInfo>& modes) {
    std::string out;
    for (const ModeInfo& m : modes) out += (out.empty() ? "" : ", ") + describe_mode(m);
    return out;
}

bool choose_mode(const std::vector<ModeInfo>& modes, const ModeRequest& request, size_t* index,
                 std::string* error) {
    if (modes.empty()) {
        if (error) *error = "the connector offers no modes";
        return false;
    }
    if (request.empty()) {
        for (size_t i = 0; i < modes.size(); ++i) {
            if (modes[i].type & kDrmModeTypePreferred) {
                *index = i;
                return true;
            }
        }
        size_t best = 0;
        for (size_t i = 1; i < modes.size(); ++i)
            if (better_mode(modes[i], modes[best])) best = i;
        *index = best;
        return true;
    }
    // Among the modes of the requested size (and within 1 Hz of a requested refresh):
    // progressive first, then the nearest refresh, or without a refresh the preferred mode,
    // then the fastest.
    bool found = false;
    size_t best = 0;
    auto refresh_ok = [&](const ModeInfo& m) {
        return request.refresh_hz <= 0 || std::fabs(mode_refresh_hz(m) - request.refresh_hz) <= 1.0;
    };
    auto better = [&](const ModeInfo& m, const ModeInfo& b) {
        if (interlaced(m) != interlaced(b)) return !interlaced(m);
        if (request.refresh_hz > 0) {
            return std::fabs(mode_refresh_hz(m) - request.refresh_hz) <
                   std::fabs(mode_refresh_hz(b) - request.refresh_hz) - 1e-9;
        }
        bool pm = (m.type & kDrmModeTypePreferred) != 0, pb = (b.type & kDrmModeTypePreferred) != 0;
        if (pm != pb) return pm;
        return mode_refresh_hz(m) > mode_refresh_hz(b) + 1e-9;
    };
    for (size_t i = 0; i < modes.size(); ++i) {
        const ModeInfo& m = modes[i];
        if (m.width != request.width || m.height != request.height || !refresh_ok(m)) continue;
        if (!found || better(m, modes[best])) best = i;
        found = true;
    }
    char want[64];
    if (request.refresh_hz > 0)
        std::snprintf(want, sizeof want, "%dx%d@%g", request.width, request.height, request.refresh_hz);
    else
        std::snprintf(want, sizeof want, "%dx%d", request.width, request.height);
    if (!found) {
        if (error) *error = std::string("mode ") + want + " is not offered; modes: " + list_modes(modes);
        return false;
    }
    *index = best;
    return true;
}

namespace {
struct TypeName {
    uint32_t type;
    const char* name;
};
// drivers/gpu/drm/drm_connector.c, drm_connector_enum_list.
constexpr TypeName kConnectorTypes[] = {
    {0, "Unknown"}, {1, "VGA"},        {2, "DVI-I"},    {3, "DVI-D"},  {4, "DVI-A"},   {5, "Composite"},
    {6, "SVIDEO"},  {7, "LVDS"},       {8, "Component"}, {9, "DIN"},   {10, "DP"},     {11, "HDMI-A"},
    {12, "HDMI-B"}, {13, "TV"},        {14, "eDP"},     {15, "Virtual"}, {16, "DSI"},  {17, "DPI"},
    {18, "Writeback"}, {19, "SPI"},    {20, "USB"},
};
} // namespace

const char* connector_type_name(uint32_t type) {
    for (const TypeName& t : kConnectorTypes)
        if (t.type == type) return t.name;
    return "Unknown";
}

std::string connector_name(uint32_t type, uint32_t type_id) {
    return std::string(connector_type_name(type)) + "-" + std::to_string(type_id);
}

bool parse_connector_name(std::string_view text, uint32_t* type, uint32_t* type_id, std::string* error) {
    size_t dash = text.rfind('-');
    int id = 0;
    if (dash == std::string_view::npos || !parse_int(text.substr(dash + 1), &id) || id <= 0) {
        if (error) *error = "connector \"" + std::string(text) + "\": expected TYPE-N, e.g. HDMI-A-1";
        return false;
    }
    std::string_view type_part = text.substr(0, dash);
    for (const TypeName& t : kConnectorTypes) {
        if (type_part == t.name) {
            *type = t.type;
            *type_id = static_cast<uint32_t>(id);
            return true;
        }
    }
    if (error) {
        std::string names;
        for (const TypeName& t : kConnectorTypes) names += (names.empty() ? "" : ", ") + std::string(t.name);
        *error = "connector \"" + std::string(text) + "\": unknown type \"" + std::string(type_part) + "\" (known: " + names + ")";
    }
    return false;
}

static std::string list_connectors(const std::vector<ConnectorInfo>& connectors) {
    if (connectors.empty()) return "none";
    std::string out;
    for (const ConnectorInfo& c : connectors)
        out += (out.empty() ? "" : ", ") + connector_name(c.type, c.type_id) +
               (c.connected ? " (connected)" : " (disconnected)");
    return out;
}

bool choose_connector(const std::vector<ConnectorInfo>& connectors, const std::string& configured,
                      size_t* index, std::string* error) {
    if (!configured.empty()) {
        uint32_t type = 0, type_id = 0;
        if (!parse_connector_name(configured, &type, &type_id, error)) return false;
        for (size_t i = 0; i < connectors.size(); ++i) {
            const ConnectorInfo& c = connectors[i];
            if (c.type != type || c.type_id != type_id) continue;
            if (!c.connected) {
                if (error) *error = "connector " + configured + " has no monitor connected; connectors: " + list_connectors(connectors);
                return false;
            }
            if (c.modes.empty()) {
                if (error) *error = "connector " + configured + " is connected but offers no modes (no EDID?)";
                return false;
            }
            *index = i;
            return true;
        }
        if (error) *error = "connector " + configured + " does not exist; connectors: " + list_connectors(connectors);
        return false;
    }
    for (size_t i = 0; i < connectors.size(); ++i) {
        if (connectors[i].connected && !connectors[i].modes.empty()) {
            *index = i;
            return true;
        }
    }
    if (error) *error = "no connected connector with modes; connectors: " + list_connectors(connectors);
    return false;
}

bool choose_crtc(const ConnectorInfo& connector, const std::vector<EncoderInfo>& encoders,
                 const std::vector<uint32_t>& crtc_ids, uint32_t* crtc_id, int* crtc_index,
                 std::string* error) {
    auto find_encoder = [&](uint32_t id) -> const EncoderInfo* {
        for (const EncoderInfo& e : encoders)
            if (e.id == id) return &e;
        return nullptr;
    };
    if (const EncoderInfo* current = find_encoder(connector.encoder_id); current && current->crtc_id != 0) {
        for (size_t i = 0; i < crtc_ids.size(); ++i) {
            if (crtc_ids[i] == current->crtc_id) {
                *crtc_id = crtc_ids[i];
                *crtc_index = static_cast<int>(i);
                return true;
            }
        }
    }
    for (uint32_t encoder_id : connector.encoder_ids) {
        const EncoderInfo* e = find_encoder(encoder_id);
        if (!e) continue;
        for (size_t i = 0; i < crtc_ids.size() && i < 32; ++i) {
            if (e->possible_crtcs & (1u << i)) {
                *crtc_id = crtc_ids[i];
                *crtc_index = static_cast<int>(i);
                return true;
            }
        }
    }
    if (error) *error = "no CRTC can drive connector " + connector_name(connector.type, connector.type_id);
    return false;
}

bool choose_primary_plane(const std::vector<PlaneInfo>& planes, int crtc_index, uint32_t format,
                          uint32_t* plane_id, std::string* error) {
    if (crtc_index < 0 || crtc_index >= 32) {
        if (error) *error = "bad CRTC index " + std::to_string(crtc_index);
        return false;
    }
    for (const PlaneInfo& p : planes) {
        if (p.type != kDrmPlaneTypePrimary || !(p.possible_crtcs & (1u << crtc_index))) continue;
        if (std::find(p.formats.begin(), p.formats.end(), format) == p.formats.end()) continue;
        *plane_id = p.id;
        return true;
    }
    if (error) *error = "no primary plane for CRTC index " + std::to_string(crtc_index) + " scans out the framebuffer format";
    return false;
}

uint32_t find_property_id(const std::vector<NamedProperty>& properties, std::string_view name) {
    for (const NamedProperty& p : properties)
        if (p.name == name) return p.id;
    return 0;
}

} // namespace pl
