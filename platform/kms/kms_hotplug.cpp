// kms_hotplug.cpp: the pure hotplug decisions (see kms_hotplug.h).
#include "kms/kms_hotplug.h"

#include <cmath>

namespace pl {

HotplugAction hotplug_action(bool was_connected, bool now_connected, bool current_mode_offered) {
    if (!now_connected) return was_connected ? HotplugAction::lost : HotplugAction::none;
    if (!was_connected) return HotplugAction::modeset;
    // Still connected, but a different monitor may have been plugged in between two probes.
    return current_mode_offered ? HotplugAction::none : HotplugAction::modeset;
}

bool mode_offered(const std::vector<ModeInfo>& modes, const ModeInfo& current) {
    for (const ModeInfo& m : modes) {
        if (m.width == current.width && m.height == current.height && m.clock_khz == current.clock_khz &&
            m.htotal == current.htotal && m.vtotal == current.vtotal &&
            (m.flags & kDrmModeFlagInterlace) == (current.flags & kDrmModeFlagInterlace))
            return true;
    }
    return false;
}

bool choose_mode_after_hotplug(const std::vector<ModeInfo>& modes, const ModeRequest& request,
                               int surface_width, int surface_height, size_t* index, std::string* error) {
    ModeRequest same_size = request;
    if (request.empty()) {
        size_t preferred = 0;
        if (choose_mode(modes, request, &preferred, nullptr) && modes[preferred].width == surface_width &&
            modes[preferred].height == surface_height) {
            *index = preferred;
            return true;
        }
        same_size.width = surface_width;
        same_size.height = surface_height;
    } else if (request.width != surface_width || request.height != surface_height) {
        if (error) *error = "configured mode does not match the surface size";
        return false;
    }
    std::string why;
    if (choose_mode(modes, same_size, index, &why)) return true;
    if (error)
        *error = "the monitor came back without a " + std::to_string(surface_width) + "x" +
                 std::to_string(surface_height) + " mode (" + why + "); restart to use its new mode";
    return false;
}

} // namespace pl
