// player.cpp: the kiosk's main loop (`panolight run`) as a Player (player.h). Single-threaded
// and event driven: every wait is one poll() on the input fds, the display fd and a signalfd,
// with a timeout from the next deadline (frame time on the real clock, input timers). Nothing
// else blocks.
#include "app/player.h"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <thread>

#include "app/install_paths.h"
#include "base/log.h"
#include "control/scene_light.h"
#include "input/backend_keys.h"
#include "input/device_list.h"
#include "render/image_mips.h"
#ifdef PANOLIGHT_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace pl {

namespace {

void log_health(const char* name, const InputHealth& h) {
    PL_INFO("input %s health: invalid_transitions=%llu bounces_rejected=%llu lost_events=%llu "
            "reconnects=%llu reports_rejected=%llu",
            name, static_cast<unsigned long long>(h.invalid_transitions),
            static_cast<unsigned long long>(h.bounces_rejected), static_cast<unsigned long long>(h.lost_events),
            static_cast<unsigned long long>(h.reconnects), static_cast<unsigned long long>(h.reports_rejected));
}

// When the process started, on the monotonic clock: "time to first frame" counts from here, as
// a launcher's stopwatch does (the dynamic loader and the libraries' constructors included). The
// kernel's start time (/proc/self/stat field 22, in clock ticks on CLOCK_BOOTTIME) is taken at
// fork, just before exec, and is truncated to a tick (10 ms at USER_HZ 100): the figure can be up
// to a tick long. Without /proc, static initialisation's time (after the loader) is used.
int64_t process_start_monotonic_ns() {
    const int64_t now_mono = monotonic_now_ns();
    FILE* f = fopen("/proc/self/stat", "r");
    if (!f) return now_mono;
    char buf[1024];
    const size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = 0;
    const char* p = strrchr(buf, ')'); // the command name may hold spaces and parentheses
    unsigned long long start_ticks = 0;
    // After ") " come fields 3 (state) .. 22 (starttime): skip 19 of them.
    if (!p || sscanf(p + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %*u %*u %*d %*d %*d %*d %*d %*d %llu",
                     &start_ticks) != 1)
        return now_mono;
    const long hz = sysconf(_SC_CLK_TCK);
    timespec boot{};
    if (hz <= 0 || clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return now_mono;
    const int64_t boot_ns = int64_t(boot.tv_sec) * 1000000000 + boot.tv_nsec;
    const int64_t start_boot_ns = int64_t(start_ticks) * (1000000000 / hz);
    const int64_t age_ns = boot_ns - start_boot_ns;
    return age_ns >= 0 && age_ns < int64_t(60) * 1000000000 ? now_mono - age_ns : now_mono;
}
const int64_t g_process_start_ns = process_start_monotonic_ns();

double ms_since_process_start() { return double(monotonic_now_ns() - g_process_start_ns) / 1e6; }

int64_t resident_kb() {
    FILE* f = fopen("/proc/self/statm", "r");
    if (!f) return 0;
    long long size = 0, resident = 0;
    const int n = fscanf(f, "%lld %lld", &size, &resident);
    fclose(f);
    return n == 2 ? resident * (sysconf(_SC_PAGESIZE) / 1024) : 0;
}

// The systemd notification socket; all no-ops without systemd or outside a service.
void notify(const char* state) {
#ifdef PANOLIGHT_HAVE_SYSTEMD
    sd_notify(0, state);
#else
    (void)state;
#endif
}

// SIGTERM/SIGINT stop the loop, SIGHUP reloads the config and the scene; read through a signalfd so the
// loop's poll() sees them and no handler runs at an awkward moment.
int open_signal_fd() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGHUP);
    if (sigprocmask(SIG_BLOCK, &set, nullptr) != 0) return -1;
    return signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
}

using Inputs = std::vector<std::unique_ptr<InputBackend>>;

