// tessellate.cpp: the `quads` method's tessellation of a lit face polygon into panorama quads.
//
// Lines of constant azimuth on any face of the box (vertical lines on a wall, rays from the
// point below or above the eye on the floor or ceiling) map to vertical lines in both
// projections. So the polygon is sliced along such lines through its vertices; inside a slice
// its boundary is two edges, each a curve v(u) in the panorama, and a column between two
// azimuths is a trapezoid with exact vertical sides whose top and bottom chords approximate
// those curves. Columns are bisected until the chords are within max_error_px. Working in
// (phi, w) coordinates (w = y/rho on a cylinder, elevation on an equirectangular image, both
// linear in the image row) makes the seam a slice boundary and the image's top and bottom
// edges a clamp on w, exactly where the visible region ends.
#include "geometry/tessellate.h"
#include <algorithm>
#include <cmath>
#include <numbers>
#include "geometry/room_box.h"

namespace pl {

namespace {

constexpr double kPi = std::numbers::pi;

// The panorama's (phi, w) -> pixel mapping and the image's w range.
struct PanoMap {
    bool cyl = true;
    double top = 1.5, bottom = -1.5; // w at the image's top and bottom edges
    double width = 1, height = 1;
    double x_of(double phi) const { return std::clamp((phi / (2.0 * kPi) + 0.5) * width, 0.0, width); }
    double y_of(double w) const { return std::clamp((top - w) / (top - bottom) * height, 0.0, height); }
    double px_per_w() const { return height / (top - bottom); }
};

PanoMap make_map(const PanoramaFrame& f, int width, int height) {
    PanoMap m;
    m.cyl = f.projection == Projection::cylindrical;
    m.top = m.cyl ? f.top : kPi / 2.0;
    m.bottom = m.cyl ? f.bottom : -kPi / 2.0;
    m.width = width;
    m.height = height;
    return m;
}

double w_of(const PanoMap& m, const glm::dvec3& p) {
    const double rho = std::hypot(p.x, p.z);
    if (m.cyl) {
        if (rho > 0.0) return p.y / rho;
        return p.y > 0.0 ? INFINITY : -INFINITY;
    }
    return std::atan2(p.y, rho);
}

// Quadrant-aware azimuth: points on x = 0 get the sign of the quadrant's x, so the seam
// (x = 0, z > 0) is -pi in the x < 0 quadrant and +pi in the x > 0 one.
double phi_of(const glm::dvec3& p, double sx) {
    const double x = p.x == 0.0 ? std::copysign(0.0, sx) : p.x;
    return std::atan2(x, -p.z);
}

// Keeps sign * p[axis] >= 0, with the new vertices exactly on p[axis] = 0.
std::vector<glm::dvec3> clip_axis(const std::vector<glm::dvec3>& poly, int axis, double sign) {
    std::vector<glm::dvec3> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = sign * a[axis], db = sign * b[axis];
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            glm::dvec3 p = a + (b - a) * (da / (da - db));
            p[axis] = 0.0;
            out.push_back(p);
        }
    }
    // Drop repeats (a vertex on the clip line is kept once).
    std::vector<glm::dvec3> clean;
    for (const glm::dvec3& p : out)
        if (clean.empty() || p != clean.back()) clean.push_back(p);
    while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
    return clean;
}

double polygon_area(const std::vector<glm::dvec3>& poly) {
    glm::dvec3 a(0.0);
    for (size_t i = 1; i + 1 < poly.size(); ++i) a += glm::cross(poly[i] - poly[0], poly[i + 1] - poly[0]);
    return 0.5 * glm::length(a);
}

// The lit span [lo, hi] of w along the line of azimuth phi, clamped to the image.
struct Span {
    double lo, hi;
};

struct QuadrantPiece {
    const PanoMap* map;
    std::vector<glm::dvec3> poly;
    std::vector<double> w;  // w of each vertex (unclamped)

