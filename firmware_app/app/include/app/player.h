// player.h: `panolight run` as a Player, one object per run with one function per step of the
// loop (docs/architecture.md, "One frame of panolight run"):
//   open -> { wait (-> handle_signals -> reload) -> take_input -> [frame_due] render (controller,
//   highlight, camera, draw, screenshots) -> present -> trace_frame -> advance_clock ->
//   should_stop } -> finish
// One thread, every wait one poll() (player.cpp's header). A reload (SIGHUP) is planned by the
// pure plan_reload() (app/reload_plan.h) and applied here. run_player() (run_loop.h) is the
// entry point; it builds a Player and runs it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "app/frame_renderer.h"
#include "config/reload_plan.h"
#include "app/run_loop.h"
#include "app/run_view.h"
#include "app/trace.h"
#include "control/controller.h"
#include "display/display.h"
#include "geometry/highlight.h"
#include "input/input.h"
#include "scene/scene.h"

namespace pl {

class Player {
public:
    explicit Player(const RunOptions& options);
    ~Player();
    Player(const Player&) = delete;
    Player& operator=(const Player&) = delete;

    // Opens everything, loops until a stop condition, a signal or a fatal error, and stops.
    // Returns the exit code (2 for a bad flag, 1 for a failure).
    int run();

private:
    // What one frame carries from update() through present() to its trace line.
    struct FrameFacts {
        int64_t now = 0;            // the run clock at the frame's input
        int64_t start_real = 0, present_real = 0; // CLOCK_MONOTONIC around update..present
        int64_t shown_before = 0;   // the display's last present time before this present()
        int consumed = 0;           // input events the controller took
        int64_t oldest_ns = 0;      // the oldest of them
        double recompute_us = 0.0;  // the light map's update, 0 when the light stood still
        Light shown;                // the light drawn, rounded like the trace
        Camera cam;
    };

    // Start-up: returns 0, or the exit code to return at once.
    int open();
    int open_display_and_renderer(PanoramaPrefetch* prefetch);
    int open_inputs_controller_trace();
    FrameRendererPtr create_renderer(const Scene& s, std::string* why, PanoramaPrefetch* prefetch = nullptr) const;
    int64_t run_now() const;
    // Compiles every shader variant the renderer can use (frame_renderer_warm_up), once a
    // renderer: right after the first frame is presented (before it, it would cost a warm Mesa
    // cache ~180 ms of a ~150 ms first frame: docs/hwsim.md); never with
    // $PANOLIGHT_START=no-warm-up (A/B runs, tests).
    void warm_up_renderer(const char* when);

    // The loop's steps.
    bool wait();                   // poll(); false on a poll error
    void handle_signals();         // SIGHUP -> reload(), SIGTERM/SIGINT -> stop
    void take_input(int64_t now);  // every backend's events (and the window's keys), in time order
    bool frame_due() const;        // the real clock draws when due and the display can take a frame
    bool render(FrameFacts* f);    // controller -> highlight -> camera -> draw -> screenshots
    bool present(FrameFacts* f);   // present, READY / WATCHDOG after it
    void trace_frame(const FrameFacts& f); // the frame's trace line (held until it is on screen)
    void write_held(int64_t shown_ns);
    void advance_clock();
    bool should_stop();            // --frames, --duration, the mock script's end
    void finish();                 // the last flip, STOPPING, health, close

    // The reload: read the file, plan, apply.
    void reload();
    void reopen_inputs(ReloadPlan* plan, int64_t now);
    void rebuild_controller(const ReloadPlan& plan, int64_t now);
    void reopen_trace(const ReloadPlan& plan);
    void reload_scene();

    const RunOptions& o_;
    double fixed_hz_ = 0.0;
    bool unpaced_ = false;         // --clock unpaced: real time, no wait for the refresh interval
    Method method_ = Method::quads;
    std::string error_;
    Config config_;                // what runs now; a reload replaces it with a good reloaded file
    Scene scene_;
    // Declared before what draws into it: members are destroyed in reverse order, the renderer
    // (GL objects) before the display (the EGL context).
    std::unique_ptr<Display> display_;
    FrameRendererPtr renderer_;
    std::vector<std::unique_ptr<InputBackend>> inputs_;
    std::vector<InputHealth> health_;
    std::unique_ptr<Controller> controller_;
    Showcase showcase_;
    TraceWriter trace_;
    int sig_fd_ = -1;

    // The run clock: CLOCK_MONOTONIC, or simulated time advancing 1/HZ per frame.
    int64_t clock_origin_ns_ = 0;
    int64_t sim_ns_ = 0;
    int64_t frame_interval_ns_ = 0;
    int64_t next_frame_real_ns_ = 0;
    int64_t headless_every_ = 1;

    std::vector<InputEvent> events_, pending_;
    int64_t frame_ = 0;
    int64_t detents_before_ = 0;   // the trace's detents count on over a rebuilt controller
    bool stop_ = false, first_present_ = true, scene_changed_ = false, warmed_up_ = false;
    int64_t script_done_at_ = -1;
    int64_t rss_kb_ = 0, gl_probe_ = 0;
    int exit_code_ = 0;
    // A frame's trace line waits until the frame is on screen, for its present_t: on KMS the
    // page-flip event, one loop turn after present() queued the flip; headless at once.
    TraceRecord held_;
    bool holding_ = false;
};

} // namespace pl
