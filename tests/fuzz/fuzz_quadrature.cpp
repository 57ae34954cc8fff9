// fuzz_quadrature.cpp: libFuzzer target for the quadrature decoder's edge stream: bytes become
// line levels and timestamps fed to the EncoderCore (decoder + debounce + long press), to a bare
// QuadratureDecoder and its mirror (reverse = 1), and through the libgpiod v1 timestamp merge.
// Input: byte 0 = config (steps, rest, reverse, sw_active, button), byte 1 = debounce, then two
// bytes per edge: line (A, B, SW or "poll timers"), level, and the time since the previous edge.
// Properties: never crashes; a transition yields -1, 0 or +1 detents; reversing the wiring
// negates every count; the merge keeps every edge and releases them in time order.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "input/quadrature.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) return 0;
    static const int kSteps[4] = {4, 2, 1, 3}; // 3 is invalid: valid_quadrature_config says so
    pl::EncoderConfig config;
    config.quadrature.edges_per_detent = kSteps[data[0] & 3];
    config.quadrature.rest_state = (data[0] >> 2) & 1 ? 0 : 3;
    config.quadrature.reverse = (data[0] >> 3) & 1;
    config.button_active_low = (data[0] >> 4) & 1;
    config.has_button = (data[0] >> 5) & 1;
    config.debounce_ns = int64_t(data[1]) * 100'000;
    config.long_press_ns = 800'000'000;
    if (!pl::valid_quadrature_config(config.quadrature)) return 0;

    pl::QuadratureConfig mirrored = config.quadrature;
    mirrored.reverse = !mirrored.reverse;
    pl::QuadratureDecoder plain(config.quadrature), mirror(mirrored);
    pl::EncoderCore core(config);
    int a = (config.quadrature.rest_state >> 1) & 1, b = config.quadrature.rest_state & 1;
    core.start(a, b, config.button_active_low ? 1 : 0, 0);
    plain.set_state(a << 1 | b);
    mirror.set_state(a << 1 | b);

    std::vector<pl::InputEvent> events;
    // The backend runs due timers (debounce end, long press) at their deadline, before it reads
    // a later edge; a timer that stays due after it ran would spin the run loop.
    auto run_due = [&](int64_t until) {
        int spins = 0;
        for (int64_t due = core.next_deadline(); due >= 0 && due <= until; due = core.next_deadline()) {
            core.poll(due, &events);
            if (++spins > 8) pl::fuzz::fail("a timer stays due after it ran", std::to_string(due));
        }
    };
    std::vector<pl::LineEdge> pending, ready;
    size_t edges = 0;
    int64_t t = 0;
    for (size_t i = 2; i + 1 < size; i += 2) {
        const int line = data[i] & 3;
        const int level = (data[i] >> 2) & 1;
        t += (int64_t(data[i] >> 3) << 8 | data[i + 1]) * 10'000; // up to ~80 ms per edge
        run_due(t);
        if (line == 3) {
            core.poll(t, &events);
            pl::merge_line_edges(&pending, t, &ready);
            continue;
        }
        core.edge(static_cast<pl::EncoderLine>(line), level, t, &events);
        // The v1 merge sees edges read fd by fd: stamp A's edges slightly late to reorder them.
        pending.push_back({static_cast<pl::EncoderLine>(line), level, line == 0 ? t + 5'000 : t});
        ++edges;
        if (line == 2) continue;
        (line == 0 ? a : b) = level;
        const int d1 = plain.feed(a << 1 | b);
        const int d2 = mirror.feed(a << 1 | b);
        if (d1 < -1 || d1 > 1) pl::fuzz::fail("a transition gave more than one detent", std::to_string(d1));
        if (d2 != -d1) pl::fuzz::fail("reverse=1 does not negate the count", std::to_string(d1) + " vs " + std::to_string(d2));
    }
    run_due(t + 10'000'000'000);
    pl::merge_line_edges(&pending, t + 10'000'000'000, &ready);
    if (!pending.empty() || ready.size() != edges) pl::fuzz::fail("merge lost or kept edges", std::to_string(edges));
    if (!std::is_sorted(ready.begin(), ready.end(), [](const pl::LineEdge& x, const pl::LineEdge& y) { return x.t_ns < y.t_ns; }))
        pl::fuzz::fail("merge released edges out of order", "");
    for (size_t i = 1; i < events.size(); ++i)
        if (events[i].t_ns < events[i - 1].t_ns) pl::fuzz::fail("encoder events out of time order", "");
    if (plain.invalid_transitions() != mirror.invalid_transitions())
        pl::fuzz::fail("reverse=1 changes the invalid-transition count", "");
    core.lose(t, &events);
    return 0;
}
