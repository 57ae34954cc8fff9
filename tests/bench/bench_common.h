// bench_common.h: what the benchmark suite's parts share: mask scores against a truth mask
// (1 - IoU and the largest Chebyshev distance of a wrong texel from the true edge, wrapping at
// the seam, as docs/truth.md defines them), medians of repeated timings, CSV
// files, and the headless GL context with an offscreen target.
#pragma once
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>
#include "geometry/highlight.h"
#include "scene/scene.h"

namespace pl::bench {

struct SuiteOptions {
    std::string out_dir;
    std::string content_dir;
    std::string truth_dir;
    bool quick = false;
};

// How a prediction compares with the truth mask (both 0/255, width * height).
struct MaskScore {
    double iou = 1.0;          // 1 when both are empty
    int64_t wrong = 0;         // texels that differ
    int max_distance = 0;      // largest Chebyshev distance of a wrong texel to the nearest truth
                               // texel of the other class; `width` when that class is empty
    int64_t truth_lit = 0, predicted_lit = 0;
};
// The truth's distance maps, kept between calls that score several predictions against the
// same truth (computed on first need; a different truth object resets them).
struct DistanceCache {
    const std::vector<unsigned char>* truth = nullptr;
    std::vector<int> to_lit, to_unlit;
};
MaskScore score_mask(const std::vector<unsigned char>& truth, const std::vector<unsigned char>& predicted, int width,
                     int height, DistanceCache* cache = nullptr);

// Chessboard distance of every texel to the nearest texel where `is_target` holds (wrapping
// horizontally, clamped vertically); `cap` where there is none.
std::vector<int> chessboard_distance(const std::vector<unsigned char>& mask, unsigned char target, int width,
                                     int height, int cap);

// Runs `fn` at least `min_reps` times and until `budget_s` seconds or `max_reps` runs have
// passed; returns the median duration of one run in microseconds.
double median_us(const std::function<void()>& fn, int min_reps, int max_reps, double budget_s);
double median_of(std::vector<double> v);

// A CSV file: header once, then rows of already formatted fields. False with `error` set when
// the file cannot be opened.
class CsvFile {
public:
    bool open(const std::string& path, const std::vector<std::string>& header, std::string* error);
    void row(const std::vector<std::string>& fields);
    ~CsvFile();
    CsvFile() = default;
    CsvFile(const CsvFile&) = delete;
    CsvFile& operator=(const CsvFile&) = delete;

private:
    std::FILE* f_ = nullptr;
    size_t columns_ = 0;
};
std::string fmt(double v);           // %.6g; "nan" / "inf" spelled out
std::string fmt(int64_t v);
std::string fmt_exact(double v);     // %.12g, for swept values such as 90 + 1e-9
inline std::string fmt(int v) { return fmt(int64_t(v)); }

// Reads the first channel of an 8-bit image (truth mask.png) as 0/255.
bool load_mask(const std::string& path, std::vector<unsigned char>* mask, int* width, int* height,
               std::string* error);

// A light a little moved from `l` (step k), so every update is a real redraw.
Light nudged_light(const Light& l, int k);

// The geometry's quads, each vertex checked: returns "ok", "nan" (a non-finite value) or
// "outside" (a vertex outside [0, W] x [0, H] by more than 1e-6 px).
std::string check_quads(const Highlight& h, int width, int height);

// An offscreen RGBA target of width x height in the current GL context.
struct Target {
    unsigned fbo = 0, texture = 0;
    int width = 0, height = 0;
};
bool make_target(int width, int height, Target* out, std::string* error);
void destroy_target(Target* t);
void gl_finish();

// The parts of the suite (bench_accuracy.cpp, bench_sweep.cpp, bench_frame.cpp). Each writes
// its CSV files into options.out_dir and returns false with `error` set on failure.
bool run_accuracy(const SuiteOptions& options, std::string* error);
bool run_stability(const SuiteOptions& options, std::string* error);
bool run_precision(const SuiteOptions& options, std::string* error);
bool run_frame(const SuiteOptions& options, std::string* error);

} // namespace pl::bench