bool inputs_finished(const Inputs& inputs) {
    if (inputs.empty()) return false;
    for (const auto& b : inputs)
        if (!b->finished()) return false;
    return true;
}

// "auto": the one knob found (input/device_list.h; with several, the best, saying why); with none,
// the keyboard when a window is there, otherwise no input (the demo runs by itself).
bool open_inputs(const InputConfig& config, const Display& display, int64_t origin_ns, Inputs* out,
                 std::string* error) {
    InputChoice choice = config.choice;
    if (choice.backend == "auto") {
        const AutoChoice found = choose_auto_input(list_input_devices("/", real_device_probe()));
        PL_INFO("%s", found.message.c_str());
        if (!found.choice.backend.empty()) choice = found.choice;
    }
    if (choice.backend == "none" || (choice.backend == "auto" && std::string(display.name()) != "x11")) return true;
    if (choice.backend == "auto") choice = bare_input_choice("keyboard");
    InputOptions opts;
    opts.time_origin_ns = origin_ns;
    opts.long_press_ms = config.long_press_ms;
    opts.reopen_interval_ms = config.reopen_interval_ms;
    std::unique_ptr<InputBackend> b = open_input(choice, opts, error);
    if (!b) return false;
    out->push_back(std::move(b));
    return true;
}

// An input error in the shape of every config message: "FILE:LINE: key 'input.hid.path': ..."
// when the spec came from the config file, "input: ..." when it came from --input.
std::string input_error(const Config& config, const std::string& error) {
    if (config.path.empty() || config.input.choice_key.empty()) return "input: " + error;
    return toml_key_where(config.path, config.input.choice_key) + ": " + error;
}

bool load_scene_for_run(const Config& config, Scene* scene) {
    std::string error;
    std::string path = config.scene;
    if (path.empty())
        path = bundled_scene_path();
    if (!load_scene(path, scene, &error)) {
        PL_ERROR("%s", error.c_str());
        return false;
    }
    return true;
}

} // namespace

Player::Player(const RunOptions& options) : o_(options), config_(options.config) {}

Player::~Player() {
    trace_close(&trace_);
    if (sig_fd_ >= 0) close(sig_fd_);
}

int Player::run() {
    if (const int code = open(); code != 0) return code;
    while (!stop_) {
        if (!wait()) {
            exit_code_ = 1;
            break;
        }
        display_->dispatch();
        if (holding_ && display_->ready_for_frame()) write_held(display_->last_present_ns());
        if (display_->close_requested()) break;
        const int64_t now = run_now();
        take_input(now);
        if (!frame_due()) continue;
        if (stop_) break;
        FrameFacts f;
        f.now = now;
        if (!render(&f) || !present(&f)) {
            exit_code_ = 1;
            break;
        }
        trace_frame(f);
        if (!warmed_up_) warm_up_renderer("after the first frame");
        advance_clock();
        if (should_stop()) break;
    }
    finish();
    return exit_code_;
}

// ---- start-up -----------------------------------------------------------------------------

