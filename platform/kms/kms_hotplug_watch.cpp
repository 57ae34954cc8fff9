// kms_hotplug_watch.cpp: one epoll fd over the DRM fd (page-flip events), a libudev "drm"
// monitor (hotplug uevents, when built with libudev) and a periodic timerfd (flip timeouts, and
// connector re-probing when there is no udev). Display::fd() is the epoll fd: it polls readable
// whenever any of the three is.
#include "kms/kms_hotplug.h"

#include <sys/epoll.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#if PANOLIGHT_HAVE_UDEV
#include <libudev.h>
#endif

#include "base/log.h"

namespace pl {

namespace {
enum : uint64_t { kTagDrm = 1, kTagUdev = 2, kTagTimer = 3 };
#if PANOLIGHT_HAVE_UDEV
constexpr const char* kUdevControl = "/run/udev/control"; // systemd-udevd's control socket
#endif

bool add_fd(int epoll_fd, int fd, uint64_t tag, std::string* error) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = tag;
    if (epoll_ctl(epoll_fd, EPOLL_CTL_ADD, fd, &ev) != 0) {
        *error = std::string("epoll_ctl: ") + std::strerror(errno);
        return false;
    }
    return true;
}
} // namespace

bool hotplug_watch_open(int drm_fd, HotplugWatch* w, std::string* error) {
    w->drm_fd = drm_fd;
    w->epoll_fd = epoll_create1(EPOLL_CLOEXEC);
    if (w->epoll_fd < 0) {
        *error = std::string("epoll_create1: ") + std::strerror(errno);
        return false;
    }
    if (!add_fd(w->epoll_fd, drm_fd, kTagDrm, error)) return false;

    w->timer_fd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
    if (w->timer_fd < 0) {
        *error = std::string("timerfd_create: ") + std::strerror(errno);
        return false;
    }
    itimerspec period{};
    period.it_interval.tv_nsec = kHotplugTickNs;
    period.it_value.tv_nsec = kHotplugTickNs;
    if (timerfd_settime(w->timer_fd, 0, &period, nullptr) != 0 || !add_fd(w->epoll_fd, w->timer_fd, kTagTimer, error)) {
        if (error->empty()) *error = std::string("timerfd_settime: ") + std::strerror(errno);
        return false;
    }

#if PANOLIGHT_HAVE_UDEV
    // A missing udev (a container, an initramfs) is not fatal: the timer re-probes instead.
    // Without udevd the netlink monitor opens fine but never hears anything (udevd is what
    // re-sends the kernel's uevents to it), so ask whether udevd runs: its control socket.
    if (access(kUdevControl, F_OK) != 0) {
        PL_WARN("kms: no udev monitor (udevd is not running: no %s), re-probing connectors every %d ms instead",
                kUdevControl, static_cast<int>(kHotplugTickNs * kHotplugReprobeTicks / 1'000'000));
        return true;
    }
    udev* u = udev_new();
    udev_monitor* mon = u ? udev_monitor_new_from_netlink(u, "udev") : nullptr;
    if (mon && udev_monitor_filter_add_match_subsystem_devtype(mon, "drm", nullptr) == 0 &&
        udev_monitor_enable_receiving(mon) == 0) {
        w->udev = u;
        w->udev_monitor = mon;
        w->udev_fd = udev_monitor_get_fd(mon);
        std::string why;
        if (!add_fd(w->epoll_fd, w->udev_fd, kTagUdev, &why)) {
            PL_WARN("kms: udev monitor not pollable (%s), re-probing connectors every %d ms instead", why.c_str(),
                    static_cast<int>(kHotplugTickNs * kHotplugReprobeTicks / 1'000'000));
            udev_monitor_unref(mon);
            udev_unref(u);
            w->udev = w->udev_monitor = nullptr;
            w->udev_fd = -1;
        }
    } else {
        PL_WARN("kms: no udev monitor, re-probing connectors every %d ms instead",
                static_cast<int>(kHotplugTickNs * kHotplugReprobeTicks / 1'000'000));
        if (mon) udev_monitor_unref(mon);
        if (u) udev_unref(u);
    }
#else
    PL_WARN("kms: no udev monitor (built without libudev), re-probing connectors every %d ms instead",
            static_cast<int>(kHotplugTickNs * kHotplugReprobeTicks / 1'000'000));
#endif
    return true;
}

HotplugWakeup hotplug_watch_poll(HotplugWatch* w) {
    HotplugWakeup out;
    epoll_event events[4];
    int n = epoll_wait(w->epoll_fd, events, 4, 0);
    for (int i = 0; i < n; ++i) {
        switch (events[i].data.u64) {
        case kTagDrm:
            out.drm_readable = true;
            break;
        case kTagTimer: {
            uint64_t expirations = 0;
            if (read(w->timer_fd, &expirations, sizeof expirations) == sizeof expirations) out.tick = true;
            break;
        }
        case kTagUdev:
#if PANOLIGHT_HAVE_UDEV
            // Drain every queued uevent; any "change" with HOTPLUG=1 means re-read connectors.
            while (udev_device* dev = udev_monitor_receive_device(static_cast<udev_monitor*>(w->udev_monitor))) {
                const char* action = udev_device_get_action(dev);
                const char* hotplug = udev_device_get_property_value(dev, "HOTPLUG");
                if (action && std::strcmp(action, "change") == 0 && hotplug && std::strcmp(hotplug, "1") == 0)
                    out.drm_changed = true;
                udev_device_unref(dev);
            }
#endif
            break;
        default:
            break;
        }
    }
    return out;
}

void hotplug_watch_close(HotplugWatch* w) {
#if PANOLIGHT_HAVE_UDEV
    if (w->udev_monitor) udev_monitor_unref(static_cast<udev_monitor*>(w->udev_monitor));
    if (w->udev) udev_unref(static_cast<udev*>(w->udev));
#endif
    if (w->timer_fd >= 0) close(w->timer_fd);
    if (w->epoll_fd >= 0) close(w->epoll_fd);
    *w = HotplugWatch{};
}

} // namespace pl
