// evdev_translate.cpp: the evdev frame state machine (see evdev_translate.h).
#include "input/evdev_translate.h"

#include <algorithm>

#include <linux/input-event-codes.h>

namespace pl {

std::string evdev_no_match_error(const std::string& want_name, const std::vector<std::string>& seen) {
    if (seen.empty()) return "evdev: no /dev/input/event* device";
    if (want_name.empty() && seen.size() == 1) return "evdev: " + seen[0];
    std::string s = want_name.empty() ? "evdev: no usable input device"
                                      : "evdev: no input device whose name contains '" + want_name + "'";
    const size_t shown = std::min<size_t>(seen.size(), 6);
    s += " (saw ";
    for (size_t i = 0; i < shown; ++i) {
        if (i) s += ", ";
        s += seen[i];
    }
    if (seen.size() > shown) s += ", and " + std::to_string(seen.size() - shown) + " more";
    return s + ")";
}

namespace {
// Keys that act as the knob's button; one bit each.
int press_bit(uint16_t code) {
    if (code > BTN_0 && code <= BTN_9) return 64; // the Shuttle's other buttons
    switch (code) {
    case BTN_0: return 1;
    case BTN_LEFT: return 2;
    case KEY_MUTE: return 4;
    case KEY_PLAYPAUSE: return 8;
    case KEY_PLAY: return 16;
    case KEY_ENTER: return 32;
    default: return 0;
    }
}
} // namespace

void EvdevTranslator::feed(uint16_t type, uint16_t code, int32_t value, int64_t t_ns, std::vector<InputEvent>* out) {
    switch (type) {
    case EV_REL:
        if (jog_counter_) {
            if (code != REL_DIAL) return;
            jog_pending_ = value & 0xFF;
            jog_changed_ = true;
            frame_has_data_ = true;
            return;
        }
        if (code == REL_DIAL) rel_dial_ += value;
        else if (code == REL_WHEEL) rel_wheel_ += value;
        else if (code == REL_X) rel_x_ += value;
        else return;
        frame_has_data_ = true;
        return;
    case EV_ABS:
        if (code != ABS_X || !abs_x_.present) return;
        abs_pending_ = value;
        abs_changed_ = true;
        frame_has_data_ = true;
        return;
    case EV_KEY: {
        if (code == KEY_VOLUMEUP || code == KEY_VOLUMEDOWN) {
            if (value == 1) keys_ += code == KEY_VOLUMEUP ? 1 : -1; // 2 (autorepeat) is no detent
            frame_has_data_ = true;
            return;
        }
        const int bit = press_bit(code);
        if (bit == 0) return;
        if (value == 1) buttons_down_ |= bit;
        else if (value == 0) buttons_down_ &= ~bit;
        frame_has_data_ = true;
        return;
    }
    case EV_SYN:
        break;
    default:
        return;
    }
    if (code == SYN_DROPPED) {
        // The kernel's buffer overflowed: this frame is incomplete. Rotation in it is lost;
        // button state comes back through libevdev's sync replay.
        ++lost_;
        rel_dial_ = rel_wheel_ = rel_x_ = keys_ = 0;
        abs_changed_ = jog_changed_ = false;
        frame_has_data_ = false;
        return;
    }
    if (code != SYN_REPORT) return;
    if (!frame_has_data_) {
        ++ignored_;
        return;
    }
    // One source per frame, in order of how specific it is to a knob.
    int detents = rel_dial_ != 0 ? rel_dial_ : rel_wheel_ != 0 ? rel_wheel_ : rel_x_;
    if (abs_changed_) {
        if (have_abs_) {
            const int64_t range = int64_t(abs_x_.maximum) - abs_x_.minimum + 1;
            int64_t d = int64_t(abs_pending_) - abs_last_;
            if (range > 1 && d > range / 2) d -= range; // rolled over downwards
            else if (range > 1 && d < -range / 2) d += range;
            detents += int(d);
        }
        have_abs_ = true;
        abs_last_ = abs_pending_;
    }
    if (jog_changed_) {
        if (have_jog_) {
            int d = (jog_pending_ - jog_last_) & 0xFF;
            if (d >= 128) d -= 256; // the short way round the wrap
            detents += d;
        }
        have_jog_ = true;
        jog_last_ = jog_pending_;
        jog_changed_ = false;
    }
    detents += keys_;
    if (detents != 0) out->push_back({InputEventType::rotate, detents, t_ns});
    tracker_.poll(t_ns, out);
    tracker_.set(buttons_down_ != 0, t_ns, out);
    rel_dial_ = rel_wheel_ = rel_x_ = keys_ = 0;
    abs_changed_ = false;
    frame_has_data_ = false;
}

void EvdevTranslator::lose(int64_t t, std::vector<InputEvent>* out) {
    tracker_.lose(t, out);
    buttons_down_ = 0;
    have_abs_ = false;
    have_jog_ = false;
    jog_changed_ = false;
    rel_dial_ = rel_wheel_ = rel_x_ = keys_ = 0;
    abs_changed_ = false;
    frame_has_data_ = false;
}

} // namespace pl
