// key_event.h: raw keys from a display's window (X11), for the keyboard input backend to translate.
// Here, not in display/ or input/, so that neither of those layers includes the other.
#pragma once
#include <cstdint>

namespace pl {
struct KeyEvent {
    enum Key { left, right, up, down, space, escape, other };
    Key key = other;
    bool pressed = false;
    int64_t t_ns = 0; // CLOCK_MONOTONIC
};
} // namespace pl
