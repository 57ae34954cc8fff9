// reopener.h: the reconnect state machine that every device backend (gpio, hid, evdev) and the
// mock backend share, pure so that it is tested alone (tests/input/test_reopener.cpp). The
// backend does the device calls; the Reopener decides when to try and which events to send.
//
//   open   --reopen_lost-------------------> closed (`lost` sent; next try one interval on)
//   closed --reopen_due, then the open fails-> closed (next try one interval on)
//   closed --reopen_due, then the open works-> open   (`connected` sent; reconnects + 1)
//
// A backend starts open: a device that is absent when the player starts is an error (input.h);
// one that vanishes later is looked for every interval until it is back.
#pragma once
#include <cstdint>
#include <vector>

#include "input/input_event.h"

namespace pl {

struct Reopener {
    bool open = true;
    int64_t interval_ns = 250'000'000; // InputOptions::reopen_interval_ms
    int64_t retry_at_ns = -1;          // closed: when to try again
    uint64_t reconnects = 0;           // times the device came back (InputHealth::reconnects)
    uint64_t failed_tries = 0;         // tries that found no device
};

Reopener make_reopener(int reopen_interval_ms);

// Closed and the next try is due at now_ns: the backend tries to open the device now.
bool reopen_due(const Reopener& r, int64_t now_ns);
// The outcome of that try. True when the device is back: `connected` was appended to *out.
bool reopen_result(Reopener& r, bool opened, int64_t now_ns, std::vector<InputEvent>* out);
// The device went away (read error, hang-up, node gone): appends `lost`, closes, and the
// first try comes one interval later. The backend sends its own releases first.
void reopen_lost(Reopener& r, int64_t now_ns, std::vector<InputEvent>* out);
// The next try while closed, -1 while open (the backend's own timers apply then).
int64_t reopen_deadline(const Reopener& r);

} // namespace pl
