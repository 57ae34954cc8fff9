// kms_device.h: which DRM device the kiosk drives. The choice is a pure function over a list of
// probed devices so that it is tested without hardware; probe_drm_devices() fills that list.
// Deterministic on purpose: card numbers (card0, card1) swap between boots on a Pi 4 (vc4 and
// v3d probe in either order), so devices are ordered by bus path, never by card number.
#pragma once
#include <string>
#include <vector>

namespace pl {

struct DrmDeviceInfo {
    std::string node;                 // primary node, "/dev/dri/card1"
    std::string bus_path;             // "platform-gpu", "pci-0000:01:00.0": the sort key
    std::vector<std::string> aliases; // "/dev/dri/by-path/platform-gpu-card" links to node
    bool has_kms = false;             // drmModeGetResources works (v3d, a render-only GPU: false)
    int connected_connectors = 0;
};

// True when `name` is the device's node or one of its aliases.
bool drm_device_matches(const DrmDeviceInfo& device, const std::string& name);

// Picks the device: the configured name (node or by-path alias) if given, else the first device
// in bus-path order with KMS and a connected connector. On failure, *error says why and lists
// what was found.
bool choose_drm_device(std::vector<DrmDeviceInfo> devices, const std::string& configured,
                       DrmDeviceInfo* chosen, std::string* error);

// Hardware: enumerates DRM devices (drmGetDevices2), opens each primary node to test for KMS and
// count connected connectors, and resolves /dev/dri/by-path aliases. kms_device_drm.cpp.
std::vector<DrmDeviceInfo> probe_drm_devices(std::string* error);

} // namespace pl
