// bench_input.cpp: input decoding speed. Decoder throughput in edges per second (the issue
// asks for >= 20,000 edges/s on one core), and event-to-output latency: the time from handing
// a backend's decoding path one raw event (edge, HID report, evdev frame, key) to having the
// InputEvent, i.e. what input adds on top of the kernel's wake-up.
#include <benchmark/benchmark.h>
#include <linux/input-event-codes.h>

#include "input/evdev_translate.h"
#include "input/hid_descriptor.h"
#include "input/input.h"
#include "input/quadrature.h"

namespace pl {
namespace {

constexpr int kCycle[4] = {0b00, 0b10, 0b11, 0b01};

void BM_QuadratureDecoder(benchmark::State& state) {
    const int edges_per_detent = int(state.range(0));
    QuadratureDecoder dec({edges_per_detent, 0, false});
    dec.set_state(0);
    int phase = 0;
    int64_t detents = 0;
    for (auto _ : state) {
        for (int k = 0; k < 1024; ++k) {
            phase = (phase + 1) & 3;
            detents += dec.feed(kCycle[phase]);
        }
        benchmark::DoNotOptimize(detents);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * 1024);
    state.counters["edges_per_s"] = benchmark::Counter(double(state.iterations()) * 1024, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_QuadratureDecoder)->Arg(4)->Arg(2)->Arg(1);

// The whole gpio path after the read: v1 merge of two lines' edges, encoder core, events out.
void BM_GpioEdgesMergedAndDecoded(benchmark::State& state) {
    EncoderConfig c;
    c.quadrature = {4, 3, false};
    EncoderCore core(c);
    core.start(1, 1, 1, 0);
    std::vector<LineEdge> pending, ready;
    std::vector<InputEvent> out;
    int64_t t = 0;
    for (auto _ : state) {
        // 16 detents clockwise, A's queue then B's queue, as read fd by fd
        for (int d = 0; d < 16; ++d) {
            pending.push_back({EncoderLine::a, 0, t += 50});
            pending.push_back({EncoderLine::a, 1, t += 100});
        }
        int64_t tb = t - 16 * 150 + 50;
        for (int d = 0; d < 16; ++d) {
            pending.push_back({EncoderLine::b, 0, tb});
            pending.push_back({EncoderLine::b, 1, tb + 100});
            tb += 150;
        }
        ready.clear();
        merge_line_edges(&pending, t + 1000, &ready);
        out.clear();
        for (const LineEdge& e : ready) core.edge(e.line, e.level, e.t_ns, &out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["edges_per_s"] = benchmark::Counter(double(state.iterations()) * 64, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GpioEdgesMergedAndDecoded);

// Latency: one detent's final edge in, its rotate event out.
void BM_LatencyGpioEdgeToEvent(benchmark::State& state) {
    EncoderConfig c;
    c.quadrature = {1, 3, false}; // every edge is a detent, so every call produces an event
    EncoderCore core(c);
    core.start(1, 1, 1, 0);
    std::vector<InputEvent> out;
    out.reserve(4);
    int phase = 2, t = 0;
    for (auto _ : state) {
        const int next = kCycle[(phase + 1) & 3];
        const int prev = kCycle[phase];
        const EncoderLine line = ((next ^ prev) & 2) ? EncoderLine::a : EncoderLine::b;
        out.clear();
        core.edge(line, line == EncoderLine::a ? (next >> 1) & 1 : next & 1, ++t, &out);
        phase = (phase + 1) & 3;
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_LatencyGpioEdgeToEvent);

void BM_LatencyHidReportToEvent(benchmark::State& state) {
    const auto d = builtin_hid_descriptor(HidKnobKind::radial);
    HidReportLayout layout;
    std::string e;
    parse_hid_descriptor(d.data(), d.size(), &layout, &e);
    HidKnobDecoder dec;
    dec.configure(layout, HidKnobKind::radial, 1, &e);
    const uint8_t report[9] = {0x01, 0x00, 0x01, 0x00, 0, 0, 0, 0, 0};
    std::vector<InputEvent> out;
    out.reserve(4);
    for (auto _ : state) {
        out.clear();
        dec.decode(report, sizeof report, 1, &out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_LatencyHidReportToEvent);

void BM_LatencyEvdevFrameToEvent(benchmark::State& state) {
    EvdevTranslator tr;
    std::vector<InputEvent> out;
    out.reserve(4);
    for (auto _ : state) {
        out.clear();
        tr.feed(EV_REL, REL_DIAL, 1, 1, &out);
        tr.feed(EV_SYN, SYN_REPORT, 0, 1, &out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_LatencyEvdevFrameToEvent);

void BM_LatencyKeyboardToEvent(benchmark::State& state) {
    InputOptions o;
    std::string e;
    auto kb = open_input("keyboard", o, &e);
    std::vector<InputEvent> out;
    out.reserve(4);
    const std::vector<KeyEvent> keys = {{KeyEvent::right, true, 1}};
    for (auto _ : state) {
        out.clear();
        kb->feed_keys(keys);
        kb->dispatch(2, &out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_LatencyKeyboardToEvent);

} // namespace
} // namespace pl

BENCHMARK_MAIN();
