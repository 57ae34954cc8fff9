// shader_emulation.h: a CPU copy of shaders/lightmap_exact.frag.glsl's mask arithmetic, with
// every operation rounded to a chosen floating-point format: fp64 (the oracle's precision),
// fp32 (GLSL highp) or fp16 (a 10-bit mantissa, range +-65504: mediump as fp16 GPUs implement
// it). The renderer has no precision define, so the precision sweep runs this copy. sin, cos
// and sqrt are rounded correctly from the exact value, which real fp16 hardware is not: the
// fp16 figures are a lower bound on what such a GPU gets wrong.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>
#include "geometry/highlight.h"

namespace pl::bench {

struct RoundFp64 {
    static double r(double x) { return x; }
};
struct RoundFp32 {
    static double r(double x) { return double(static_cast<float>(x)); }
};
struct RoundFp16 {
    static double r(double x) {
        const double a = std::fabs(x);
        if (std::isnan(x)) return x;
        if (a < 6.103515625e-05) return std::nearbyint(x * 16777216.0) / 16777216.0; // subnormals: 2^-24 grid
        uint64_t b;
        std::memcpy(&b, &x, sizeof b);
        b += uint64_t(1) << 41;            // round the 52-bit mantissa to 10 bits (half up)
        b &= ~((uint64_t(1) << 42) - 1);
        std::memcpy(&x, &b, sizeof b);
        if (std::fabs(x) > 65504.0) return x > 0 ? std::numeric_limits<double>::infinity()
                                                  : -std::numeric_limits<double>::infinity();
        return x;
    }
};

// A number whose every operation result is rounded by P.
template <class P>
struct Num {
    double v;
    Num(double x = 0.0) : v(P::r(x)) {}
};
template <class P> Num<P> operator+(Num<P> a, Num<P> b) { return Num<P>(a.v + b.v); }
template <class P> Num<P> operator-(Num<P> a, Num<P> b) { return Num<P>(a.v - b.v); }
template <class P> Num<P> operator*(Num<P> a, Num<P> b) { return Num<P>(a.v * b.v); }
template <class P> Num<P> operator/(Num<P> a, Num<P> b) { return Num<P>(a.v / b.v); }

// The `exact` light map mask at width x height (row 0 at the top), computed as the shader does
// with uniforms (room, frame, planes) rounded to P as well.
template <class P>
std::vector<unsigned char> shader_exact_mask(const Scene& scene, const Light& light, int width, int height) {
    using T = Num<P>;
    std::vector<unsigned char> mask(size_t(width) * size_t(height), 0);
    const std::vector<Beam> beams = light_beams(scene, light);
    if (beams.empty()) return mask;
    const bool cyl = scene.panorama.frame.projection == Projection::cylindrical;
    const T top(scene.panorama.frame.top), bottom(scene.panorama.frame.bottom);
    const T rmin[3] = {T(scene.room.min.x), T(scene.room.min.y), T(scene.room.min.z)};
    const T rmax[3] = {T(scene.room.max.x), T(scene.room.max.y), T(scene.room.max.z)};
    const T pi(3.14159265358979), half(0.5), W{double(width)}, H{double(height)};
    struct P4 { T n[3]; T d; };
    std::vector<std::vector<P4>> planes;
    std::vector<int> window_face;
    for (const Beam& b : beams) {
        std::vector<P4> v;
        for (const BeamPlane& p : b.planes) v.push_back({{T(p.n.x), T(p.n.y), T(p.n.z)}, T(p.d)});
        planes.push_back(v);
        window_face.push_back(static_cast<int>(b.face));
    }
    std::vector<T> hx(size_t(width), T(0)), hz(size_t(width), T(0));
    for (int i = 0; i < width; ++i) {
        const T u = T(i + 0.5) / W;
        const T phi = (u - half) * (T(2.0) * pi);
        hx[size_t(i)] = T(std::sin(phi.v));
        hz[size_t(i)] = T(-std::cos(phi.v));
    }
    for (int j = 0; j < height; ++j) {
        const T v = T(j + 0.5) / H;
        T t_row(0), ce(0), se(0);
        if (cyl) {
            t_row = top + (bottom - top) * v;
        } else {
            const T el = (half - v) * pi;
            ce = T(std::cos(el.v));
            se = T(std::sin(el.v));
        }
        for (int i = 0; i < width; ++i) {
            T d[3];
            if (cyl) {
                const T x = hx[size_t(i)], y = t_row, z = hz[size_t(i)];
                const T len2 = x * x + y * y + z * z;
                const T inv = T(1.0 / std::sqrt(len2.v)); // inversesqrt
                d[0] = x * inv;
                d[1] = y * inv;
                d[2] = z * inv;
            } else {
                d[0] = hx[size_t(i)] * ce;
                d[1] = se;
                d[2] = hz[size_t(i)] * ce;
            }
            T t(1e30);
            int face = -1;
            for (int a = 0; a < 3; ++a) {
                if (d[a].v > 0.0) {
                    const T tt = rmax[a] / d[a];
                    if (tt.v < t.v) { t = tt; face = 2 * a + 1; }
                } else if (d[a].v < 0.0) {
                    const T tt = rmin[a] / d[a];
                    if (tt.v < t.v) { t = tt; face = 2 * a; }
                }
            }
            const T p[3] = {d[0] * t, d[1] * t, d[2] * t};
            bool lit_any = false;
            for (size_t b = 0; b < planes.size() && !lit_any; ++b) {
                bool lit = face != window_face[b];
                for (const P4& pl : planes[b]) {
                    if (!lit) break;
                    const T s = pl.n[0] * p[0] + pl.n[1] * p[1] + pl.n[2] * p[2] + pl.d;
                    lit = s.v >= 0.0;
                }
                lit_any = lit;
            }
            if (lit_any) mask[size_t(j) * size_t(width) + size_t(i)] = 255;
        }
    }
    return mask;
}

} // namespace pl::bench
