// kms_modeset_drm.h: the libdrm side of mode setting. Reads connectors / encoders / planes into
// the plain lists of kms_modeset.h, lets those pure functions choose, then sets the mode with an
// atomic commit (TEST_ONLY first, then ALLOW_MODESET) or, when the driver or the test refuses,
// with legacy drmModeSetCrtc / drmModePageFlip. Saves the CRTC it found so the console comes
// back on exit.
#pragma once
#include <xf86drmMode.h>

#include <cstdint>
#include <string>
#include <vector>

#include "kms/kms_modeset.h"

namespace pl {

struct KmsOutput {
    int fd = -1; // not owned
    bool atomic = false;
    uint32_t connector_id = 0, crtc_id = 0, plane_id = 0;
    int crtc_index = -1;
    std::string connector_name; // "HDMI-A-1"
    drmModeModeInfo mode{};     // the mode driven now
    uint32_t mode_blob = 0;     // atomic MODE_ID blob of `mode`, 0 until the first commit
    bool mode_changed = true;   // the next commit must be a full modeset
    bool screen_touched = false; // a modeset happened: kms_output_close restores the saved CRTC
    struct {
        uint32_t crtc_id = 0;
    } connector_prop;
    struct {
        uint32_t mode_id = 0, active = 0;
    } crtc_prop;
    struct {
        uint32_t fb_id = 0, crtc_id = 0, src_x = 0, src_y = 0, src_w = 0, src_h = 0;
        uint32_t crtc_x = 0, crtc_y = 0, crtc_w = 0, crtc_h = 0;
    } plane_prop;
    drmModeCrtc* saved_crtc = nullptr; // as found at start, restored by kms_output_close
};

ModeInfo mode_info_from_drm(const drmModeModeInfo& mode);

// One connector as the pure functions see it, with its raw modes (same order as info->modes).
// force_probe: drmModeGetConnector (probes the monitor, reads EDID) instead of the cached state.
bool kms_read_connector(int fd, uint32_t connector_id, bool force_probe, ConnectorInfo* info,
                        std::vector<drmModeModeInfo>* raw_modes);

// Chooses connector, mode, CRTC and (for atomic) primary plane; does not touch the screen yet.
// PANOLIGHT_KMS_LEGACY=1 in the environment forces the legacy path.
bool kms_output_open(int fd, const std::string& connector, const ModeRequest& mode, KmsOutput* out,
                     std::string* error);
// Replaces the mode (a monitor came back); the next kms_output_modeset applies it.
void kms_output_set_mode(KmsOutput* out, const drmModeModeInfo& mode);
// Shows framebuffer fb_id (width x height) with a full, blocking modeset.
bool kms_output_modeset(KmsOutput* out, uint32_t fb_id, uint32_t width, uint32_t height, std::string* error);
// Queues a flip to fb_id at the next vblank with an event carrying user_data. 0 or an errno.
int kms_output_queue_flip(KmsOutput* out, uint32_t fb_id, void* user_data);
// Puts the saved CRTC back (the console) and frees what kms_output_open made.
void kms_output_close(KmsOutput* out);

} // namespace pl
