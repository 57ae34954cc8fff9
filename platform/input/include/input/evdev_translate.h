// evdev_translate.h: kernel input events (struct input_event fields) -> InputEvents, as a pure
// state machine so that it is tested without a device. Covers the rotary-encoder driver
// (REL_X, or ABS_X with rollover), the Griffin PowerMate (REL_DIAL + BTN_0), wheels
// (REL_WHEEL) and knobs that send KEY_VOLUMEUP / KEY_VOLUMEDOWN (+ KEY_MUTE / KEY_PLAYPAUSE).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "input/input_event.h"
#include "input/quadrature.h" // ButtonTracker

namespace pl {

// The backend's one-line error when no event node is the configured knob: what was wanted and
// what each node was (its name, or why it could not be read), so that a booth operator sees the
// name to put in `--input evdev:name=...`, or the permission to fix, instead of the last node's
// verdict alone. `seen`: one entry a node tried ("/dev/input/event0 'Power Button'" or
// "/dev/input/event3: Permission denied"); the first six are listed.
std::string evdev_no_match_error(const std::string& want_name, const std::vector<std::string>& seen);

struct EvdevAxisRange {
    bool present = false; // the device reports ABS_X (rotary-encoder without relative-axis)
    int32_t minimum = 0;
    int32_t maximum = 0;
};

class EvdevTranslator {
public:
    // jog_counter: the device is a Contour Shuttle (kernel name "Contour Design Shuttle..."),
    // whose REL_DIAL carries the jog's position counter (0..255, wrapping), not a movement, and
    // whose REL_WHEEL is the spring-loaded shuttle ring's position (not used to turn).
    explicit EvdevTranslator(int64_t long_press_ns = 800'000'000, EvdevAxisRange abs_x = {}, bool jog_counter = false)
        : tracker_(long_press_ns), abs_x_(abs_x), jog_counter_(jog_counter) {}
    // One event; rotation and button state are applied at SYN_REPORT (the frame's time).
    // SYN_DROPPED discards the partial frame and counts a lost event; what libevdev replays
    // after it (LIBEVDEV_READ_FLAG_SYNC) is fed here like any other frame.
    void feed(uint16_t type, uint16_t code, int32_t value, int64_t t_ns, std::vector<InputEvent>* out);
    void poll(int64_t now, std::vector<InputEvent>* out) { tracker_.poll(now, out); }
    int64_t next_deadline() const { return tracker_.next_deadline(); }
    // Device lost: release a held button, forget the absolute baseline.
    void lose(int64_t t, std::vector<InputEvent>* out);
    uint64_t lost_events() const { return lost_; }
    uint64_t frames_ignored() const { return ignored_; }
    bool pressed() const { return tracker_.pressed(); }

private:
    ButtonTracker tracker_;
    EvdevAxisRange abs_x_;
    bool jog_counter_ = false;
    bool have_jog_ = false;
    int jog_last_ = 0;
    bool jog_changed_ = false;
    int jog_pending_ = 0;
    int rel_dial_ = 0, rel_wheel_ = 0, rel_x_ = 0;
    int keys_ = 0;            // VOLUMEUP/DOWN presses in this frame (signed)
    bool have_abs_ = false;   // a baseline for ABS_X exists
    int32_t abs_last_ = 0;
    int32_t abs_pending_ = 0;
    bool abs_changed_ = false;
    int buttons_down_ = 0;    // bitmask of the press keys held
    bool frame_has_data_ = false;
    uint64_t lost_ = 0;
    uint64_t ignored_ = 0;
};

} // namespace pl
