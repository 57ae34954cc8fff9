// kms_flip.h: the page-flip state machine, pure so that it is tested alone. Buffers are opaque
// tokens (the display uses the gbm_bo pointer). Double buffering: one buffer on screen, at most
// one queued for the next vblank; a new frame is drawn only once the queued flip completed.
//
//   idle --queue ok--> pending --flip event--> idle (previous on-screen buffer released)
//   idle --EBUSY-----> idle (frame dropped, its buffer released; too many in a row = error)
//   idle --other errno-> idle + error (buffer released)
//   pending --no event for timeout_ns--> idle (treated as shown: one lost event must not wedge
//            the kiosk; kFlipMaxConsecutiveTimeouts in a row = error, so the watchdog restarts it)
#pragma once
#include <cstdint>
#include <string>

namespace pl {

using FlipBuffer = uintptr_t; // 0 = none

struct FlipMachine {
    enum class State { idle, pending };
    State state = State::idle;
    FlipBuffer shown = 0;   // on screen now
    FlipBuffer pending = 0; // queued, on screen after the next vblank
    int64_t queued_ns = 0;
    int64_t last_present_ns = 0; // CLOCK_MONOTONIC of the last completed flip or modeset
    int consecutive_busy = 0;
    int consecutive_timeouts = 0;
    uint64_t flips = 0, dropped = 0, stray_events = 0, timeouts = 0;
    uint64_t busy = 0; // flips the kernel refused with EBUSY (a flip of ours was still in flight)
};

inline constexpr int kFlipMaxConsecutiveBusy = 120;   // about 2 s of frames at 60 Hz
inline constexpr int kFlipMaxConsecutiveTimeouts = 3; // flips stopped completing: not a hiccup

// What the caller must do after an event: give `release` back to the GBM surface, and fail
// present() with `error` when it is not empty.
struct FlipOutcome {
    FlipBuffer release = 0;
    std::string error;
};

bool flip_ready(const FlipMachine& m); // a new frame may be drawn and queued

// The result of the kernel call that queued `buffer` (0 or an errno).
FlipOutcome flip_queued(FlipMachine& m, FlipBuffer buffer, int err, int64_t now_ns);
// The flip event arrived; timestamp_ns is the vblank time the kernel reports.
FlipOutcome flip_completed(FlipMachine& m, int64_t timestamp_ns);
// A blocking modeset put `buffer` on screen (first frame, hotplug). Call only when idle.
FlipOutcome flip_modeset_done(FlipMachine& m, FlipBuffer buffer, int64_t now_ns);
// Periodic check: a flip pending longer than timeout_ns is treated as completed at now_ns.
FlipOutcome flip_check_timeout(FlipMachine& m, int64_t now_ns, int64_t timeout_ns);
// The error for a flip the kernel refused with ENOMEM at a width x height mode (32 bits a pixel),
// after `flips` completed ones: one line naming the mode, the memory two buffers of it take, and
// the way out. Seen on bochs at 1920x1080: its default 16 MB of video memory holds the console's
// buffer and the modeset's, not the second one the first flip needs (docs/hwsim.md).
std::string flip_out_of_memory_error(int width, int height, uint64_t flips);
// Empty, or why presenting must stop: the last kFlipMaxConsecutiveTimeouts flips all timed out.
std::string flip_health(const FlipMachine& m);

} // namespace pl
