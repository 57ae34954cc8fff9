// bench_geometry.cpp: microseconds per highlight recompute for each method (paper, quads with
// one and four windows, the exact method's polygons, the CPU oracle at a small size).
// Run: bench_geometry [--benchmark_filter=...]. Not a test: figures go in docs/geometry.md.
#include <benchmark/benchmark.h>
#include "geometry/highlight.h"
#include "geometry/raster.h"

namespace pl {
namespace {

// The truth cases' room (4 x 2.5 x 4 m), cylindrical 2048 x 512, with up to four windows:
// the paper's window on z_min and one on each other wall, lit by a sun that reaches them all
// but z_max's.
Scene bench_scene(int windows) {
    Scene s;
    s.room = {{-2, -1.5, -2}, {2, 1, 2}};
    s.panorama.frame = {Projection::cylindrical, 1.5, -1.5};
    const std::vector<std::vector<glm::dvec3>> all = {
        {{-0.6, -0.5, -2}, {0.6, -0.5, -2}, {0.6, 0.6, -2}, {-0.6, 0.6, -2}},
        {{-2, -0.5, 0.6}, {-2, -0.5, -0.6}, {-2, 0.6, -0.6}, {-2, 0.6, 0.6}},
        {{2, -0.5, -0.6}, {2, -0.5, 0.6}, {2, 0.6, 0.6}, {2, 0.6, -0.6}},
        {{-0.5, 1, -0.5}, {0.5, 1, -0.5}, {0.5, 1, 0.5}, {-0.5, 1, 0.5}},
    };
    const Face faces[] = {Face::z_min, Face::x_min, Face::x_max, Face::y_max};
    for (int i = 0; i < windows; ++i) {
        Window w;
        w.corners = all[static_cast<size_t>(i)];
        w.face = faces[i];
        s.windows.push_back(w);
    }
    return s;
}

Light bench_sun(double az) {
    Light l;
    l.type = LightType::sun;
    l.azimuth_deg = az;
    l.elevation_deg = 35;
    return l;
}

void run_method(benchmark::State& state, Method method, int windows, const TessOptions& tess = {}) {
    const Scene s = bench_scene(windows);
    double az = 20.0;
    int quads = 0;
    for (auto _ : state) {
        // A light that moves each time, as under a knob, so nothing is cached.
        az = az > 40.0 ? 20.0 : az + 0.01;
        Light l = bench_sun(az);
        if (windows > 1) l.azimuth_deg = az - 30.0; // x_min, x_max, z_min and the ceiling all lit
        const Highlight h = compute_highlight(s, l, method, 2048, 512, tess);
        quads = h.quad_count();
        benchmark::DoNotOptimize(h.pieces.data());
    }
    state.counters["quads"] = quads;
}

void BM_paper_1window(benchmark::State& st) { run_method(st, Method::paper, 1); }
void BM_quads_1window(benchmark::State& st) { run_method(st, Method::quads, 1); }
void BM_quads_4windows(benchmark::State& st) { run_method(st, Method::quads, 4); }
void BM_quads_4windows_level4(benchmark::State& st) { run_method(st, Method::quads, 4, TessOptions{4, 0.1}); }
void BM_exact_polygons_4windows(benchmark::State& st) { run_method(st, Method::exact, 4); }

void BM_light_beams_4windows(benchmark::State& state) {
    const Scene s = bench_scene(4);
    for (auto _ : state) benchmark::DoNotOptimize(light_beams(s, bench_sun(-10)).data());
}

void BM_oracle_512x128(benchmark::State& state) {
    const Scene s = bench_scene(1);
    for (auto _ : state) benchmark::DoNotOptimize(oracle_mask(s, bench_sun(20), 512, 128).data());
}

void BM_rasterize_quads_4windows_512x128(benchmark::State& state) {
    const Scene s = bench_scene(4);
    const Highlight h = compute_highlight(s, bench_sun(-10), Method::quads, 512, 128);
    for (auto _ : state) benchmark::DoNotOptimize(rasterize_highlight(h, 512, 128).data());
}

BENCHMARK(BM_paper_1window)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_quads_1window)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_quads_4windows)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_quads_4windows_level4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_exact_polygons_4windows)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_light_beams_4windows)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_oracle_512x128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rasterize_quads_4windows_512x128)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace pl

BENCHMARK_MAIN();
