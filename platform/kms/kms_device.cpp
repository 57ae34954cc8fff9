// kms_device.cpp: the pure DRM device choice (see kms_device.h). No libdrm here.
#include "kms/kms_device.h"

#include <algorithm>

namespace pl {

bool drm_device_matches(const DrmDeviceInfo& device, const std::string& name) {
    if (name.empty()) return false;
    if (device.node == name) return true;
    return std::find(device.aliases.begin(), device.aliases.end(), name) != device.aliases.end();
}

static std::string describe(const std::vector<DrmDeviceInfo>& devices) {
    if (devices.empty()) return "no DRM devices found (is the KMS driver loaded, e.g. dtoverlay=vc4-kms-v3d?)";
    std::string out = "found:";
    for (const DrmDeviceInfo& d : devices) {
        out += " " + d.node + " (" + (d.bus_path.empty() ? "unknown bus" : d.bus_path) + ", ";
        out += d.has_kms ? std::to_string(d.connected_connectors) + " connected" : "no KMS";
        out += ")";
    }
    return out;
}

bool choose_drm_device(std::vector<DrmDeviceInfo> devices, const std::string& configured,
                       DrmDeviceInfo* chosen, std::string* error) {
    // Bus path first; node name only breaks ties between devices with no bus information.
    std::stable_sort(devices.begin(), devices.end(), [](const DrmDeviceInfo& a, const DrmDeviceInfo& b) {
        if (a.bus_path != b.bus_path) return a.bus_path < b.bus_path;
        return a.node < b.node;
    });
    if (!configured.empty()) {
        for (const DrmDeviceInfo& d : devices) {
            if (!drm_device_matches(d, configured)) continue;
            if (!d.has_kms) {
                if (error) *error = "DRM device " + configured + " has no KMS (a render-only GPU?); " + describe(devices);
                return false;
            }
            if (d.connected_connectors == 0) {
                if (error) *error = "DRM device " + configured + " has no connected monitor; " + describe(devices);
                return false;
            }
            *chosen = d;
            return true;
        }
        if (error) *error = "DRM device " + configured + " not found; " + describe(devices);
        return false;
    }
    for (const DrmDeviceInfo& d : devices) {
        if (d.has_kms && d.connected_connectors > 0) {
            *chosen = d;
            return true;
        }
    }
    if (error) *error = "no DRM device with KMS and a connected monitor; " + describe(devices);
    return false;
}

} // namespace pl