    Span span_at(double phi) const {
        const double mx = std::cos(phi), mz = std::sin(phi); // normal of the plane of azimuth phi
        double lo = INFINITY, hi = -INFINITY;
        auto take = [&](double value) {
            lo = std::min(lo, value);
            hi = std::max(hi, value);
        };
        // Which side of the plane each vertex is on; within rounding of it counts as on it (a
        // cut through a vertex, a vertical edge, the point below the eye).
        const size_t n = poly.size();
        side.resize(n);
        dist.resize(n);
        double best = INFINITY;
        size_t best_i = 0;
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3& a = poly[i];
            dist[i] = mx * a.x + mz * a.z;
            const double tol = 1e-12 * (std::fabs(a.x) + std::fabs(a.z));
            side[i] = dist[i] > tol ? 1 : dist[i] < -tol ? -1 : 0;
            if (std::fabs(dist[i]) < best) {
                best = std::fabs(dist[i]);
                best_i = i;
            }
        }
        for (size_t i = 0; i < n; ++i) {
            const size_t j = (i + 1) % n;
            if (side[i] == 0) take(w[i]);
            if (side[i] * side[j] < 0) {
                const double da = dist[i], db = dist[j];
                take(w_of(*map, poly[i] + (poly[j] - poly[i]) * (da / (da - db))));
            }
        }
        if (lo > hi) take(w[best_i]); // the plane just misses (rounding at an extreme vertex)
        return {std::clamp(lo, map->bottom, map->top), std::clamp(hi, map->bottom, map->top)};
    }
    mutable std::vector<int> side;
    mutable std::vector<double> dist;
};

struct Breakpoint {
    double phi;
    Span span;
};

// Azimuths in (0, 1) along the edge a->b where it crosses the cone w = T (cylindrical rows:
// y = T * rho with y of T's sign), so that no slice holds both a clamped and a free stretch.
void cone_crossings(const glm::dvec3& a, const glm::dvec3& b, double T, double sx, std::vector<double>* out) {
    const glm::dvec3 d = b - a;
    const double T2 = T * T;
    const double A = d.y * d.y - T2 * (d.x * d.x + d.z * d.z);
    const double B = 2.0 * (a.y * d.y - T2 * (a.x * d.x + a.z * d.z));
    const double C = a.y * a.y - T2 * (a.x * a.x + a.z * a.z);
    double roots[2];
    int nr = 0;
    const double scale = std::max({std::fabs(A), std::fabs(B), std::fabs(C)});
    if (!(scale > 0.0)) return;
    if (std::fabs(A) <= 1e-14 * scale) {
        if (std::fabs(B) > 1e-14 * scale) roots[nr++] = -C / B;
    } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return;
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        roots[nr++] = q / A;
        if (q != 0.0) roots[nr++] = C / q;
    }
    for (int k = 0; k < nr; ++k) {
        const double s = roots[k];
        if (!(s > 0.0 && s < 1.0)) continue;
        const glm::dvec3 p = a + d * s;
        if (T != 0.0 && (p.y > 0.0) != (T > 0.0)) continue;
        if (p.x == 0.0 && p.z == 0.0) continue;
        out->push_back(phi_of(p, sx));
    }
}

struct Emitter {
    const PanoMap* map;
    const VertexShading* shading;
    const Room* room;
    Face face;
    int rows;
    std::vector<PanoQuad>* quads;

    QuadVertex vertex(double phi, double s, double c, double w) const {
        const glm::dvec3 dir = map->cyl ? glm::dvec3(s, w, -c)
                                        : glm::dvec3(std::cos(w) * s, std::sin(w), -std::cos(w) * c);
        const int ax = face_axis(face);
        const double value = face_value(*room, face);
        glm::dvec3 p = dir[ax] != 0.0 ? dir * (value / dir[ax]) : glm::dvec3(0.0);
        p[ax] = value;
        for (int a = 0; a < 3; ++a) p[a] = std::clamp(p[a], room->min[a], room->max[a]);
        QuadVertex v = shade_point(*shading, p, face);
        v.px = {map->x_of(phi), map->y_of(w)};
        return v;
    }

