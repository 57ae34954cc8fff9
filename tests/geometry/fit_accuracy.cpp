// fit_accuracy.cpp: `panolight fit`'s error against the noise on the marked pixels, on generated
// rooms of known geometry (fit_cases.h), 4096-wide panoramas, both projections. Prints CSV:
//   noise_px,rooms,floor_rel_median,floor_rel_p95,floor_rel_max,floor3_rel_max,ceiling_m_median,
//   ceiling_m_p95,ceiling_m_max,window_m_median,window_m_p95,window_m_max
// floor_rel_* is over the rooms with all four floor corners marked, floor3_rel_max the worst of
// those with three (the fourth corner then rests on single marks); ceiling_* over the rooms
// whose ceiling corners were marked (not given as a height).
// scripts/fit_accuracy_chart.py runs it and draws docs/img/fit_accuracy.svg.
//   fit_accuracy [ROOMS_PER_PROJECTION (default 200)] [MAX_WALL_M (default 4: rooms up to 8 m)]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include "fit_cases.h"

namespace {

struct Stats {
    double median, p95, max;
};
Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    if (v.empty()) return {0, 0, 0};
    auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * static_cast<double>(v.size() - 1) + 0.5))]; };
    return {q(0.5), q(0.95), v.back()};
}

} // namespace

int main(int argc, char** argv) {
    const int rooms = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
    const double max_wall = argc > 2 ? std::max(1.7, std::atof(argv[2])) : 4.0;
    std::printf("noise_px,rooms,floor_rel_median,floor_rel_p95,floor_rel_max,floor3_rel_max,ceiling_m_median,"
                "ceiling_m_p95,ceiling_m_max,window_m_median,window_m_p95,window_m_max\n");
    for (double noise : {0.0, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
        std::vector<double> floor, floor3, ceiling, window;
        int failed = 0;
        for (int k = 0; k < rooms; ++k)
            for (bool cyl : {false, true}) {
                const pl::test::FitCase c = pl::test::make_fit_case(static_cast<uint32_t>(1000 + k), noise, cyl, max_wall);
                pl::FitResult r;
                std::string err;
                pl::FitOptions o;
                o.max_residual_px = 1e9; // measure, do not refuse
                if (!pl::fit_room(c.input, o, &r, &err)) {
                    std::fprintf(stderr, "noise %g room %d: %s\n", noise, k, err.c_str());
                    ++failed;
                    continue;
                }
                const pl::test::FitErrors e = pl::test::fit_errors(c, r.scene);
                (c.input.floor.size() == 4 ? floor : floor3).push_back(e.floor_rel);
                if (!c.input.ceiling.empty()) ceiling.push_back(e.ceiling_m);
                window.push_back(e.window_m);
            }
        const Stats f = stats(floor), f3 = stats(floor3), c = stats(ceiling), w = stats(window);
        std::printf("%g,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", noise, window.size(), f.median, f.p95,
                    f.max, f3.max, c.median, c.p95, c.max, w.median, w.p95, w.max);
        if (failed) std::fprintf(stderr, "noise %g: %d fits failed\n", noise, failed);
    }
    return 0;
}
