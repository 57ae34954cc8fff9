// display_kms.cpp: the KMS/GBM fullscreen display for the kiosk. Wires the pieces together:
// device choice (kms_device), DRM master, connector/mode/CRTC (kms_modeset_drm), GBM + EGL
// (kms_gbm_egl), page flips at vsync (kms_flip's state machine) and hotplug (kms_hotplug).
// Double buffered: present() queues a flip and ready_for_frame() stays false until its event;
// docs/kiosk.md says why there is no triple buffering.
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "base/log.h"
#include "kms/kms_device.h"
#include "display/kms_display.h"
#include "kms/kms_flip.h"
#include "display/kms_gbm_egl.h"
#include "kms/kms_hotplug.h"
#include "display/kms_modeset_drm.h"

namespace pl {

namespace {

int64_t monotonic_ns() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

FlipBuffer token(gbm_bo* bo) { return reinterpret_cast<FlipBuffer>(bo); }
gbm_bo* bo_of(FlipBuffer t) { return reinterpret_cast<gbm_bo*>(t); }

class KmsDisplay final : public Display {
public:
    ~KmsDisplay() override { shut_down(); }

    bool open(const DisplayOptions& options, std::string* error);

    const char* name() const override { return "kms"; }
    int width() const override { return gbm_.width; }
    int height() const override { return gbm_.height; }
    unsigned framebuffer() const override { return 0; } // the EGL window surface on GBM
    bool present(std::string* error) override;
    bool ready_for_frame() const override {
        return flip_ready(flip_) && !waiting_for_tick_;
    }
    int64_t last_present_ns() const override { return flip_.last_present_ns; }
    double refresh_hz() const override { return mode_refresh_hz(mode_info_from_drm(out_.mode)); }
    int fd() const override { return watch_.epoll_fd; }
    void dispatch() override;

private:
    void release(const FlipOutcome& outcome) { gbm_egl_release(&gbm_, bo_of(outcome.release)); }
    // No monitor: frames are dropped at the tick rate (no vblank paces the loop), and count as
    // presented, since there is nothing to present to and a restart would not bring it back.
    void drop_while_lost(int64_t now) {
        waiting_for_tick_ = true;
        flip_.last_present_ns = now;
        flip_.consecutive_timeouts = 0;
    }
    void handle_drm_events();
    void check_connector(bool force_probe);
    void wait_for_pending_flip(int timeout_ms);
    void shut_down();
    static void on_flip(int fd, unsigned sequence, unsigned sec, unsigned usec, void* user);
    static void on_flip2(int fd, unsigned sequence, unsigned sec, unsigned usec, unsigned crtc, void* user);