int Player::open() {
    ClockSpec clock;
    if (!parse_clock(o_.clock, &clock, &error_)) {
        PL_ERROR("%s", error_.c_str());
        return 2;
    }
    fixed_hz_ = clock.fixed_hz;
    unpaced_ = clock.kind == ClockKind::unpaced;
    if (!load_scene_for_run(config_, &scene_)) return 1;
    if (!parse_method(o_.method, &method_)) {
        PL_ERROR("--method '%s': expected paper, quads or exact", o_.method.c_str());
        return 2;
    }
    // The panorama decodes (and its mip chain is built) on a worker while EGL starts and the
    // shaders compile, which need no pixels; create_renderer joins it before the upload. The
    // worker ends before open() returns, on every path (~PanoramaPrefetch joins).
    // $PANOLIGHT_START=serial: the old order, all in this thread (A/B runs, tests); also on one
    // CPU, where the two would only take turns (measured: no gain when the machine is busy).
    PanoramaPrefetch prefetch;
    const bool serial = start_option("serial") || std::thread::hardware_concurrency() == 1;
    if (!serial) prefetch.start(scene_.panorama.image, ImageLoadOptions{});
    if (const int code = open_display_and_renderer(serial ? nullptr : &prefetch); code != 0) return code;
    PL_DEBUG("start-up: renderer ready %.1f ms after process start", ms_since_process_start());
    if (const int code = open_inputs_controller_trace(); code != 0) return code;
    if (!o_.headless_out.empty() && std::string(display_->name()) == "headless") {
        std::error_code ec;
        std::filesystem::create_directories(o_.headless_out, ec);
        PL_INFO("headless display: writing a frame a second to %s/", o_.headless_out.c_str());
    }
    sig_fd_ = open_signal_fd();
    // The real clock draws at the mode's refresh where the display knows it (KMS: a 75 Hz mode
    // gets 75 frames a second; drivers without a vblank interrupt complete flips at once). The
    // unpaced clock has no interval: a frame is due whenever the display is ready for one.
    const double display_hz = display_->refresh_hz() > 0 ? display_->refresh_hz() : 60.0;
    frame_interval_ns_ = fixed_hz_ > 0 ? static_cast<int64_t>(1e9 / fixed_hz_)
                         : unpaced_  ? 0
                                     : static_cast<int64_t>(1e9 / display_hz);
    headless_every_ = std::max<int64_t>(1, fixed_hz_ > 0 ? std::llround(fixed_hz_) : 60);
    next_frame_real_ns_ = clock_origin_ns_;
    health_.assign(inputs_.size(), InputHealth{});
    return 0;
}

int Player::open_display_and_renderer(PanoramaPrefetch* prefetch) {
    DisplayOptions dopt;
    dopt.backend = config_.display.backend;
    dopt.width = config_.display.width;
    dopt.height = config_.display.height;
    dopt.fullscreen = config_.display.fullscreen;
    dopt.drm_device = config_.display.drm_device;
    dopt.drm_connector = config_.display.drm_connector;
    dopt.mode = config_.display.drm_mode;
    display_ = open_display(dopt, &error_);
    if (!display_) {
        PL_ERROR("display: %s", error_.c_str());
        return 1;
    }
    PL_INFO("display %s %dx%d", display_->name(), display_->width(), display_->height());
    PL_DEBUG("start-up: display open %.1f ms after process start", ms_since_process_start());
    renderer_ = create_renderer(scene_, &error_, prefetch);
    if (!renderer_) {
        PL_ERROR("%s", error_.c_str());
        return 1;
    }
    return 0;
}

int Player::open_inputs_controller_trace() {
    // Input events carry run-clock time: the mock's script time 0 is the run clock's start, which
    // is when the player is ready to draw (start-up is not part of `t`, `--duration` or a
    // script's timing).
    clock_origin_ns_ = monotonic_now_ns();
    sim_ns_ = clock_origin_ns_;
    if (!open_inputs(config_.input, *display_, clock_origin_ns_, &inputs_, &error_)) {
        PL_ERROR("%s", input_error(config_, error_).c_str());
        return 1;
    }
    for (const auto& b : inputs_) PL_INFO("input %s", b->name());

    controller_ = std::make_unique<Controller>(config_.control, scene_.light, run_now()); // starts in demo if asked
    showcase_.follower = ViewFollower(config_.control.view, ViewFrame{}, ViewAim{o_.yaw_deg, o_.pitch_deg});
    showcase_scene(&showcase_, scene_, config_, o_, display_->width(), display_->height(), controller_.get());

    if (!config_.log.trace.empty() && !trace_open(&trace_, config_.log.trace, &error_)) {
        PL_ERROR("%s", error_.c_str());
        return 1;
    }
    return 0;
}