    void emit(const std::vector<Breakpoint>& bps) const {
        std::vector<QuadVertex> prev, cur;
        for (size_t k = 0; k < bps.size(); ++k) {
            const Breakpoint& b = bps[k];
            const double s = std::sin(b.phi), c = std::cos(b.phi);
            cur.clear();
            for (int r = 0; r <= rows; ++r) {
                const double w = b.span.lo + (b.span.hi - b.span.lo) * r / rows;
                cur.push_back(vertex(b.phi, s, c, w));
            }
            if (k > 0) {
                const Span& s0 = bps[k - 1].span;
                if (s0.hi > s0.lo || b.span.hi > b.span.lo) {
                    for (int r = 0; r < rows; ++r) {
                        PanoQuad q;
                        q.v[0] = prev[static_cast<size_t>(r)];
                        q.v[1] = cur[static_cast<size_t>(r)];
                        q.v[2] = cur[static_cast<size_t>(r) + 1];
                        q.v[3] = prev[static_cast<size_t>(r) + 1];
                        quads->push_back(q);
                    }
                }
            }
            std::swap(prev, cur);
        }
    }
};

// Appends the breakpoints after `a` up to and including `b`, bisecting while a chord is off the
// curve by more than the tolerance at its midpoint.
void refine(const QuadrantPiece& piece, const Breakpoint& a, const Breakpoint& b, double max_err_px,
            double min_dphi, int depth, std::vector<Breakpoint>* out) {
    if (depth > 0 && b.phi - a.phi > min_dphi) {
        const double mid = 0.5 * (a.phi + b.phi);
        const Breakpoint m{mid, piece.span_at(mid)};
        const double k = piece.map->px_per_w();
        const double err = std::max(std::fabs(m.span.lo - 0.5 * (a.span.lo + b.span.lo)),
                                    std::fabs(m.span.hi - 0.5 * (a.span.hi + b.span.hi))) * k;
        if (err > max_err_px) {
            refine(piece, a, m, max_err_px, min_dphi, depth - 1, out);
            refine(piece, m, b, max_err_px, min_dphi, depth - 1, out);
            return;
        }
    }
    out->push_back(b);
}

void tessellate_quadrant(const PanoMap& map, const Emitter& emitter, const std::vector<glm::dvec3>& poly, double sx,
                         const TessOptions& tess) {
    QuadrantPiece piece{&map, poly, {}, {}, {}};
    struct Cut {
        double phi;
        int vertex;
    };
    std::vector<Cut> cuts;
    for (size_t i = 0; i < poly.size(); ++i) {
        piece.w.push_back(w_of(map, poly[i]));
        if (poly[i].x == 0.0 && poly[i].z == 0.0) continue; // below/above the eye: every azimuth
        cuts.push_back({phi_of(poly[i], sx), static_cast<int>(i)});
    }
    if (map.cyl) {
        std::vector<double> extra;
        for (size_t i = 0; i < poly.size(); ++i) {
            cone_crossings(poly[i], poly[(i + 1) % poly.size()], map.top, sx, &extra);
            cone_crossings(poly[i], poly[(i + 1) % poly.size()], map.bottom, sx, &extra);
        }
        for (double p : extra) cuts.push_back({p, -1});
    }
    if (cuts.size() < 2) return;
    std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.phi < b.phi; });
    const double min_gap = 1e-12;
    std::vector<Breakpoint> bps;
    const double min_dphi = 2.0 * kPi / map.width * 1e-3;
    for (size_t k = 0; k < cuts.size(); ++k) {
        if (!bps.empty() && cuts[k].phi - bps.back().phi <= min_gap) continue;
        const Breakpoint b{cuts[k].phi, piece.span_at(cuts[k].phi)};
        if (bps.empty()) {
            bps.push_back(b);
            continue;
        }
        const Breakpoint a = bps.back();
        if (tess.level > 0) {
            for (int c = 1; c <= tess.level; ++c) {
                const double phi = c == tess.level ? b.phi : a.phi + (b.phi - a.phi) * c / tess.level;
                bps.push_back(c == tess.level ? b : Breakpoint{phi, piece.span_at(phi)});
            }
        } else {
            refine(piece, a, b, tess.max_error_px, min_dphi, 20, &bps);
        }
    }
    emitter.emit(bps);
}

} // namespace

