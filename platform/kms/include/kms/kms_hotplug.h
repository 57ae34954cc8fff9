// kms_hotplug.h: what to do when a monitor goes away or comes back (pure, tested on fake
// states), and the watcher that notices it on hardware: a libudev "drm" monitor when libudev is
// there, else a low-rate re-probe timer. Both live behind one epoll fd, which is what
// Display::fd() returns, together with the DRM fd itself.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kms/kms_modeset.h"

namespace pl {

enum class HotplugAction {
    none,    // nothing changed that matters
    lost,    // the monitor went away: keep running, wait for it
    modeset, // the monitor came back (or changed): set the mode again before the next frame
};

// was_connected/now_connected: the connector's state before and after the event;
// current_mode_offered: whether the connector still lists the mode we drive.
HotplugAction hotplug_action(bool was_connected, bool now_connected, bool current_mode_offered);

// The mode for a monitor that came back. The GBM surface keeps its size, so the mode must have
// it: the configured mode if there is one, else the preferred mode if it has that size, else
// the fastest mode of that size. Fails (and the service restarts to pick a new size) otherwise.
bool choose_mode_after_hotplug(const std::vector<ModeInfo>& modes, const ModeRequest& request,
                               int surface_width, int surface_height, size_t* index, std::string* error);

// True when `modes` has a mode with the same timings as `current`.
bool mode_offered(const std::vector<ModeInfo>& modes, const ModeInfo& current);

// Hardware: the udev monitor (or nothing without libudev) and the re-probe timer, in an epoll
// set with the DRM fd. kms_hotplug_watch.cpp.
struct HotplugWatch {
    int epoll_fd = -1;
    int drm_fd = -1;   // not owned
    int timer_fd = -1; // periodic tick: flip timeout check, and re-probe without udev
    void* udev = nullptr;
    void* udev_monitor = nullptr;
    int udev_fd = -1;
    bool have_udev() const { return udev_monitor != nullptr; }
};

struct HotplugWakeup {
    bool drm_readable = false; // call drmHandleEvent
    bool drm_changed = false;  // a udev "drm" change event: re-read the connector
    bool tick = false;         // the periodic timer fired
};

inline constexpr int64_t kHotplugTickNs = 250'000'000;      // timer period
inline constexpr int kHotplugReprobeTicks = 8;              // re-probe every 2 s without udev
inline constexpr int64_t kFlipTimeoutNs = 500'000'000;      // a flip event later than this is lost

bool hotplug_watch_open(int drm_fd, HotplugWatch* watch, std::string* error);
HotplugWakeup hotplug_watch_poll(HotplugWatch* watch); // non-blocking, drains what is ready
void hotplug_watch_close(HotplugWatch* watch);

} // namespace pl