// An image error names the scene's key: "scene.toml:2: key 'panorama.image': room.jpg: ...".
FrameRendererPtr Player::create_renderer(const Scene& s, std::string* why, PanoramaPrefetch* prefetch) const {
    FrameRendererPtr r = frame_renderer_create(s, method_, why, prefetch);
    if (!r) *why = error_at_key(s.path, "panorama.image", s.panorama.image, *why);
    return r;
}

void Player::warm_up_renderer(const char* when) {
    warmed_up_ = true;
    if (start_option("no-warm-up")) {
        PL_INFO("shader warm-up %s skipped ($PANOLIGHT_START=no-warm-up)", when);
        return;
    }
    const int64_t t0 = monotonic_now_ns();
    std::string error;
    const int draws = frame_renderer_warm_up(renderer_.get(), display_->framebuffer(), display_->width(),
                                             display_->height(), &error);
    // A failed warm-up costs only a stall later (each variant compiles at its first draw then):
    // logged, not fatal.
    if (draws < 0) PL_WARN("shader warm-up failed: %s (shaders compile at their first use instead)", error.c_str());
    else PL_INFO("shader warm-up %s: %d draws in %.1f ms", when, draws, double(monotonic_now_ns() - t0) / 1e6);
}

int64_t Player::run_now() const { return fixed_hz_ > 0 ? sim_ns_ : monotonic_now_ns(); }

// ---- one loop turn ------------------------------------------------------------------------

// Until the next frame is due (real clock and a ready display), or an fd fires.
bool Player::wait() {
    std::vector<pollfd> fds;
    if (sig_fd_ >= 0) fds.push_back({sig_fd_, POLLIN, 0});
    if (display_->fd() >= 0) fds.push_back({display_->fd(), POLLIN, 0});
    for (const auto& b : inputs_)
        if (b->fd() >= 0) fds.push_back({b->fd(), POLLIN, 0});
    int timeout_ms = 0;
    if (fixed_hz_ <= 0) {
        int64_t wake = next_frame_real_ns_;
        for (const auto& b : inputs_) {
            const int64_t d = b->next_deadline_ns();
            if (d >= 0) wake = std::min(wake, d);
        }
        const int64_t wait_ns = wake - monotonic_now_ns();
        timeout_ms = wait_ns > 0 ? static_cast<int>((wait_ns + 999999) / 1000000) : 0;
        if (!display_->ready_for_frame()) timeout_ms = std::max(timeout_ms, 100);
    }
    const int n = poll(fds.data(), fds.size(), timeout_ms);
    if (n < 0 && errno != EINTR) {
        PL_ERROR("poll: %s", strerror(errno));
        return false;
    }
    if (sig_fd_ >= 0 && !fds.empty() && (fds[0].revents & POLLIN)) handle_signals();
    return true;
}

