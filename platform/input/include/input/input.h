// input.h: the input seam. One interface (InputBackend), one implementation per backend
// (gpio, hid, evdev, keyboard, mock), opened from a spec string by open_input().
//
// The run loop owns all waiting: it polls every backend's fd() for POLLIN with a timeout that
// ends at the earliest next_deadline_ns(), then calls dispatch(now_ns) on each backend. Backends
// never block, never sleep and start no threads. fd() is stable for the life of a backend (it is
// an epoll fd that wraps the device fds across reconnects), so the loop may cache it.
//
// Clocks: every InputEvent::t_ns and every deadline is CLOCK_MONOTONIC nanoseconds, except for
// the mock backend, which runs on whatever clock the loop passes as now_ns (a simulated clock in
// tests): script time s is emitted at time_origin_ns + s.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "base/key_event.h"
#include "input/input_event.h"

namespace pl {

// Counters every backend keeps; the run loop logs them when they change (at most every 30 frames).
struct InputHealth {
    uint64_t invalid_transitions = 0; // quadrature jumps where both lines changed at once
    uint64_t bounces_rejected = 0;    // contact bounces cancelled (encoder reversals, button chatter)
    uint64_t lost_events = 0;         // kernel queue overflows, gpio v2 seqno gaps, evdev SYN_DROPPED
    uint64_t reconnects = 0;          // times the device came back after being lost
    uint64_t reports_rejected = 0;    // HID reports / evdev frames that did not match the layout
    bool operator==(const InputHealth&) const = default;
};

struct InputOptions {
    // mock: the now_ns value that script time 0 maps to. -1: CLOCK_MONOTONIC at open_input().
    int64_t time_origin_ns = -1;
    int long_press_ms = 800;         // a press held this long also sends long_press (once)
    int reopen_interval_ms = 250;    // lost device: how often to look for it again (<= 1000)
    bool grab = true;                // evdev: EVIOCGRAB so nothing else sees the knob
    std::string consumer = "panolight"; // gpio: consumer label shown by gpioinfo
};

class InputBackend {
public:
    virtual ~InputBackend() = default;
    virtual const char* name() const = 0;  // "gpio", "hid", "evdev", "keyboard", "mock"
    // Poll for POLLIN, then call dispatch(). -1: nothing to poll (keyboard, mock).
    virtual int fd() const { return -1; }
    // The earliest time at which dispatch() must be called even if fd() stays quiet
    // (debounce end, long press, reopen retry, next mock script line). -1: none.
    virtual int64_t next_deadline_ns() const { return -1; }
    // Non-blocking: reads what is pending, runs due timers, appends events in time order.
    virtual void dispatch(int64_t now_ns, std::vector<InputEvent>* out) = 0;
    virtual InputHealth health() const = 0;
    virtual bool connected() const { return true; }
    // mock: true once every script line has been emitted (a simulated run may stop then).
    virtual bool finished() const { return false; }
    // keyboard: keys from Display::take_key_events(); other backends ignore them.
    virtual void feed_keys(const std::vector<KeyEvent>& keys) { (void)keys; }
};

// Opens a backend from a spec string (docs/input.md):
//   gpio:chip=LABEL_OR_PATH,a=NAME_OR_OFFSET,b=NAME_OR_OFFSET[,sw=NAME_OR_OFFSET]
//        [,steps=4|2|1][,rest=00|11][,debounce_us=N][,sw_active=low|high][,reverse=1]
//        [,bias=pull-up|pull-down|disable|as-is]
//   hid:vid=0xVVVV,pid=0xPPPP | hid:usage=radial|consumer|shuttle | hid:path=/dev/hidrawN
//        (keys combine; [,per_detent=N])
//   evdev:/dev/input/eventN | evdev:name=SUBSTRING
//   keyboard
//   mock:FILE
// A device that is absent at open is an error; one that vanishes later is survived.
std::unique_ptr<InputBackend> open_input(const std::string& spec, const InputOptions& options,
                                         std::string* error);

// A spec string split into its kind, its bare argument and its key=value pairs.
struct InputSpec {
    std::string kind;                                       // "gpio", "hid", ...
    std::string arg;                                        // evdev path / mock file (no '=')
    std::vector<std::pair<std::string, std::string>> params; // in spec order
    const std::string* find(const std::string& key) const;
};
bool parse_input_spec(const std::string& spec, InputSpec* out, std::string* error);

int64_t monotonic_now_ns();

} // namespace pl
