// hwsim_input_events.cpp: runs one of panolight's own input backends (pl_input's open_input,
// the libgpiod or hidapi code the app uses) against the kernel devices of the hwsim guest,
// with the same poll-then-dispatch loop contract as the app's run loop (platform/input/include/input/input.h),
// and reports what it decoded. The lane's tests compare that with what the drivers injected.
//
// --busy-ms N stands in for a frame's work: after poll() wakes, the loop is busy N ms before
// it dispatches, as the player is while it renders; backends must decode the same then.
//
// Output: one JSON line per event ({"t_ns":..,"type":"rotate","detents":n}) with --events, and
// at the end (after --duration-ms, or on SIGTERM) one summary line:
//   {"detents":N,"rotate_events":N,"presses":N,"releases":N,"long_presses":N,"lost":N,
//    "connected":N,"max_reconnect_ms":N,"invalid_transitions":N,"bounces_rejected":N,
//    "lost_events":N,"reconnects":N,"reports_rejected":N}
// max_reconnect_ms: the longest time from a `lost` event to the next `connected` one.
#include <poll.h>
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "input/input.h"

namespace {

volatile sig_atomic_t g_stop = 0;
void on_stop(int) { g_stop = 1; }

struct Tally {
    int64_t detents = 0;
    long rotate_events = 0, presses = 0, releases = 0, long_presses = 0, lost = 0, connected = 0;
    int64_t lost_at_ns = -1;
    int64_t max_reconnect_ns = 0;
};

void count(const pl::InputEvent& e, Tally* tally) {
    switch (e.type) {
    case pl::InputEventType::rotate: tally->detents += e.detents; ++tally->rotate_events; break;
    case pl::InputEventType::press: ++tally->presses; break;
    case pl::InputEventType::release: ++tally->releases; break;
    case pl::InputEventType::long_press: ++tally->long_presses; break;
    case pl::InputEventType::lost:
        ++tally->lost;
        tally->lost_at_ns = e.t_ns;
        break;
    case pl::InputEventType::connected:
        ++tally->connected;
        if (tally->lost_at_ns >= 0)
            tally->max_reconnect_ns = std::max(tally->max_reconnect_ns, e.t_ns - tally->lost_at_ns);
        tally->lost_at_ns = -1;
        break;
    }
}

} // namespace

int main(int argc, char** argv) {
    std::string spec;
    long duration_ms = 10000;
    bool print_events = false;
    long busy_ms = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--input" && i + 1 < argc) spec = argv[++i];
        else if (flag == "--duration-ms" && i + 1 < argc) duration_ms = std::atol(argv[++i]);
        else if (flag == "--events") print_events = true;
        else if (flag == "--busy-ms" && i + 1 < argc) busy_ms = std::atol(argv[++i]);
        else {
            std::fprintf(stderr, "usage: hwsim_input_events --input SPEC [--duration-ms N] [--events] [--busy-ms N]\n");
            return 2;
        }
    }
    if (spec.empty()) {
        std::fprintf(stderr, "hwsim_input_events: --input SPEC is required\n");
        return 2;
    }
    struct sigaction stop{};
    stop.sa_handler = on_stop;
    ::sigaction(SIGTERM, &stop, nullptr);
    ::sigaction(SIGINT, &stop, nullptr);

    std::string error;
    std::unique_ptr<pl::InputBackend> backend = pl::open_input(spec, pl::InputOptions{}, &error);
    if (!backend) {
        std::fprintf(stderr, "hwsim_input_events: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "hwsim_input_events: opened %s backend\n", backend->name());

    Tally tally;
    std::vector<pl::InputEvent> events;
    const int64_t end_ns = pl::monotonic_now_ns() + duration_ms * 1000000;
    while (!g_stop) {
        const int64_t now = pl::monotonic_now_ns();
        if (now >= end_ns) break;
        int64_t wait_ns = end_ns - now;
        const int64_t deadline = backend->next_deadline_ns();
        if (deadline >= 0) wait_ns = std::min(wait_ns, std::max<int64_t>(0, deadline - now));
        pollfd p{backend->fd(), POLLIN, 0};
        const int timeout_ms = static_cast<int>((wait_ns + 999999) / 1000000);
        ::poll(&p, p.fd >= 0 ? 1 : 0, timeout_ms);
        if (busy_ms > 0) {
            timespec busy{busy_ms / 1000, (busy_ms % 1000) * 1000000};
            ::nanosleep(&busy, nullptr);
        }
        events.clear();
        backend->dispatch(pl::monotonic_now_ns(), &events);
        for (const pl::InputEvent& e : events) {
            count(e, &tally);
            if (print_events)
                std::printf("{\"t_ns\":%lld,\"type\":\"%s\",\"detents\":%d}\n",
                            static_cast<long long>(e.t_ns), pl::input_event_name(e.type), e.detents);
        }
        if (print_events) std::fflush(stdout);
    }
    const pl::InputHealth h = backend->health();
    std::printf("{\"detents\":%lld,\"rotate_events\":%ld,\"presses\":%ld,\"releases\":%ld,"
                "\"long_presses\":%ld,\"lost\":%ld,\"connected\":%ld,\"max_reconnect_ms\":%lld,"
                "\"invalid_transitions\":%llu,\"bounces_rejected\":%llu,\"lost_events\":%llu,"
                "\"reconnects\":%llu,\"reports_rejected\":%llu}\n",
                static_cast<long long>(tally.detents), tally.rotate_events, tally.presses,
                tally.releases, tally.long_presses, tally.lost, tally.connected,
                static_cast<long long>(tally.max_reconnect_ns / 1000000),
                static_cast<unsigned long long>(h.invalid_transitions),
                static_cast<unsigned long long>(h.bounces_rejected),
                static_cast<unsigned long long>(h.lost_events),
                static_cast<unsigned long long>(h.reconnects),
                static_cast<unsigned long long>(h.reports_rejected));
    return 0;
}
