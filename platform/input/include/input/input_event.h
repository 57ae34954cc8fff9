// input_event.h: what every input backend produces and the controller consumes.
// Backends (gpio, hid, evdev, keyboard, mock) turn raw edges / reports / keys into these.
#pragma once
#include <cstdint>

namespace pl {

enum class InputEventType {
    rotate,     // `detents` signed steps, positive = clockwise
    press,      // knob button down
    release,    // knob button up
    long_press, // button held past the long-press time (sent once, while still held)
    connected,  // device (re)appeared
    lost,       // device vanished or failed; the backend keeps trying to reopen it
};

struct InputEvent {
    InputEventType type = InputEventType::rotate;
    int detents = 0;
    int64_t t_ns = 0; // CLOCK_MONOTONIC timestamp of the underlying edge / report / key
};

const char* input_event_name(InputEventType type);

} // namespace pl
