// reopener.cpp: see reopener.h.
#include "input/reopener.h"

namespace pl {

Reopener make_reopener(int reopen_interval_ms) {
    Reopener r;
    r.interval_ns = int64_t(reopen_interval_ms) * 1'000'000;
    return r;
}

bool reopen_due(const Reopener& r, int64_t now_ns) { return !r.open && now_ns >= r.retry_at_ns; }

bool reopen_result(Reopener& r, bool opened, int64_t now_ns, std::vector<InputEvent>* out) {
    if (r.open) return true; // nothing was lost
    if (!opened) {
        ++r.failed_tries;
        r.retry_at_ns = now_ns + r.interval_ns;
        return false;
    }
    r.open = true;
    r.retry_at_ns = -1;
    ++r.reconnects;
    out->push_back({InputEventType::connected, 0, now_ns});
    return true;
}

void reopen_lost(Reopener& r, int64_t now_ns, std::vector<InputEvent>* out) {
    if (!r.open) return; // already closed: one `lost` per loss
    r.open = false;
    r.retry_at_ns = now_ns + r.interval_ns;
    out->push_back({InputEventType::lost, 0, now_ns});
}

int64_t reopen_deadline(const Reopener& r) { return r.open ? -1 : r.retry_at_ns; }

} // namespace pl
