// drm_list.h: the screens a booth has, for `panolight devices`: each DRM card with its driver, its
// stable /dev/dri/by-path names, its connectors and their modes, read from a tree laid out like /
// (ROOT/sys/class/drm, ROOT/dev/dri), so tests run on a fake tree. Opening the card (permissions,
// another DRM master) goes through `access`; drm_access() is the real one.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace pl {

struct DrmConnectorInfo {
    std::string name;   // "HDMI-A-1" (sysfs "card0-HDMI-A-1" without the card)
    std::string status; // "connected", "disconnected", "unknown"
    std::vector<std::string> modes; // "1920x1080", in the kernel's order (preferred first)
};

struct DrmCardInfo {
    std::string node;                  // "/dev/dri/card0"
    std::string driver;                // "vc4", "bochs-drm"; "" unknown
    std::vector<std::string> by_path;  // "/dev/dri/by-path/platform-gpu-card"
    std::vector<DrmConnectorInfo> connectors;
    std::string access;                // "" when it opens as a master could; else why not
    // The config lines that name this card and its first connected connector.
    std::vector<std::string> config_lines() const;
};

std::vector<DrmCardInfo> list_drm_cards(const std::string& root,
                                        const std::function<std::string(const std::string&)>& access);

// Opens the card read-write; "" when the player could be its master, else why not
// ("permission denied ...", "in use (another program is its DRM master ...)").
std::string drm_access(const std::string& path);

} // namespace pl