void Player::handle_signals() {
    signalfd_siginfo si;
    while (read(sig_fd_, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
        if (si.ssi_signo == SIGHUP) {
            reload();
        } else {
            PL_INFO("signal %d: stopping", static_cast<int>(si.ssi_signo));
            stop_ = true;
        }
    }
}

void Player::take_input(int64_t now) {
    events_.clear();
    std::vector<KeyEvent> keys = display_->take_key_events();
    for (auto& b : inputs_) {
        if (!keys.empty()) b->feed_keys(keys);
        b->dispatch(now, &events_);
    }
    std::stable_sort(events_.begin(), events_.end(),
                     [](const InputEvent& a, const InputEvent& b) { return a.t_ns < b.t_ns; });
    // Events that arrive between frames wait for the next one (they are kept in `pending_`).
    pending_.insert(pending_.end(), events_.begin(), events_.end());
}

// On the real clock a frame is drawn when it is due and the display can take one.
bool Player::frame_due() const {
    return fixed_hz_ > 0 || (monotonic_now_ns() >= next_frame_real_ns_ && display_->ready_for_frame());
}

// The controller, the highlight (only when the light moved), the camera that follows the light,
// the view pass into the display's framebuffer, and the screenshots of this frame.
bool Player::render(FrameFacts* f) {
    f->start_real = monotonic_now_ns();
    const ControlOutput& out = controller_->update(pending_, f->now);
    f->consumed = static_cast<int>(pending_.size());
    f->oldest_ns = pending_.empty() ? 0 : pending_.front().t_ns;
    pending_.clear();

    f->shown = shown_light(out.light);
    const bool light_changed = out.light_changed || frame_ == 0 || scene_changed_;
    if (light_changed) f->recompute_us = frame_renderer_set_light(renderer_.get(), f->shown);

    f->cam = showcase_camera(&showcase_, scene_, out, f->shown, light_changed, f->now,
                             config_.control.demo_pan_deg_per_s);
    scene_changed_ = false;
    if (!frame_renderer_draw(renderer_.get(), display_->framebuffer(), display_->width(), display_->height(),
                             f->cam.yaw_deg, f->cam.pitch_deg, f->cam.vfov_deg, &error_)) {
        PL_ERROR("render: %s", error_.c_str());
        return false;
    }
    for (const ScreenshotRequest& s : o_.screenshots) {
        if (s.frame != frame_) continue;
        if (!frame_renderer_screenshot(*display_, s.path, &error_))
            PL_ERROR("screenshot: %s", error_.c_str()); // a full disk must not stop the player
    }
    if (!o_.headless_out.empty() && std::string(display_->name()) == "headless" && frame_ % headless_every_ == 0) {
        char name[64];
        snprintf(name, sizeof name, "/frame_%06lld.png", static_cast<long long>(frame_));
        if (!frame_renderer_screenshot(*display_, o_.headless_out + name, &error_))
            PL_ERROR("frame: %s", error_.c_str());
    }
    return true;
}

// The watchdog is fed only after a frame was actually presented.
bool Player::present(FrameFacts* f) {
    f->shown_before = display_->last_present_ns();
    if (!display_->present(&error_)) {
        PL_ERROR("present: %s", error_.c_str());
        return false;
    }
    f->present_real = monotonic_now_ns();
    if (first_present_) {
        PL_INFO("first frame presented %.1f ms after process start",
                static_cast<double>(f->present_real - g_process_start_ns) / 1e6);
        notify("READY=1");
        first_present_ = false;
    }
    notify("WATCHDOG=1");
    return true;
}

void Player::trace_frame(const FrameFacts& f) {
    const ControlOutput& out = controller_->output();
    // Up to the end of present(): headless finishes the GL work there (glFinish), so this is the
    // frame's whole cost; on KMS it ends when the flip is queued.
    const double render_ms = static_cast<double>(f.present_real - f.start_real) / 1e6;
    // Latency: from the oldest consumed event to the present, on the run clock. On the fixed
    // clock the simulated wait until this frame plus the real time spent rendering it.
    double latency_ms = -1.0;
    if (f.consumed > 0)
        latency_ms = fixed_hz_ > 0 ? static_cast<double>(f.now - f.oldest_ns) / 1e6 + render_ms
                                   : static_cast<double>(f.present_real - f.oldest_ns) / 1e6;
    TraceRecord rec;
    rec.frame = frame_;
    rec.t = static_cast<double>(f.now - clock_origin_ns_) / 1e9;
    rec.mode = control_mode_name(out.mode);
    rec.sun_azimuth_deg = f.shown.azimuth_deg;
    rec.sun_elevation_deg = f.shown.elevation_deg;
    rec.detents = detents_before_ + out.detents;
    rec.events = f.consumed;
    rec.recompute_us = f.recompute_us;
    rec.render_ms = render_ms;
    rec.latency_ms = latency_ms;
    rec.view_yaw_deg = f.cam.yaw_deg;
    rec.view_pitch_deg = f.cam.pitch_deg;
    rec.view_fov_deg = f.cam.vfov_deg;
    rec.lit_screen_fraction = lit_screen_fraction(showcase_.highlight, f.cam.yaw_deg, f.cam.pitch_deg,
                                                  f.cam.vfov_deg, showcase_.aspect);
    rec.input_connected = out.device_present;
    if (frame_ % 30 == 0) {
        // Health counters are logged when they change, at most every 30 frames.
        for (size_t i = 0; i < inputs_.size(); ++i) {
            const InputHealth h = inputs_[i]->health();
            if (h != health_[i]) log_health(inputs_[i]->name(), h);
            health_[i] = h;
        }
        rss_kb_ = resident_kb();
        gl_probe_ = frame_renderer_gl_live_objects();
    }
    rec.rss_kb = rss_kb_;
    rec.gl_live_objects = gl_probe_;
    rec.lightmap_errors = frame_renderer_lightmap_errors(renderer_.get());
    // The fixed clock does not wait for ready_for_frame(): present() waited for the held frame's
    // flip itself.
    if (holding_) write_held(display_->last_present_ns() != f.shown_before ? display_->last_present_ns() : 0);
    held_ = rec;
    holding_ = true;
    if (display_->ready_for_frame()) write_held(display_->last_present_ns());
}

void Player::write_held(int64_t shown_ns) {
    held_.present_t = shown_ns > 0 ? static_cast<double>(shown_ns - clock_origin_ns_) / 1e9 : -1.0;
    trace_write(&trace_, held_);
    holding_ = false;
}

void Player::advance_clock() {
    ++frame_;
    // Exact multiples of 1/HZ (no drift): frame 30 at 30 Hz is exactly 1 s.
    sim_ns_ = clock_origin_ns_ +
              static_cast<int64_t>(std::llround(static_cast<double>(frame_) * 1e9 / std::max(fixed_hz_, 1.0)));
    next_frame_real_ns_ += frame_interval_ns_;
    if (fixed_hz_ <= 0 && next_frame_real_ns_ < monotonic_now_ns()) next_frame_real_ns_ = monotonic_now_ns();
}

bool Player::should_stop() {
    if (o_.frames >= 0 && frame_ >= o_.frames) return true;
    if (o_.duration_s >= 0 && static_cast<double>(run_now() - clock_origin_ns_) / 1e9 >= o_.duration_s) return true;
    if (o_.stop_when_script_done && inputs_finished(inputs_)) {
        if (script_done_at_ < 0) script_done_at_ = run_now();
        if (run_now() - script_done_at_ >= 1000000000LL) return true;
    }
    return false;
}

void Player::finish() {
    // The last frame's flip: its event comes within a refresh or two.
    for (int i = 0; holding_ && !display_->ready_for_frame() && display_->fd() >= 0 && i < 20; ++i) {
        pollfd p{display_->fd(), POLLIN, 0};
        poll(&p, 1, 10);
        display_->dispatch();
    }
    if (holding_) write_held(display_->ready_for_frame() ? display_->last_present_ns() : 0);
    notify("STOPPING=1");
    for (const auto& b : inputs_) log_health(b->name(), b->health());
    PL_INFO("ran %lld frames", static_cast<long long>(frame_));
    trace_close(&trace_);
    if (sig_fd_ >= 0) close(sig_fd_);
    sig_fd_ = -1;
}

// ---- reload (SIGHUP) ----------------------------------------------------------------------

// Reads the config file again, plans (reload_plan.h) and applies the plan, then reads the
// scene again. A bad file keeps the last good config, a bad scene the last good content.
void Player::reload() {
    Config loaded;
    bool good = false;
    if (!o_.config_path.empty()) {
        std::vector<std::string> errors, warnings;
        if (load_config(o_.config_path, &loaded, &errors, &warnings)) {
            for (const std::string& w : warnings) PL_WARN("%s", w.c_str());
            set_config_log_level(loaded.log.level);
            apply_overrides(o_.overrides, &loaded);
            good = true;
        } else {
            for (const std::string& e : errors) PL_ERROR("%s", e.c_str());
            PL_WARN("reload failed: %s: keeping the last good config", o_.config_path.c_str());
        }
    }
    ReloadPlan plan = plan_reload(config_, good ? &loaded : nullptr);
    if (plan.config_loaded) {
        for (const std::string& key : plan.restart_keys)
            PL_WARN("%s: changed, needs a restart (systemctl restart panolight); keeping the running value",
                    toml_key_where(loaded.path, key).c_str());
        const int64_t t_now = run_now();
        if (plan.reopen_inputs) reopen_inputs(&plan, t_now);
        if (plan.rebuild_controller) rebuild_controller(plan, t_now);
        if (plan.reopen_trace) reopen_trace(plan);
        config_ = plan.config;
        PL_INFO("reloaded %s", o_.config_path.c_str());
    }
    reload_scene();
}

// Close first: a gpio line or a grabbed evdev device is held by one opener only. If the new
// input fails, the old one is opened again (and what runs is the old InputConfig).
void Player::reopen_inputs(ReloadPlan* plan, int64_t now) {
    inputs_.clear();
    Inputs fresh;
    if (open_inputs(plan->config.input, *display_, now, &fresh, &error_)) {
        inputs_ = std::move(fresh);
        for (const auto& b : inputs_) PL_INFO("input %s (reloaded)", b->name());
    } else {
        PL_ERROR("%s", input_error(plan->config, error_).c_str());
        plan->config.input = config_.input;
        Inputs old;
        if (open_inputs(config_.input, *display_, now, &old, &error_)) {
            inputs_ = std::move(old);
            PL_WARN("input: keeping %s", input_spec_string(config_.input.choice).c_str());
        } else {
            PL_ERROR("%s", input_error(config_, error_).c_str());
            PL_WARN("input: none until the next reload (the demo runs)");
        }
    }
    health_.assign(inputs_.size(), InputHealth{});
}

// Rebuilt from the sun shown now, so the picture does not jump; the demo stays on if it was on.
void Player::rebuild_controller(const ReloadPlan& plan, int64_t now) {
    const bool in_demo = controller_->output().mode == ControlMode::demo;
    detents_before_ += controller_->output().detents;
    controller_ = std::make_unique<Controller>(plan.config.control, controller_->output().light, now);
    if (in_demo) controller_->enter_demo(now);
    showcase_scene(&showcase_, scene_, plan.config, o_, display_->width(), display_->height(), controller_.get());
    PL_INFO("control settings reloaded");
}

void Player::reopen_trace(const ReloadPlan& plan) {
    trace_close(&trace_);
    trace_ = TraceWriter{};
    const std::string& path = plan.config.log.trace;
    if (!path.empty() && !trace_open(&trace_, path, &error_))
        PL_ERROR("%s", error_.c_str()); // no trace until the next reload
    else
        PL_INFO("trace: %s", path.empty() ? "off" : path.c_str());
}

// The scene of the config that runs now (changed or not: a deploy replaces the file in place).
void Player::reload_scene() {
    Scene fresh_scene;
    FrameRendererPtr fresh_renderer;
    error_.clear();
    if (load_scene_for_run(config_, &fresh_scene) && (fresh_renderer = create_renderer(fresh_scene, &error_))) {
        scene_ = fresh_scene;
        renderer_ = std::move(fresh_renderer);
        warm_up_renderer("after a reload");
        frame_renderer_set_light(renderer_.get(), shown_light(controller_->output().light));
        showcase_scene(&showcase_, scene_, config_, o_, display_->width(), display_->height(), controller_.get());
        scene_changed_ = true;
        PL_INFO("reloaded %s", scene_.path.c_str());
    } else {
        if (!error_.empty()) PL_ERROR("%s", error_.c_str());
        PL_WARN("reload failed: keeping the last good content");
    }
}

} // namespace pl
