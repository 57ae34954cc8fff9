// bench_sweep.cpp: the light swept through the degenerate places (the angle between the light
// and the window's wall down to 0, a point light's distance from the window down to 0,
// elevation through 0 and +-90, azimuths exactly along the walls), in the truth cases' room
// with its one window. stability.csv: per method, 1 - IoU against the CPU oracle and a failure
// class (nothing, nan, outside, iou<0.5). precision.csv: the same lights with the geometry in
// double and in float (inputs and outputs rounded through float) and `exact` in the shader's
// arithmetic at fp64 / fp32 (highp) / fp16 (mediump), at 2048 and 8192 pixels across.
#include <algorithm>
#include <cmath>
#include "bench_common.h"
#include "geometry/raster.h"
#include "render/gl_program.h"
#include "render/lightmap_pass.h"
#include "shader_emulation.h"

namespace pl::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scene sweep_scene(Projection projection) {
    Scene s;
    s.room = {{-2, -1.5, -2}, {2, 1, 2}};
    s.panorama.frame = {projection, 1.5, -1.5};
    Window w;
    w.corners = {{-0.6, -0.5, -2}, {0.6, -0.5, -2}, {0.6, 0.6, -2}, {-0.6, 0.6, -2}};
    w.face = Face::z_min;
    s.windows.push_back(w);
    return s;
}

struct SweepPoint {
    std::string sweep;  // wall_angle, point_distance, elevation, azimuth
    double x;           // the swept value (degrees or metres)
    Light light;
    Projection projection;
};

Light sun(double az, double el) {
    Light l;
    l.type = LightType::sun;
    l.azimuth_deg = az;
    l.elevation_deg = el;
    return l;
}

std::vector<SweepPoint> sweep_points(bool quick) {
    std::vector<SweepPoint> v;
    // The angle alpha between the sun's direction and the wall z = -2, at elevation 10:
    // sin(alpha) = cos(el) cos(az).
    const std::vector<double> alphas = quick ? std::vector<double>{10, 0.1, 0}
                                             : std::vector<double>{45, 30, 20, 10, 5, 2, 1, 0.5, 0.2, 0.1, 0.05,
                                                                   0.02, 0.01, 1e-3, 1e-4, 1e-6, 0};
    for (double a : alphas) {
        const double el = 10.0;
        const double c = std::clamp(std::sin(a * kPi / 180) / std::cos(el * kPi / 180), -1.0, 1.0);
        v.push_back({"wall_angle", a, sun(std::acos(c) * 180 / kPi, el), Projection::cylindrical});
    }
    // A point light in front of the window, (0.2, 0.3) inside its rectangle, d metres outside.
    const std::vector<double> dists = quick ? std::vector<double>{1, 0}
                                            : std::vector<double>{8, 4, 2, 1, 0.5, 0.25, 0.1, 0.05, 0.02, 0.01,
                                                                  1e-3, 1e-4, 1e-6, 0};
    for (double d : dists) {
        Light l;
        l.type = LightType::point;
        l.position = {0.2, 0.3, -2.0 - d};
        v.push_back({"point_distance", d, l, Projection::cylindrical});
    }
    const std::vector<double> els =
        quick ? std::vector<double>{0, 90}
              : std::vector<double>{-90, -89.999, -80, -45, -10, -1, -1e-6, 0, 1e-6, 1, 10, 45, 80, 89.999, 90};
    for (double e : els) v.push_back({"elevation", e, sun(10, e), Projection::equirectangular});
    const std::vector<double> azs =
        quick ? std::vector<double>{90}
              : std::vector<double>{-180, -135, -90 - 1e-9, -90, -90 + 1e-9, -45, -1e-9, 0, 1e-9, 45, 90 - 1e-9,
                                    90, 90 + 1e-9, 135, 180};
    for (double a : azs) v.push_back({"azimuth", a, sun(a, 20), Projection::cylindrical});
    return v;
}

int sweep_height(Projection p, int width) { return p == Projection::cylindrical ? width / 4 : width / 2; }

std::string classify(const std::string& quad_status, const MaskScore& s) {
    if (quad_status != "ok") return quad_status;
    if (s.predicted_lit == 0 && s.truth_lit > 0) return "nothing";
    if (s.iou < 0.5) return "iou<0.5";
    return "ok";
}

bool gl_exact_mask(LightmapPass* pass, const Scene& s, const Light& l, int w, int h, std::vector<unsigned char>* mask,
                   std::string* error) {
    LightmapOptions o;
    o.method = Method::exact;
    o.mask = true;
    int channels = 0;
    return pass->update(s, l, o, w, h, nullptr, error) && pass->read_back(mask, &channels, error);
}

float to_float(double x) { return static_cast<float>(x); }

// The geometry with float inputs: every scene coordinate and the light rounded through float.
Scene float_scene(const Scene& s) {
    Scene f = s;
    for (int a = 0; a < 3; ++a) {
        f.room.min[a] = to_float(s.room.min[a]);
        f.room.max[a] = to_float(s.room.max[a]);
    }
    for (Window& w : f.windows)
        for (glm::dvec3& c : w.corners) c = glm::dvec3(glm::vec3(c));
    return f;
}
Light float_light(const Light& l) {
    Light f = l;
    f.azimuth_deg = to_float(l.azimuth_deg);
    f.elevation_deg = to_float(l.elevation_deg);
    f.position = glm::dvec3(glm::vec3(l.position));
    return f;
}
// ... and float outputs: every quad vertex rounded through float (as GL receives it).
Highlight float_outputs(Highlight h) {
    for (HighlightPiece& p : h.pieces)
        for (PanoQuad& q : p.quads)
            for (QuadVertex& v : q.v) v.px = glm::dvec2(glm::vec2(v.px));
    return h;
}

} // namespace

