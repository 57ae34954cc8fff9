// image_mips.cpp: the CPU mip chain and the panorama decode on a worker (see image_mips.h).
#include "render/image_mips.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <cstdint>
#include <system_error>
#include <utility>

namespace pl {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// (a + b + 1) / 2 in each of the four bytes at once: a + b = (a ^ b) + 2 (a & b), so the mean
// rounded up is (a | b) - (a ^ b) / 2; the mask keeps each byte's shift out of its neighbour.
uint32_t mean_up(uint32_t a, uint32_t b) { return (a | b) - (((a ^ b) >> 1) & 0x7f7f7f7fu); }

uint32_t texel(const unsigned char* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// One 2x2 step; the parent's sides are even. Rows first, then the two rows' results.
Image half(const Image& parent) {
    Image out;
    out.width = parent.width / 2;
    out.height = parent.height / 2;
    out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
    const size_t in_row = size_t(parent.width) * 4;
    for (int y = 0; y < out.height; ++y) {
        const unsigned char* a = parent.rgba.data() + size_t(2 * y) * in_row;
        const unsigned char* b = a + in_row;
        unsigned char* o = out.rgba.data() + size_t(y) * size_t(out.width) * 4;
        for (int x = 0; x < out.width; ++x, a += 8, b += 8, o += 4) {
            const uint32_t v = mean_up(mean_up(texel(a), texel(a + 4)), mean_up(texel(b), texel(b + 4)));
            std::memcpy(o, &v, 4);
        }
    }
    return out;
}

// llvmpipe's blit for a side that does not halve: a bilinear sample at each texel's centre, the
// source coordinate in 1/256 texel (rounded), 8-bit weights; along x first, then along y.
struct Taps {
    std::vector<int> i0, i1, w;
};
Taps taps(int n_out, int n_in) {
    Taps t;
    for (int k = 0; k < n_out; ++k) {
        const double c = ((k + 0.5) / n_out * n_in - 0.5) * 256.0;
        const int fixed = std::max(0, int(std::floor(c + 0.5)));
        t.i0.push_back(std::min(fixed >> 8, n_in - 1));
        t.i1.push_back(std::min((fixed >> 8) + 1, n_in - 1));
        t.w.push_back(fixed & 255);
    }
    return t;
}
int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); } // >> floors, as llvmpipe's

Image resample(const Image& parent) {
    Image out;
    out.width = std::max(1, parent.width / 2);
    out.height = std::max(1, parent.height / 2);
    out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
    const Taps tx = taps(out.width, parent.width), ty = taps(out.height, parent.height);
    auto at = [&](int x, int y, int c) { return int(parent.rgba[(size_t(y) * size_t(parent.width) + size_t(x)) * 4 + size_t(c)]); };
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const int y0 = ty.i0[size_t(y)], y1 = ty.i1[size_t(y)], x0 = tx.i0[size_t(x)], x1 = tx.i1[size_t(x)];
                const int wx = tx.w[size_t(x)];
                const int top = lerp8(at(x0, y0, c), at(x1, y0, c), wx), bottom = lerp8(at(x0, y1, c), at(x1, y1, c), wx);
                out.rgba[(size_t(y) * size_t(out.width) + size_t(x)) * 4 + size_t(c)] =
                    static_cast<unsigned char>(lerp8(top, bottom, ty.w[size_t(y)]));
            }
    return out;
}

} // namespace

bool start_option(const char* name) {
    const char* env = std::getenv("PANOLIGHT_START");
    if (!env) return false;
    return (std::string(",") + env + ",").find(std::string(",") + name + ",") != std::string::npos;
}

int exact_mip_levels(int width, int height, int max_levels) {
    int n = 0;
    while (n < max_levels && n < 30 && width > 0 && height > 0 && width % (2 << n) == 0 && height % (2 << n) == 0) ++n;
    return n;
}

std::vector<Image> build_mip_chain(const Image& base, int levels) {
    std::vector<Image> out;
    if (base.width <= 0 || base.height <= 0 || base.rgba.size() != size_t(base.width) * size_t(base.height) * 4)
        return out;
    out.reserve(size_t(std::max(levels, 0)));
    for (int k = 0; k < levels; ++k) {
        const Image& parent = k == 0 ? base : out.back();
        // Even sides: the 2x2 step (the same result as resample's weights of 1/2, faster).
        out.push_back(parent.width % 2 == 0 && parent.height % 2 == 0 ? half(parent) : resample(parent));
    }
    return out;
}

PanoramaPrefetch::~PanoramaPrefetch() {
    if (thread_.joinable()) thread_.join();
}

void PanoramaPrefetch::start(const std::string& path, const ImageLoadOptions& options) {
    if (thread_.joinable()) thread_.join();
    path_ = path;
    options_ = options;
    started_ = true;
    try {
        thread_ = std::thread(&PanoramaPrefetch::work, this);
    } catch (const std::system_error&) {
        // No thread (a process at its thread limit): take() decodes in the caller instead.
    }
}

void PanoramaPrefetch::work() {
    const auto t0 = std::chrono::steady_clock::now();
    ok_ = load_image(path_, options_, &result_.image, &error_);
    decode_ms_ = ms_since(t0);
    if (!ok_) return;
    if (mips_wanted_.load() == 0) return;
    const auto t1 = std::chrono::steady_clock::now();
    result_.mips = build_mip_chain(result_.image, kCpuMipLevels);
    mips_ms_ = ms_since(t1);
}

bool PanoramaPrefetch::take(DecodedPanorama* out, std::string* error) {
    if (!started_) {
        *error = "no panorama was being decoded";
        return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (thread_.joinable()) thread_.join();
    else work();
    waited_ms_ = ms_since(t0);
    started_ = false;
    if (!ok_) {
        *error = error_;
        return false;
    }
    *out = std::move(result_);
    result_ = DecodedPanorama{};
    return true;
}

} // namespace pl
