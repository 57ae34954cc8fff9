// run_loop.cpp: the kiosk's main loop (`panolight run`). Single-threaded and event driven:
// every wait is one poll() on the input fds, the display fd and a signalfd, with a timeout from
// the next deadline (frame time on the real clock, input timers). Nothing else blocks.
#include "app/run_loop.h"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>

#include "app/frame_renderer.h"
#include "app/install_paths.h"
#include "base/log.h"
#include "app/trace.h"
#include "control/controller.h"
#include "control/scene_light.h"
#include "control/solar.h"
#include "control/view_follow.h"
#include "display/display.h"
#include "input/device_list.h"
#include "input/input.h"
#include "render/camera.h"
#include "scene/scene.h"
#ifdef PANOLIGHT_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace pl {

bool parse_clock(const std::string& s, double* fixed_hz, std::string* error) {
    if (s == "real") {
        *fixed_hz = 0.0;
        return true;
    }
    if (s.rfind("fixed:", 0) == 0) {
        char* end = nullptr;
        double hz = std::strtod(s.c_str() + 6, &end);
        if (end && *end == '\0' && std::isfinite(hz) && hz >= 1.0 && hz <= 1000.0) {
            *fixed_hz = hz;
            return true;
        }
    }
    *error = "--clock '" + s + "': expected 'real' or 'fixed:HZ' with HZ in [1, 1000]";
    return false;
}

void apply_overrides(const RunOverrides& f, Config* c) {
    if (!f.scene.empty()) c->scene = f.scene;
    if (!f.display_backend.empty()) c->display.backend = f.display_backend;
    if (!f.input_spec.empty()) {
        c->input.spec = f.input_spec;
        c->input.spec_key.clear(); // no longer a key of the file
    }
    if (f.width > 0 && f.height > 0) {
        c->display.width = f.width;
        c->display.height = f.height;
    }
    if (f.fullscreen) c->display.fullscreen = true;
    if (f.demo) c->control.start_in_demo = true;
    if (!f.trace.empty()) c->log.trace = f.trace;
}