VertexShading make_shading(const Window& window, const Light& light) {
    VertexShading s;
    s.window = &window;
    s.sun = light.type == LightType::sun;
    s.to_sun = sun_direction(light.azimuth_deg, light.elevation_deg);
    s.position = light.position;
    const int ua = face_u_axis(window.face), va = face_v_axis(window.face);
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const glm::dvec3& c : window.corners) {
        lo = glm::min(lo, glm::dvec2(c[ua], c[va]));
        hi = glm::max(hi, glm::dvec2(c[ua], c[va]));
    }
    s.window_min = lo;
    s.window_size = glm::max(hi - lo, glm::dvec2(1e-12));
    return s;
}

QuadVertex shade_point(const VertexShading& s, const glm::dvec3& p, Face face) {
    QuadVertex v{};
    const glm::dvec3 n_in = -face_outward_normal(face);
    const Window& w = *s.window;
    const int ax = face_axis(w.face);
    const double plane = w.corners[0][ax];
    glm::dvec3 x; // where the light ray through p crosses the window's plane
    if (s.sun) {
        v.irradiance = std::max(0.0, glm::dot(s.to_sun, n_in));
        const double den = s.to_sun[ax];
        x = den != 0.0 ? p + s.to_sun * ((plane - p[ax]) / den) : p;
    } else {
        const glm::dvec3 to_light = s.position - p;
        const double d2 = glm::dot(to_light, to_light);
        v.irradiance = d2 > 0.0 ? std::max(0.0, glm::dot(to_light, n_in)) / (d2 * std::sqrt(d2)) : 0.0;
        const double den = p[ax] - s.position[ax];
        x = den != 0.0 ? s.position + (p - s.position) * ((plane - s.position[ax]) / den) : p;
    }
    const int ua = face_u_axis(w.face), va = face_v_axis(w.face);
    v.window_uv = {(x[ua] - s.window_min.x) / s.window_size.x, (x[va] - s.window_min.y) / s.window_size.y};
    if (!std::isfinite(v.window_uv.x) || !std::isfinite(v.window_uv.y)) v.window_uv = {0.5, 0.5};
    if (!std::isfinite(v.irradiance)) v.irradiance = 0.0;
    return v;
}

void tessellate_piece(const Scene& scene, const Light& light, int width, int height, const TessOptions& tess,
                      HighlightPiece* piece) {
    piece->quads.clear();
    if (width <= 0 || height <= 0 || piece->polygon.size() < 3) return;
    const PanoMap map = make_map(scene.panorama.frame, width, height);
    if (!(map.top > map.bottom)) return;
    const VertexShading shading = make_shading(scene.windows[static_cast<size_t>(piece->window)], light);
    const int rows = tess.level > 0 ? tess.level : 1;
    const Emitter emitter{&map, &shading, &scene.room, piece->face, rows, &piece->quads};
    const double scale = std::max(1.0, glm::length(scene.room.max - scene.room.min));
    for (double sx : {-1.0, 1.0}) {
        const std::vector<glm::dvec3> half = clip_axis(piece->polygon, 0, sx);
        if (half.size() < 3) continue;
        for (double sz : {-1.0, 1.0}) {
            const std::vector<glm::dvec3> q = clip_axis(half, 2, sz);
            if (q.size() < 3 || polygon_area(q) <= 1e-18 * scale * scale) continue;
            tessellate_quadrant(map, emitter, q, sx, tess);
        }
    }
}

} // namespace pl