    std::string node_;
    int fd_ = -1;
    bool monotonic_events_ = true;
    KmsOutput out_;
    GbmEgl gbm_;
    HotplugWatch watch_;
    FlipMachine flip_;
    ModeRequest request_;
    bool needs_modeset_ = true; // first frame, and after a monitor came back
    bool connected_ = true;
    bool lost_ = false;            // the monitor is gone: failed flips only drop frames
    bool waiting_for_tick_ = false; // throttle while lost: no vblank paces us
    int ticks_ = 0;
    int presents_ = 0;
    int fail_after_ = -1; // PANOLIGHT_KMS_FAIL_AFTER
    std::string hotplug_error_;
};

bool KmsDisplay::open(const DisplayOptions& options, std::string* error) {
    std::string why;
    if (!parse_mode_request(options.mode, &request_, &why)) {
        *error = "kms: " + why;
        return false;
    }
    std::vector<DrmDeviceInfo> devices = probe_drm_devices(&why);
    if (devices.empty() && !why.empty()) {
        *error = "kms: " + why;
        return false;
    }
    // A configured name may be any link to the node (by-path, by-id, a udev symlink).
    std::string configured = options.drm_device;
    if (!configured.empty()) {
        char resolved[PATH_MAX];
        if (realpath(configured.c_str(), resolved)) {
            for (const DrmDeviceInfo& d : devices)
                if (d.node == resolved && !drm_device_matches(d, configured)) configured = d.node;
        }
    }
    DrmDeviceInfo chosen;
    if (!choose_drm_device(devices, configured, &chosen, &why)) {
        *error = "kms: " + why;
        return false;
    }
    node_ = chosen.node;

    fd_ = ::open(node_.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
        *error = "kms: cannot open " + node_ + ": " + std::strerror(errno) +
                 (errno == EACCES ? " (is the user in group video?)" : "");
        return false;
    }
    // The first opener of an idle device is master already; drmSetMaster covers the rest
    // (root, or a device handed over by logind/seatd).
    // errno first: drmIsMaster() asks the kernel too (drmAuthMagic) and overwrites it.
    const int err = drmSetMaster(fd_) == 0 ? 0 : errno;
    if (err != 0 && !drmIsMaster(fd_)) {
        *error = "kms: cannot become DRM master on " + node_ + " (" + std::strerror(err) + "): " +
                 (err == EBUSY ? "the DRM master is held by another program (X, Wayland, another panolight?)"
                               : "not allowed (run as root, or through logind/seatd)");
        return false;
    }
    uint64_t cap = 0;
    monotonic_events_ = drmGetCap(fd_, DRM_CAP_TIMESTAMP_MONOTONIC, &cap) == 0 && cap == 1;

    if (!kms_output_open(fd_, options.drm_connector, request_, &out_, &why)) {
        *error = "kms: " + node_ + ": " + why;
        return false;
    }
    if (!gbm_egl_open(fd_, out_.mode.hdisplay, out_.mode.vdisplay, &gbm_, &why)) {
        *error = "kms: " + why;
        return false;
    }
    if (!hotplug_watch_open(fd_, &watch_, &why)) {
        *error = "kms: " + why;
        return false;
    }
    if (!options.vsync) PL_INFO("kms: vsync cannot be turned off; page flips always wait for vblank");
    PL_INFO("kms: %s (%s) %dx%d, hotplug by %s", node_.c_str(), chosen.bus_path.c_str(), gbm_.width, gbm_.height,
            watch_.have_udev() ? "udev" : "re-probing");
    // A test hook (the hwsim lane): present() fails after this many frames, as a driver fault
    // would, so that the console's restore on the error path is tested against a real kernel.
    if (const char* fail = std::getenv("PANOLIGHT_KMS_FAIL_AFTER"); fail && *fail) {
        fail_after_ = std::atoi(fail);
        PL_WARN("kms: PANOLIGHT_KMS_FAIL_AFTER=%d: presenting fails after %d frames", fail_after_, fail_after_);
    }
    return true;
}

bool KmsDisplay::present(std::string* error) {
    if (!hotplug_error_.empty()) {
        *error = "kms: " + hotplug_error_;
        return false;
    }
    if (fail_after_ >= 0 && presents_ >= fail_after_) {
        *error = "kms: present failed on purpose after " + std::to_string(presents_) + " frames (PANOLIGHT_KMS_FAIL_AFTER)";
        return false;
    }
    ++presents_;
    if (std::string sick = flip_health(flip_); !sick.empty()) {
        *error = "kms: " + out_.connector_name + ": " + sick; // exit; systemd restarts us
        return false;
    }
    // The contract is to wait for ready_for_frame(); if the loop did not, wait here rather
    // than fail (the kernel would answer EBUSY).
    if (!flip_ready(flip_)) wait_for_pending_flip(static_cast<int>(kFlipTimeoutNs / 1'000'000));
    std::string why;
    gbm_bo* bo = gbm_egl_swap(&gbm_, &why);
    if (!bo) {
        *error = "kms: " + why;
        return false;
    }
    uint32_t fb = gbm_bo_framebuffer(fd_, bo, &why);
    if (fb == 0) {
        gbm_egl_release(&gbm_, bo);
        *error = "kms: " + why;
        return false;
    }
    const int64_t now = monotonic_ns();
    if (needs_modeset_) {
        if (!kms_output_modeset(&out_, fb, static_cast<uint32_t>(gbm_.width), static_cast<uint32_t>(gbm_.height), &why)) {
            gbm_egl_release(&gbm_, bo);
            if (lost_) {
                drop_while_lost(now);
                return true;
            }
            *error = "kms: " + why;
            return false;
        }
        FlipOutcome outcome = flip_modeset_done(flip_, token(bo), now);
        release(outcome);
        if (!outcome.error.empty()) {
            *error = "kms: " + outcome.error;
            return false;
        }
        needs_modeset_ = false;
        return true;
    }
    int err = kms_output_queue_flip(&out_, fb, this);
    FlipOutcome outcome = flip_queued(flip_, token(bo), err, now);
    if (err == ENOMEM) outcome.error = out_.connector_name + ": " + flip_out_of_memory_error(gbm_.width, gbm_.height, flip_.flips);
    release(outcome);
    if (!outcome.error.empty()) {
        if (lost_) {
            drop_while_lost(now);
            return true;
        }
        *error = "kms: " + outcome.error;
        return false;
    }
    return true;
}

void KmsDisplay::on_flip(int, unsigned, unsigned sec, unsigned usec, void* user) {
    auto* self = static_cast<KmsDisplay*>(user);
    int64_t ts = self->monotonic_events_ ? static_cast<int64_t>(sec) * 1'000'000'000 + static_cast<int64_t>(usec) * 1000
                                         : monotonic_ns();
    self->release(flip_completed(self->flip_, ts));
}

void KmsDisplay::on_flip2(int fd, unsigned sequence, unsigned sec, unsigned usec, unsigned, void* user) {
    on_flip(fd, sequence, sec, usec, user);
}

void KmsDisplay::handle_drm_events() {
    drmEventContext ctx{};
    ctx.version = 3;
    ctx.page_flip_handler = on_flip;
    ctx.page_flip_handler2 = on_flip2;
    drmHandleEvent(fd_, &ctx);
}

void KmsDisplay::wait_for_pending_flip(int timeout_ms) {
    const int64_t deadline = monotonic_ns() + static_cast<int64_t>(timeout_ms) * 1'000'000;
    while (!flip_ready(flip_)) {
        int64_t left_ms = (deadline - monotonic_ns()) / 1'000'000;
        pollfd p{fd_, POLLIN, 0};
        if (left_ms <= 0 || poll(&p, 1, static_cast<int>(left_ms)) <= 0) {
            release(flip_check_timeout(flip_, monotonic_ns(), 0)); // give up on the event
            return;
        }
        handle_drm_events();
    }
}

void KmsDisplay::check_connector(bool force_probe) {
    ConnectorInfo info;
    std::vector<drmModeModeInfo> raw;
    if (!kms_read_connector(fd_, out_.connector_id, force_probe, &info, &raw)) return;
    HotplugAction action = hotplug_action(connected_, info.connected, mode_offered(info.modes, mode_info_from_drm(out_.mode)));
    if (action == HotplugAction::modeset && !force_probe) {
        // The cached state said "connected"; probe for real to get the new monitor's modes.
        if (!kms_read_connector(fd_, out_.connector_id, true, &info, &raw)) return;
    }
    connected_ = info.connected;
    if (action == HotplugAction::lost) {
        PL_WARN("kms: %s disconnected; waiting for the monitor to come back", out_.connector_name.c_str());
        lost_ = true;
    } else if (action == HotplugAction::modeset) {
        size_t index = 0;
        std::string why;
        if (!choose_mode_after_hotplug(info.modes, request_, gbm_.width, gbm_.height, &index, &why)) {
            hotplug_error_ = out_.connector_name + ": " + why;
            PL_ERROR("kms: %s", hotplug_error_.c_str());
            return;
        }
        kms_output_set_mode(&out_, raw[index]);
        PL_INFO("kms: %s connected, setting %s", out_.connector_name.c_str(), describe_mode(info.modes[index]).c_str());
        needs_modeset_ = true;
        lost_ = false;
    }
}

void KmsDisplay::dispatch() {
    HotplugWakeup wake = hotplug_watch_poll(&watch_);
    if (wake.drm_readable) handle_drm_events();
    if (wake.tick) {
        release(flip_check_timeout(flip_, monotonic_ns(), kFlipTimeoutNs));
        if (lost_) flip_.consecutive_timeouts = 0; // no monitor, no vblank: not a driver fault
        waiting_for_tick_ = false;
        if (!watch_.have_udev() && ++ticks_ % kHotplugReprobeTicks == 0) check_connector(false);
    }
    if (wake.drm_changed) check_connector(true);
}

void KmsDisplay::shut_down() {
    if (fd_ >= 0 && gbm_.surface) wait_for_pending_flip(100);
    if (fd_ >= 0 && presents_ > 0)
        PL_INFO("kms: %llu flips, %llu frames dropped (%llu EBUSY), %llu flip events late, %llu stray",
                static_cast<unsigned long long>(flip_.flips), static_cast<unsigned long long>(flip_.dropped),
                static_cast<unsigned long long>(flip_.busy), static_cast<unsigned long long>(flip_.timeouts),
                static_cast<unsigned long long>(flip_.stray_events));
    kms_output_close(&out_); // the console's framebuffer back on the CRTC
    if (flip_.shown) gbm_egl_release(&gbm_, bo_of(flip_.shown));
    flip_ = {};
    gbm_egl_close(&gbm_);
    hotplug_watch_close(&watch_);
    if (fd_ >= 0) {
        drmDropMaster(fd_);
        close(fd_);
        fd_ = -1;
    }
}

} // namespace

std::unique_ptr<Display> open_kms_display(const DisplayOptions& options, std::string* error) {
    auto display = std::make_unique<KmsDisplay>();
    if (!display->open(options, error)) return nullptr; // the destructor undoes what was done
    return display;
}

} // namespace pl