namespace {

bool same_health(const InputHealth& a, const InputHealth& b) {
    return a.invalid_transitions == b.invalid_transitions && a.bounces_rejected == b.bounces_rejected &&
           a.lost_events == b.lost_events && a.reconnects == b.reconnects && a.reports_rejected == b.reports_rejected;
}

void log_health(const char* name, const InputHealth& h) {
    PL_INFO("input %s health: invalid_transitions=%llu bounces_rejected=%llu lost_events=%llu "
            "reconnects=%llu reports_rejected=%llu",
            name, static_cast<unsigned long long>(h.invalid_transitions),
            static_cast<unsigned long long>(h.bounces_rejected), static_cast<unsigned long long>(h.lost_events),
            static_cast<unsigned long long>(h.reconnects), static_cast<unsigned long long>(h.reports_rejected));
}

// Taken during static initialisation, just after exec: "time to first frame" counts from here.
const int64_t g_process_start_ns = monotonic_now_ns();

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

struct Inputs {
    std::vector<std::unique_ptr<InputBackend>> backends;
    bool finished() const {
        if (backends.empty()) return false;
        for (const auto& b : backends)
            if (!b->finished()) return false;
        return true;
    }
};

// "auto": the one knob found (input/device_list.h; with several, the best, saying why); with none,
// the keyboard when a window is there, otherwise no input (the demo runs by itself).
bool open_inputs(const InputConfig& config, const Display& display, int64_t origin_ns, Inputs* out,
                 std::string* error) {
    std::string spec = config.spec;
    if (spec == "auto") {
        const AutoChoice choice = choose_auto_input(list_input_devices("/", real_device_probe()));
        PL_INFO("%s", choice.message.c_str());
        if (!choice.spec.empty()) spec = choice.spec;
    }
    if (spec == "none" || (spec == "auto" && std::string(display.name()) != "x11")) return true;
    InputOptions opts;
    opts.time_origin_ns = origin_ns;
    opts.long_press_ms = config.long_press_ms;
    opts.reopen_interval_ms = config.reopen_interval_ms;
    opts.grab = config.grab;
    std::unique_ptr<InputBackend> b = open_input(spec == "auto" ? "keyboard" : spec, opts, error);
    if (!b) return false;
    out->backends.push_back(std::move(b));
    return true;
}

// An input error in the shape of every config message: "FILE:LINE: key 'input.hid.path': ..."
// when the spec came from the config file, "input: ..." when it came from --input.
std::string input_error(const Config& config, const std::string& error) {
    if (config.path.empty() || config.input.spec_key.empty()) return "input: " + error;
    return toml_key_where(config.path, config.input.spec_key) + ": " + error;
}

// The display keys need a new display (a restart): a reload names each one that changed and
// keeps the running value.
void keep_display(const DisplayConfig& running, const Config& fresh_config, DisplayConfig* fresh) {
    struct Key { const char* name; bool changed; };
    const Key keys[] = {
        {"display.backend", running.backend != fresh->backend},
        {"display.width", running.width != fresh->width},
        {"display.height", running.height != fresh->height},
        {"display.fullscreen", running.fullscreen != fresh->fullscreen},
        {"display.drm_device", running.drm_device != fresh->drm_device},
        {"display.drm_connector", running.drm_connector != fresh->drm_connector},
        {"display.drm_mode", running.drm_mode != fresh->drm_mode},
    };
    for (const Key& k : keys)
        if (k.changed)
            PL_WARN("%s: changed, needs a restart (systemctl restart panolight); keeping the running value",
                    toml_key_where(fresh_config.path, k.name).c_str());
    *fresh = running;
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

// Angles the trace writes with 6 decimals are drawn as exactly those decimals, so that
// `panolight render --view YAW,PITCH,FOV --sun AZ,EL` of the traced numbers is the same picture.
double q6(double x) { return std::round(x * 1e6) / 1e6; }

Light shown_light(const Light& l) {
    Light s = l;
    s.azimuth_deg = q6(l.azimuth_deg);
    s.elevation_deg = q6(l.elevation_deg);
    return s;
}

// The camera that keeps the light on screen ([view], control/view_follow.h) and what it reads:
// the scene's survey and the shown light's lit polygons (never pixels).
struct Showcase {
    PanoramaFrame pano;
    ViewFrame frame;
    double aspect = 1.0;
    ViewFollower follower{ViewSettings{}, ViewFrame{}, ViewAim{}};
    Highlight highlight;                  // the shown light's lit polygons
    std::vector<PatchGroup> groups;
    Light preview_of;                     // the preview light the aim below was taken for
    std::optional<ViewAim> preview;
    int64_t last_ns = 0;
};

// The follower's frame: the pitch range inside which camera.h's clamp leaves the view alone.
ViewFrame view_frame_for(const PanoramaFrame& pano, double fov_deg, double aspect) {
    ViewFrame f;
    const Camera up = clamp_camera(pano, Camera{0.0, 89.0, fov_deg}, aspect);
    const Camera down = clamp_camera(pano, Camera{0.0, -89.0, fov_deg}, aspect);
    f.vfov_deg = up.vfov_deg;
    f.aspect = aspect;
    f.pitch_max_deg = up.pitch_deg - 0.01;
    f.pitch_min_deg = down.pitch_deg + 0.01;
    if (f.pitch_min_deg > f.pitch_max_deg) f.pitch_min_deg = f.pitch_max_deg = 0.5 * (up.pitch_deg + down.pitch_deg);
    return f;
}

// (Re)reads a scene: the follower's frame, the survey, and the controller's range and demo sun.
void showcase_scene(Showcase* sc, const Scene& scene, const Config& config, const RunOptions& o, int w, int h,
                    Controller* controller) {
    sc->pano = scene.panorama.frame;
    sc->aspect = static_cast<double>(w) / std::max(h, 1);
    sc->frame = view_frame_for(sc->pano, o.fov_deg, sc->aspect);
    sc->follower.reconfigure(config.control.view, sc->frame, ViewAim{o.yaw_deg, o.pitch_deg});
    // A --pitch/--fov the panorama cannot show is drawn clamped: say what is drawn instead.
    const Camera asked{o.yaw_deg, o.pitch_deg, o.fov_deg};
    if (const std::string note = describe_view_clamp(asked, clamp_camera(sc->pano, asked, sc->aspect)); !note.empty())
        PL_INFO("run: the view is clamped to the panorama's vertical extent: %s (trace: view_pitch_deg)", note.c_str());
    const int64_t t0 = monotonic_now_ns();
    const LightSurvey survey = survey_scene(scene, sc->frame, config.control.view.max_pitch_deg);
    PL_INFO("scene survey: %d sun directions in %.0f ms (view pitch %.1f..%.1f, fov %.1f), follow = %s",
            survey.n_az * survey.n_el, static_cast<double>(monotonic_now_ns() - t0) / 1e6, sc->frame.pitch_min_deg,
            sc->frame.pitch_max_deg, sc->frame.vfov_deg, view_follow_name(config.control.view.follow));
    controller->set_light_survey(survey);
    sc->preview.reset();
}

// One frame's camera: the follower eased toward the shown light's patch (or the demo's next
// one), clamped like the renderer clamps and rounded to the trace's 6 decimals.
Camera showcase_camera(Showcase* sc, const Scene& scene, const ControlOutput& out, const Light& shown,
                       bool light_changed, int64_t now_ns, double pan_deg_per_s) {
    if (light_changed) {
        sc->highlight = compute_highlight(scene, shown, Method::exact, 64, 32);
        sc->groups = patch_groups(sc->highlight, shown);
    }
    std::optional<ViewAim> preview;
    if (out.has_preview && sc->groups.empty()) {
        const Light& p = out.preview_light;
        if (!sc->preview || p.azimuth_deg != sc->preview_of.azimuth_deg || p.elevation_deg != sc->preview_of.elevation_deg) {
            const Highlight h = compute_highlight(scene, p, Method::exact, 64, 32);
            const std::vector<PatchGroup> g = patch_groups(h, p);
            sc->preview = g.empty() ? std::nullopt : std::optional<ViewAim>(ViewAim{g[0].yaw_deg, g[0].pitch_deg});
            sc->preview_of = p;
        }
        preview = sc->preview;
    }
    ViewInput in;
    in.dt_s = sc->last_ns > 0 && now_ns > sc->last_ns ? static_cast<double>(now_ns - sc->last_ns) * 1e-9 : 0.0;
    sc->last_ns = now_ns;
    in.demo = out.mode == ControlMode::demo;
    in.groups = sc->groups;
    in.preview = preview;
    in.tour_deg_per_s = pan_deg_per_s;
    in.pan_yaw_deg = out.view_yaw_deg;
    const ViewAim aim = sc->follower.update(in);
    Camera c = clamp_camera(sc->pano, Camera{aim.yaw_deg, aim.pitch_deg, sc->frame.vfov_deg}, sc->aspect);
    c.yaw_deg = q6(wrap_deg_180(c.yaw_deg));
    if (c.yaw_deg >= 180.0) c.yaw_deg -= 360.0;
    c.pitch_deg = q6(c.pitch_deg);
    c.vfov_deg = q6(c.vfov_deg);
    // Rounding must not carry the view past the clamp's edge (the renderer would move it again).
    const Camera again = clamp_camera(sc->pano, c, sc->aspect);
    if (again.vfov_deg != c.vfov_deg) c.vfov_deg = std::floor(again.vfov_deg * 1e6) / 1e6;
    if (again.pitch_deg != c.pitch_deg)
        c.pitch_deg = (c.pitch_deg > 0 ? std::floor(again.pitch_deg * 1e6) : std::ceil(again.pitch_deg * 1e6)) / 1e6;
    return c;
}

} // namespace

int run_player(const RunOptions& o) {
    double fixed_hz = 0.0;
    std::string error;
    if (!parse_clock(o.clock, &fixed_hz, &error)) {
        PL_ERROR("%s", error.c_str());
        return 2;
    }
    Config config = o.config; // what runs now; SIGHUP replaces it with a good reloaded file
    Scene scene;
    if (!load_scene_for_run(config, &scene)) return 1;
    Method method = Method::quads;
    if (!parse_method(o.method, &method)) {
        PL_ERROR("--method '%s': expected paper, quads or exact", o.method.c_str());
        return 2;
    }

    DisplayOptions dopt;
    dopt.backend = config.display.backend;
    dopt.width = config.display.width;
    dopt.height = config.display.height;
    dopt.fullscreen = config.display.fullscreen;
    dopt.drm_device = config.display.drm_device;
    dopt.drm_connector = config.display.drm_connector;
    dopt.mode = config.display.drm_mode;
    std::unique_ptr<Display> display = open_display(dopt, &error);
    if (!display) {
        PL_ERROR("display: %s", error.c_str());
        return 1;
    }
    PL_INFO("display %s %dx%d", display->name(), display->width(), display->height());

    // An image error names the scene's key: "scene.toml:2: key 'panorama.image': room.jpg: ...".
    auto create_renderer = [&](const Scene& s, std::string* why) {
        FrameRendererPtr r = frame_renderer_create(s, method, why);
        if (!r) *why = error_at_key(s.path, "panorama.image", s.panorama.image, *why);
        return r;
    };
    FrameRendererPtr renderer = create_renderer(scene, &error);
    if (!renderer) {
        PL_ERROR("%s", error.c_str());
        return 1;
    }

    // The run clock: CLOCK_MONOTONIC, or simulated time advancing 1/HZ per frame. Input events
    // carry run-clock time: the mock's script time 0 is the run clock's start, which is when the
    // player is ready to draw (start-up is not part of `t`, `--duration` or a script's timing).
    const int64_t clock_origin_ns = monotonic_now_ns();
    int64_t sim_ns = clock_origin_ns;
    auto run_now = [&]() { return fixed_hz > 0 ? sim_ns : monotonic_now_ns(); };

    Inputs inputs;
    if (!open_inputs(config.input, *display, clock_origin_ns, &inputs, &error)) {
        PL_ERROR("%s", input_error(config, error).c_str());
        return 1;
    }
    for (const auto& b : inputs.backends) PL_INFO("input %s", b->name());

    Controller controller(config.control, scene.light, run_now()); // starts in demo if asked
    Showcase showcase;
    showcase.follower = ViewFollower(config.control.view, ViewFrame{}, ViewAim{o.yaw_deg, o.pitch_deg});
    showcase_scene(&showcase, scene, config, o, display->width(), display->height(), &controller);
    int64_t detents_before = 0; // the trace's detents count on over a rebuilt controller

    TraceWriter trace;
    if (!config.log.trace.empty() && !trace_open(&trace, config.log.trace, &error)) {
        PL_ERROR("%s", error.c_str());
        return 1;
    }
    if (!o.headless_out.empty() && std::string(display->name()) == "headless") {
        std::error_code ec;
        std::filesystem::create_directories(o.headless_out, ec);
        PL_INFO("headless display: writing a frame a second to %s/", o.headless_out.c_str());
    }

    const int sig_fd = open_signal_fd();
    // The real clock draws at the mode's refresh where the display knows it (KMS: a 75 Hz mode
    // gets 75 frames a second; drivers without a vblank interrupt complete flips at once).
    const double display_hz = display->refresh_hz() > 0 ? display->refresh_hz() : 60.0;
    const int64_t frame_interval_ns = fixed_hz > 0 ? static_cast<int64_t>(1e9 / fixed_hz)
                                                   : static_cast<int64_t>(1e9 / display_hz);
    const int64_t headless_every = std::max<int64_t>(1, fixed_hz > 0 ? std::llround(fixed_hz) : 60);
    std::vector<InputEvent> events, pending;
    int64_t frame = 0;
    int64_t next_frame_real_ns = clock_origin_ns;
    bool stop = false, first_present = true, scene_changed = false;
    int64_t script_done_at = -1;
    int64_t rss_kb = 0, gl_probe = 0;
    std::vector<InputHealth> health(inputs.backends.size());
    int exit_code = 0;
    // A frame's trace line waits until the frame is on screen, for its present_t: on KMS the
    // page-flip event, one loop turn after present() queued the flip; headless at once.
    TraceRecord held;
    bool holding = false;
    auto write_held = [&](int64_t shown_ns) {
        held.present_t = shown_ns > 0 ? static_cast<double>(shown_ns - clock_origin_ns) / 1e9 : -1.0;
        trace_write(&trace, held);
        holding = false;
    };

    while (!stop) {
        // 1. Wait: until the next frame is due (real clock and a ready display), or an fd fires.
        std::vector<pollfd> fds;
        if (sig_fd >= 0) fds.push_back({sig_fd, POLLIN, 0});
        if (display->fd() >= 0) fds.push_back({display->fd(), POLLIN, 0});
        for (const auto& b : inputs.backends)
            if (b->fd() >= 0) fds.push_back({b->fd(), POLLIN, 0});
        int timeout_ms = 0;
        if (fixed_hz <= 0) {
            int64_t wake = next_frame_real_ns;
            for (const auto& b : inputs.backends) {
                int64_t d = b->next_deadline_ns();
                if (d >= 0) wake = std::min(wake, d);
            }
            int64_t wait_ns = wake - monotonic_now_ns();
            timeout_ms = wait_ns > 0 ? static_cast<int>((wait_ns + 999999) / 1000000) : 0;
            if (!display->ready_for_frame()) timeout_ms = std::max(timeout_ms, 100);
        }
        int n = poll(fds.data(), fds.size(), timeout_ms);
        if (n < 0 && errno != EINTR) {
            PL_ERROR("poll: %s", strerror(errno));
            exit_code = 1;
            break;
        }
        if (sig_fd >= 0 && !fds.empty() && (fds[0].revents & POLLIN)) {
            signalfd_siginfo si;
            while (read(sig_fd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
                if (si.ssi_signo == SIGHUP) {
                    // Reload the config file, then the scene. A bad file keeps the last good one.
                    Config fresh = config;
                    bool config_changed = false;
                    if (!o.config_path.empty()) {
                        std::vector<std::string> errors, warnings;
                        Config loaded;
                        if (load_config(o.config_path, &loaded, &errors, &warnings)) {
                            for (const std::string& w : warnings) PL_WARN("%s", w.c_str());
                            set_config_log_level(loaded.log.level);
                            apply_overrides(o.overrides, &loaded);
                            keep_display(config.display, loaded, &loaded.display);
                            fresh = loaded;
                            config_changed = true;
                        } else {
                            for (const std::string& e : errors) PL_ERROR("%s", e.c_str());
                            PL_WARN("reload failed: %s: keeping the last good config", o.config_path.c_str());
                        }
                    }
                    if (config_changed) {
                        const int64_t t_now = run_now();
                        if (fresh.input != config.input) {
                            // Close first: a gpio line or a grabbed evdev device is held by one
                            // opener only. If the new spec fails, the old one is opened again.
                            inputs.backends.clear();
                            Inputs fresh_inputs;
                            if (open_inputs(fresh.input, *display, t_now, &fresh_inputs, &error)) {
                                inputs = std::move(fresh_inputs);
                                for (const auto& b : inputs.backends) PL_INFO("input %s (reloaded)", b->name());
                            } else {
                                PL_ERROR("%s", input_error(fresh, error).c_str());
                                fresh.input = config.input; // what runs is the old spec
                                Inputs old_inputs;
                                if (open_inputs(config.input, *display, t_now, &old_inputs, &error)) {
                                    inputs = std::move(old_inputs);
                                    PL_WARN("input: keeping %s", config.input.spec.c_str());
                                } else {
                                    PL_ERROR("%s", input_error(config, error).c_str());
                                    PL_WARN("input: none until the next reload (the demo runs)");
                                }
                            }
                            health.assign(inputs.backends.size(), InputHealth{});
                        }
                        if (!(fresh.control == config.control)) {
                            // Rebuilt from the sun shown now, so the picture does not jump; the
                            // demo stays on if it was on.
                            const bool in_demo = controller.output().mode == ControlMode::demo;
                            detents_before += controller.output().detents;
                            controller = Controller(fresh.control, controller.output().light, t_now);
                            if (in_demo) controller.enter_demo(t_now);
                            showcase_scene(&showcase, scene, fresh, o, display->width(), display->height(), &controller);
                            PL_INFO("control settings reloaded");
                        }
                        if (fresh.log.trace != config.log.trace) {
                            trace_close(&trace);
                            trace = TraceWriter{};
                            if (!fresh.log.trace.empty() && !trace_open(&trace, fresh.log.trace, &error))
                                PL_ERROR("%s", error.c_str()); // no trace until the next reload
                            else
                                PL_INFO("trace: %s", fresh.log.trace.empty() ? "off" : fresh.log.trace.c_str());
                        }
                        config = fresh;
                        PL_INFO("reloaded %s", o.config_path.c_str());
                    }
                    Scene fresh_scene;
                    FrameRendererPtr fresh_renderer;
                    error.clear();
                    if (load_scene_for_run(config, &fresh_scene) &&
                        (fresh_renderer = create_renderer(fresh_scene, &error))) {
                        scene = fresh_scene;
                        renderer = std::move(fresh_renderer);
                        frame_renderer_set_light(renderer.get(), shown_light(controller.output().light));
                        showcase_scene(&showcase, scene, config, o, display->width(), display->height(), &controller);
                        scene_changed = true;
                        PL_INFO("reloaded %s", scene.path.c_str());
                    } else {
                        if (!error.empty()) PL_ERROR("%s", error.c_str());
                        PL_WARN("reload failed: keeping the last good content");
                    }
                } else {
                    PL_INFO("signal %d: stopping", static_cast<int>(si.ssi_signo));
                    stop = true;
                }
            }
        }
        display->dispatch();
        if (holding && display->ready_for_frame()) write_held(display->last_present_ns());
        if (display->close_requested()) break;

        // 2. Input: every backend's pending events, in time order.
        const int64_t now = run_now();
        events.clear();
        std::vector<KeyEvent> keys = display->take_key_events();
        for (auto& b : inputs.backends) {
            if (!keys.empty()) b->feed_keys(keys);
            b->dispatch(now, &events);
        }
        std::stable_sort(events.begin(), events.end(),
                         [](const InputEvent& a, const InputEvent& b) { return a.t_ns < b.t_ns; });

        // On the real clock a frame is drawn when it is due and the display can take one;
        // events that arrive between frames wait for it (they are kept in `pending`).
        pending.insert(pending.end(), events.begin(), events.end());
        if (fixed_hz <= 0 && (monotonic_now_ns() < next_frame_real_ns || !display->ready_for_frame()))
            continue;
        if (stop) break;

        const int64_t frame_start_real = monotonic_now_ns();
        // 3. Controller.
        const ControlOutput& out = controller.update(pending, now);
        const int consumed = static_cast<int>(pending.size());
        const int64_t oldest_ns = pending.empty() ? 0 : pending.front().t_ns;
        pending.clear();

        // 4. Highlight, only when the light moved.
        double recompute_us = 0.0;
        const Light shown = shown_light(out.light);
        const bool light_changed = out.light_changed || frame == 0 || scene_changed;
        if (light_changed) recompute_us = frame_renderer_set_light(renderer.get(), shown);

        // 5. The camera follows the light; render.
        const Camera cam = showcase_camera(&showcase, scene, out, shown, light_changed, now,
                                           config.control.demo_pan_deg_per_s);
        scene_changed = false;
        if (!frame_renderer_draw(renderer.get(), display->framebuffer(), display->width(), display->height(),
                                 cam.yaw_deg, cam.pitch_deg, cam.vfov_deg, &error)) {
            PL_ERROR("render: %s", error.c_str());
            exit_code = 1;
            break;
        }
        for (const ScreenshotRequest& s : o.screenshots) {
            if (s.frame != frame) continue;
            if (!frame_renderer_screenshot(*display, s.path, &error))
                PL_ERROR("screenshot: %s", error.c_str()); // a full disk must not stop the player
        }
        if (!o.headless_out.empty() && std::string(display->name()) == "headless" && frame % headless_every == 0) {
            char name[64];
            snprintf(name, sizeof name, "/frame_%06lld.png", static_cast<long long>(frame));
            if (!frame_renderer_screenshot(*display, o.headless_out + name, &error))
                PL_ERROR("frame: %s", error.c_str());
        }
        // 6. Present. The watchdog is fed only after a frame was actually presented.
        const int64_t shown_before = display->last_present_ns();
        if (!display->present(&error)) {
            PL_ERROR("present: %s", error.c_str());
            exit_code = 1;
            break;
        }
        const int64_t present_real = monotonic_now_ns();
        // Up to the end of present(): headless finishes the GL work there (glFinish), so this
        // is the frame's whole cost; on KMS it ends when the flip is queued.
        const double render_ms = static_cast<double>(present_real - frame_start_real) / 1e6;
        if (first_present) {
            PL_INFO("first frame presented %.1f ms after process start",
                    static_cast<double>(present_real - g_process_start_ns) / 1e6);
            notify("READY=1");
            first_present = false;
        }
        notify("WATCHDOG=1");

        // Latency: from the oldest consumed event to the present, on the run clock. On the fixed
        // clock the simulated wait until this frame plus the real time spent rendering it.
        double latency_ms = -1.0;
        if (consumed > 0) {
            if (fixed_hz > 0)
                latency_ms = static_cast<double>(now - oldest_ns) / 1e6 +
                             static_cast<double>(present_real - frame_start_real) / 1e6;
            else
                latency_ms = static_cast<double>(present_real - oldest_ns) / 1e6;
        }
        TraceRecord rec;
        rec.frame = frame;
        rec.t = static_cast<double>(now - clock_origin_ns) / 1e9;
        rec.mode = control_mode_name(out.mode);
        rec.sun_azimuth_deg = shown.azimuth_deg;
        rec.sun_elevation_deg = shown.elevation_deg;
        rec.detents = detents_before + out.detents;
        rec.events = consumed;
        rec.recompute_us = recompute_us;
        rec.render_ms = render_ms;
        rec.latency_ms = latency_ms;
        rec.view_yaw_deg = cam.yaw_deg;
        rec.view_pitch_deg = cam.pitch_deg;
        rec.view_fov_deg = cam.vfov_deg;
        rec.lit_screen_fraction = lit_screen_fraction(showcase.highlight, cam.yaw_deg, cam.pitch_deg, cam.vfov_deg,
                                                      showcase.aspect);
        rec.input_connected = out.device_present;
        if (frame % 30 == 0) {
            // Health counters are logged when they change, at most every 30 frames.
            for (size_t i = 0; i < inputs.backends.size(); ++i) {
                const InputHealth h = inputs.backends[i]->health();
                if (!same_health(h, health[i])) log_health(inputs.backends[i]->name(), h);
                health[i] = h;
            }
            rss_kb = resident_kb();
            gl_probe = frame_renderer_gl_live_objects();
        }
        rec.rss_kb = rss_kb;
        rec.gl_live_objects = gl_probe;
        rec.lightmap_errors = frame_renderer_lightmap_errors(renderer.get());
        // The fixed clock does not wait for ready_for_frame(): present() waited for the held
        // frame's flip itself.
        if (holding) write_held(display->last_present_ns() != shown_before ? display->last_present_ns() : 0);
        held = rec;
        holding = true;
        if (display->ready_for_frame()) write_held(display->last_present_ns());

        ++frame;
        // Exact multiples of 1/HZ (no drift): frame 30 at 30 Hz is exactly 1 s.
        sim_ns = clock_origin_ns + static_cast<int64_t>(std::llround(static_cast<double>(frame) * 1e9 / std::max(fixed_hz, 1.0)));
        next_frame_real_ns += frame_interval_ns;
        if (fixed_hz <= 0 && next_frame_real_ns < monotonic_now_ns()) next_frame_real_ns = monotonic_now_ns();
        if (o.frames >= 0 && frame >= o.frames) break;
        if (o.duration_s >= 0 && static_cast<double>(run_now() - clock_origin_ns) / 1e9 >= o.duration_s) break;
        if (o.stop_when_script_done && inputs.finished()) {
            if (script_done_at < 0) script_done_at = run_now();
            if (run_now() - script_done_at >= 1000000000LL) break;
        }
    }
    // The last frame's flip: its event comes within a refresh or two.
    for (int i = 0; holding && !display->ready_for_frame() && display->fd() >= 0 && i < 20; ++i) {
        pollfd p{display->fd(), POLLIN, 0};
        poll(&p, 1, 10);
        display->dispatch();
    }
    if (holding) write_held(display->ready_for_frame() ? display->last_present_ns() : 0);
    notify("STOPPING=1");
    for (const auto& b : inputs.backends) log_health(b->name(), b->health());
    PL_INFO("ran %lld frames", static_cast<long long>(frame));
    trace_close(&trace);
    if (sig_fd >= 0) close(sig_fd);
    return exit_code;
}

} // namespace pl