bool run_stability(const SuiteOptions& o, std::string* error) {
    CsvFile csv;
    if (!csv.open(o.out_dir + "/stability.csv",
                  {"sweep", "x", "projection", "width", "height", "method", "quads", "status", "class", "iou", "error",
                   "max_distance_px", "truth_lit", "predicted_lit"},
                  error))
        return false;
    LightmapPass pass;
    if (!pass.init(query_gl_caps(), error)) return false;
    const int width = 1024;
    struct M { const char* name; Method method; TessOptions tess; };
    const std::vector<M> methods = {{"paper", Method::paper, {}},
                                    {"quads_default", Method::quads, {}},
                                    {"quads_level8", Method::quads, TessOptions{8, 0.2}},
                                    {"exact_gl", Method::exact, {}}};
    for (const SweepPoint& p : sweep_points(o.quick)) {
        const Scene s = sweep_scene(p.projection);
        const int h = sweep_height(p.projection, width);
        const std::vector<unsigned char> truth = oracle_mask(s, p.light, width, h);
        DistanceCache cache;
        for (const M& m : methods) {
            std::vector<unsigned char> mask;
            std::string status = "ok";
            int quads = 0;
            if (m.method == Method::exact) {
                if (!gl_exact_mask(&pass, s, p.light, width, h, &mask, error)) return false;
            } else {
                const Highlight hl = compute_highlight(s, p.light, m.method, width, h, m.tess);
                status = check_quads(hl, width, h);
                quads = hl.quad_count();
                mask = status == "nan" ? std::vector<unsigned char>(truth.size(), 0) : rasterize_highlight(hl, width, h);
            }
            const MaskScore sc = score_mask(truth, mask, width, h, &cache);
            csv.row({p.sweep, fmt_exact(p.x), p.projection == Projection::cylindrical ? "cylindrical" : "equirectangular",
                     fmt(width), fmt(h), m.name, fmt(quads), status, classify(status, sc), fmt(sc.iou),
                     fmt(1.0 - sc.iou), fmt(sc.max_distance), fmt(sc.truth_lit), fmt(sc.predicted_lit)});
        }
    }
    return true;
}

bool run_precision(const SuiteOptions& o, std::string* error) {
    CsvFile csv;
    if (!csv.open(o.out_dir + "/precision.csv",
                  {"sweep", "x", "width", "height", "method", "precision", "iou", "error", "max_distance_px",
                   "wrong_px", "truth_lit"},
                  error))
        return false;
    LightmapPass pass;
    if (!pass.init(query_gl_caps(), error)) return false;
    const std::vector<SweepPoint> all = sweep_points(o.quick);
    // 8192 across: a subset of the cylindrical lights (each mask is 16.8 M texels).
    auto in_8k = [](const SweepPoint& p) {
        if (p.projection != Projection::cylindrical) return false;
        if (p.sweep == "wall_angle") return p.x == 30 || p.x == 5 || p.x == 1 || p.x == 0.1;
        if (p.sweep == "point_distance") return p.x == 2 || p.x == 0.5 || p.x == 0.05;
        return p.sweep == "azimuth" && (p.x == 0 || p.x == 45);
    };
    for (int width : {2048, 8192}) {
        if (o.quick && width > 2048) break;
        for (const SweepPoint& p : all) {
            if (width == 8192 && !in_8k(p)) continue;
            const Scene s = sweep_scene(p.projection);
            const int h = sweep_height(p.projection, width);
            std::fprintf(stderr, "precision: %s %g at %dx%d\n", p.sweep.c_str(), p.x, width, h);
            const std::vector<unsigned char> truth = oracle_mask(s, p.light, width, h);
            DistanceCache cache;
            auto row = [&](const char* method, const char* precision, const std::vector<unsigned char>& mask) {
                const MaskScore sc = score_mask(truth, mask, width, h, &cache);
                csv.row({p.sweep, fmt_exact(p.x), fmt(width), fmt(h), method, precision, fmt(sc.iou), fmt(1.0 - sc.iou),
                         fmt(sc.max_distance), fmt(sc.wrong), fmt(sc.truth_lit)});
            };
            const Scene fs = float_scene(s);
            const Light fl = float_light(p.light);
            for (Method m : {Method::paper, Method::quads}) {
                row(method_name(m), "double", rasterize_highlight(compute_highlight(s, p.light, m, width, h), width, h));
                row(method_name(m), "float_io",
                    rasterize_highlight(float_outputs(compute_highlight(fs, fl, m, width, h)), width, h));
            }
            row("exact_cpu", "fp64", shader_exact_mask<RoundFp64>(s, p.light, width, h));
            row("exact_cpu", "fp32_highp", shader_exact_mask<RoundFp32>(s, p.light, width, h));
            row("exact_cpu", "fp16_mediump", shader_exact_mask<RoundFp16>(s, p.light, width, h));
            std::vector<unsigned char> gl;
            if (!gl_exact_mask(&pass, s, p.light, width, h, &gl, error)) return false;
            row("exact_gl", "gpu", gl);
        }
    }
    return true;
}

} // namespace pl::bench
