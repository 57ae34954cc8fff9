// bench_control.cpp: what the controller costs per frame (interactive, demo with its solar
// position each frame, a takeover) and one solar_position() call. Not a test: a benchmark.
#include <benchmark/benchmark.h>
#include <vector>
#include "control/controller.h"
#include "control/solar.h"

namespace {

void solar_position_call(benchmark::State& state) {
    double t = pl::unix_from_utc(2026, 6, 21, 12, 0, 0.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(pl::solar_position(t, 48.137, 11.575));
        t += 1.0;
    }
}
BENCHMARK(solar_position_call);

// One 60 Hz frame with a detent every frame: the busiest interactive case.
void update_interactive_turning(benchmark::State& state) {
    pl::ControlSettings s;
    s.idle_timeout_s = 0.0;
    pl::Controller c(s, pl::Light{}, 0);
    int64_t now = 0;
    for (auto _ : state) {
        now += 16666667;
        const pl::InputEvent e{pl::InputEventType::rotate, 1, now};
        benchmark::DoNotOptimize(c.update(std::span<const pl::InputEvent>(&e, 1), now).light);
    }
}
BENCHMARK(update_interactive_turning);

void update_demo(benchmark::State& state) {
    pl::ControlSettings s;
    s.start_in_demo = true;
    pl::Controller c(s, pl::Light{}, 0);
    int64_t now = 0;
    for (auto _ : state) {
        now += 16666667;
        benchmark::DoNotOptimize(c.update({}, now).light);
    }
}
BENCHMARK(update_demo);

// Entering demo searches the day for the clock nearest the shown sun (~400 solar positions).
void enter_demo(benchmark::State& state) {
    pl::ControlSettings s;
    s.idle_timeout_s = 0.0;
    for (auto _ : state) {
        pl::Controller c(s, pl::Light{}, 0);
        c.enter_demo(0);
        benchmark::DoNotOptimize(c.update({}, 16666667).light);
    }
}
BENCHMARK(enter_demo);

} // namespace

BENCHMARK_MAIN();
