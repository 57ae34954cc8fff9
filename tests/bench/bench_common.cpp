// bench_common.cpp: mask scores, timing medians, CSV output and the GL target (bench_common.h).
#include "bench_common.h"
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>
#include "render/image_load.h"

namespace pl::bench {

std::vector<int> chessboard_distance(const std::vector<unsigned char>& mask, unsigned char target, int width,
                                     int height, int cap) {
    const size_t n = size_t(width) * size_t(height);
    std::vector<int> d(n, cap);
    bool any = false;
    for (size_t k = 0; k < n; ++k)
        if ((mask[k] != 0) == (target != 0)) {
            d[k] = 0;
            any = true;
        }
    if (!any) return d;
    auto at = [&](int i, int j) -> int& {
        i = i < 0 ? i + width : (i >= width ? i - width : i);
        return d[size_t(j) * size_t(width) + size_t(i)];
    };
    // Two-pass chamfer with unit weights on all eight neighbours is the exact chessboard
    // distance on a plane; the horizontal wrap needs the passes repeated until nothing changes.
    for (int iteration = 0; iteration < 8; ++iteration) {
        bool changed = false;
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
                int& v = at(i, j);
                int best = std::min(v, at(i - 1, j) + 1);
                if (j > 0) best = std::min({best, at(i - 1, j - 1) + 1, at(i, j - 1) + 1, at(i + 1, j - 1) + 1});
                if (best < v) {
                    v = best;
                    changed = true;
                }
            }
        for (int j = height - 1; j >= 0; --j)
            for (int i = width - 1; i >= 0; --i) {
                int& v = at(i, j);
                int best = std::min(v, at(i + 1, j) + 1);
                if (j + 1 < height)
                    best = std::min({best, at(i - 1, j + 1) + 1, at(i, j + 1) + 1, at(i + 1, j + 1) + 1});
                if (best < v) {
                    v = best;
                    changed = true;
                }
            }
        if (!changed) break;
    }
    return d;
}

MaskScore score_mask(const std::vector<unsigned char>& truth, const std::vector<unsigned char>& predicted, int width,
                     int height, DistanceCache* cache) {
    DistanceCache local;
    if (!cache) cache = &local;
    if (cache->truth != &truth) *cache = DistanceCache{&truth, {}, {}};
    MaskScore s;
    int64_t both = 0, either = 0;
    bool wrong_lit = false, wrong_unlit = false; // predicted lit where truly unlit / the reverse
    for (size_t k = 0; k < truth.size(); ++k) {
        const bool t = truth[k] != 0, p = predicted[k] != 0;
        s.truth_lit += t;
        s.predicted_lit += p;
        both += t && p;
        either += t || p;
        if (t != p) {
            ++s.wrong;
            (p ? wrong_lit : wrong_unlit) = true;
        }
    }
    s.iou = either == 0 ? 1.0 : double(both) / double(either);
    if (s.wrong == 0) return s;
    if (wrong_lit && cache->to_lit.empty()) cache->to_lit = chessboard_distance(truth, 255, width, height, width);
    if (wrong_unlit && cache->to_unlit.empty()) cache->to_unlit = chessboard_distance(truth, 0, width, height, width);
    const std::vector<int>& to_lit = cache->to_lit;
    const std::vector<int>& to_unlit = cache->to_unlit;
    for (size_t k = 0; k < truth.size(); ++k) {
        const bool t = truth[k] != 0, p = predicted[k] != 0;
        if (t == p) continue;
        s.max_distance = std::max(s.max_distance, p ? to_lit[k] : to_unlit[k]);
    }
    return s;
}

double median_of(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double median_us(const std::function<void()>& fn, int min_reps, int max_reps, double budget_s) {
    using clock = std::chrono::steady_clock;
    std::vector<double> t;
    const clock::time_point start = clock::now();
    while (int(t.size()) < max_reps) {
        const clock::time_point a = clock::now();
        fn();
        const clock::time_point b = clock::now();
        t.push_back(std::chrono::duration<double, std::micro>(b - a).count());
        if (int(t.size()) >= min_reps && std::chrono::duration<double>(b - start).count() > budget_s) break;
    }
    return median_of(t);
}

bool CsvFile::open(const std::string& path, const std::vector<std::string>& header, std::string* error) {
    f_ = std::fopen(path.c_str(), "w");
    if (!f_) {
        *error = path + ": cannot write";
        return false;
    }
    columns_ = header.size();
    row(header);
    return true;
}

void CsvFile::row(const std::vector<std::string>& fields) {
    if (!f_) return;
    for (size_t i = 0; i < fields.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", fields[i].c_str());
    for (size_t i = fields.size(); i < columns_; ++i) std::fprintf(f_, ",");
    std::fprintf(f_, "\n");
    std::fflush(f_);
}

CsvFile::~CsvFile() {
    if (f_) std::fclose(f_);
}

std::string fmt(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string fmt(int64_t v) { return std::to_string(v); }

std::string fmt_exact(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

bool load_mask(const std::string& path, std::vector<unsigned char>* mask, int* width, int* height,
               std::string* error) {
    Image img;
    if (!load_image(path, ImageLoadOptions{}, &img, error)) return false;
    *width = img.width;
    *height = img.height;
    mask->resize(size_t(img.width) * size_t(img.height));
    for (size_t k = 0; k < mask->size(); ++k) (*mask)[k] = img.rgba[k * 4] > 127 ? 255 : 0;
    return true;
}

Light nudged_light(const Light& l, int k) {
    Light m = l;
    const double step = 1e-3 * double(k % 64);
    if (m.type == LightType::sun)
        m.azimuth_deg += step;
    else
        m.position.x += 1e-4 * double(k % 64);
    return m;
}

std::string check_quads(const Highlight& h, int width, int height) {
    bool outside = false;
    for (const HighlightPiece& p : h.pieces) {
        for (const glm::dvec3& v : p.polygon)
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return "nan";
        for (const PanoQuad& q : p.quads)
            for (const QuadVertex& v : q.v) {
                if (!std::isfinite(v.px.x) || !std::isfinite(v.px.y) || !std::isfinite(v.irradiance)) return "nan";
                if (v.px.x < -1e-6 || v.px.x > width + 1e-6 || v.px.y < -1e-6 || v.px.y > height + 1e-6)
                    outside = true;
            }
    }
    return outside ? "outside" : "ok";
}

bool make_target(int width, int height, Target* out, std::string* error) {
    out->width = width;
    out->height = height;
    glGenTextures(1, &out->texture);
    glBindTexture(GL_TEXTURE_2D, out->texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &out->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, out->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, out->texture, 0);
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) *error = "offscreen target " + std::to_string(width) + "x" + std::to_string(height) + " incomplete";
    return ok;
}

void destroy_target(Target* t) {
    if (t->fbo) glDeleteFramebuffers(1, &t->fbo);
    if (t->texture) glDeleteTextures(1, &t->texture);
    *t = Target{};
}

void gl_finish() { glFinish(); }

} // namespace pl::bench
