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
#include <span>
#include "scene/room_box.h"
#include "base/units.h"

namespace pl {

namespace {

constexpr double kMinGap = 1e-12; // azimuths closer than this are one breakpoint

// The panorama's (phi, slope) -> pixel mapping. Inside, a point's height is its slope
// s = y / rho (rho = sqrt(x^2 + z^2)), +-inf below or above the eye; the image row is linear in s
// on a cylinder and in atan(s) on an equirectangular image.
struct PanoMap {
    bool cyl = true;
    double top = 1.5, bottom = -1.5; // cylindrical: the slopes at the image's top and bottom edges
    double width = 1, height = 1;
    double x_of(double phi) const { return std::clamp((phi / (2.0 * kPi) + 0.5) * width, 0.0, width); }
    double y_of(double slope) const {
        const double v = cyl ? (top - slope) / (top - bottom) : 0.5 - std::atan(slope) / kPi;
        return std::clamp(v * height, 0.0, height);
    }
    // Inverse of y_of for a row inside the image.
    double slope_of_y(double y) const {
        const double v = y / height;
        return cyl ? top + (bottom - top) * v : std::tan((0.5 - v) * kPi);
    }
};

PanoMap make_map(const PanoramaFrame& f, int width, int height) {
    PanoMap m;
    m.cyl = f.projection == Projection::cylindrical;
    m.top = f.top;
    m.bottom = f.bottom;
    m.width = width;
    m.height = height;
    return m;
}

double slope_of(const glm::dvec3& p) {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    if (rho > 0.0) return p.y / rho;
    return p.y > 0.0 ? INFINITY : -INFINITY;
}

// Quadrant-aware azimuth: points on x = 0 get the sign of the quadrant's x, so the seam
// (x = 0, z > 0) is -pi in the x < 0 quadrant and +pi in the x > 0 one.
double phi_of(const glm::dvec3& p, double sx) {
    const double x = p.x == 0.0 ? std::copysign(0.0, sx) : p.x;
    return std::atan2(x, -p.z);
}

// Keeps sign * p[axis] >= 0, with the new vertices exactly on p[axis] = 0.
void clip_axis(const std::vector<glm::dvec3>& poly, int axis, double sign, std::vector<glm::dvec3>* out) {
    out->clear();
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = sign * a[axis], db = sign * b[axis];
        if (da >= 0.0 && (out->empty() || a != out->back())) out->push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            glm::dvec3 p = a + (b - a) * (da / (da - db));
            p[axis] = 0.0;
            if (out->empty() || p != out->back()) out->push_back(p);
        }
    }
    while (out->size() > 1 && out->front() == out->back()) out->pop_back();
}

double polygon_area(const std::vector<glm::dvec3>& poly) {
    glm::dvec3 a(0.0);
    for (size_t i = 1; i + 1 < poly.size(); ++i) a += glm::cross(poly[i] - poly[0], poly[i + 1] - poly[0]);
    return 0.5 * glm::length(a);
}

// The point of face `face` seen at horizontal direction h = (sin phi, -cos phi) and slope s.
glm::dvec3 face_point(const Room& room, Face face, const glm::dvec2& h, double slope) {
    const int ax = face_axis(face);
    const double value = face_value(room, face);
    glm::dvec3 p;
    if (!std::isfinite(slope)) {
        p = glm::dvec3(0.0, value, 0.0); // straight below or above the eye (floor or ceiling)
    } else {
        const glm::dvec3 dir(h.x, slope, h.y);
        p = dir[ax] != 0.0 ? dir * (value / dir[ax]) : glm::dvec3(0.0);
    }
    p[ax] = value;
    for (int a = 0; a < 3; ++a) p[a] = std::clamp(p[a], room.min[a], room.max[a]);
    return p;
}

// The lit span along the line of one azimuth: its low and high ends (by slope), clamped to
// the image, as pixel rows and room points.
struct Span {
    double y_lo, y_hi;      // pixel rows (y_lo >= y_hi: the low end is further down)
    glm::dvec3 p_lo, p_hi;  // the room points there
};

struct Breakpoint {
    double phi;
    glm::dvec2 h; // (sin phi, -cos phi)
    Span span;
};

// Buffers reused across one piece's quadrants (the tessellation runs on every light change).
struct Scratch {
    std::vector<glm::dvec3> at;
    std::vector<double> dist;
    std::vector<int> side;
    std::vector<std::pair<double, size_t>> order;
    std::vector<QuadVertex> prev, cur;
};

struct QuadrantPiece {
    const PanoMap* map;
    const Room* room;
    Face face;
    const std::vector<glm::dvec3>& poly;
    const std::vector<double>& slope; // each vertex's slope
    std::vector<int>& side;
    std::vector<double>& dist;

    Span span_at(const glm::dvec2& h) const {
        const double mx = -h.y, mz = h.x; // normal of the vertical plane of this azimuth
        double lo = INFINITY, hi = -INFINITY;
        glm::dvec3 p_lo(0.0), p_hi(0.0);
        auto take = [&](double s, const glm::dvec3& p) {
            if (s < lo) {
                lo = s;
                p_lo = p;
            }
            if (s > hi) {
                hi = s;
                p_hi = p;
            }
        };
        // Which side of the plane each vertex is on; within rounding of it counts as on it (a
        // cut through a vertex, a vertical edge, the point below the eye).
        const size_t n = poly.size();
        side.resize(n);
        dist.resize(n);  // (the buffers are the caller's; the piece itself does not change)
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
            if (side[i] == 0) take(slope[i], poly[i]);
            if (side[i] * side[j] < 0) {
                const double da = dist[i], db = dist[j];
                const glm::dvec3 p = poly[i] + (poly[j] - poly[i]) * (da / (da - db));
                take(slope_of(p), p);
            }
        }
        if (lo > hi) take(slope[best_i], poly[best_i]); // the plane just misses (rounding at a tip)
        if (map->cyl) { // the image ends at top and bottom: cut there, exactly on this line
            if (lo < map->bottom) p_lo = face_point(*room, face, h, lo = map->bottom);
            if (hi > map->top) p_hi = face_point(*room, face, h, hi = map->top);
            if (lo > map->top) p_lo = face_point(*room, face, h, lo = map->top);
            if (hi < map->bottom) p_hi = face_point(*room, face, h, hi = map->bottom);
        }
        return {map->y_of(lo), map->y_of(hi), p_lo, p_hi};
    }
};

// Points in (0, 1) along the edge a->b where it crosses the cone slope = T (y = T * rho with y
// of T's sign), so that no slice holds both a clamped and a free stretch of boundary.
void cone_crossings(const glm::dvec3& a, const glm::dvec3& b, double T, std::vector<glm::dvec3>* out) {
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
        out->push_back(p);
    }
}

struct Emitter {
    const PanoMap* map;
    const VertexShading* shading;
    const Room* room;
    Face face;
    int rows;
    std::vector<PanoQuad>* quads;

    QuadVertex vertex(const Breakpoint& b, const glm::dvec3& p, double y) const {
        QuadVertex v = shade_point(*shading, p, face);
        v.px = {map->x_of(b.phi), y};
        return v;
    }

    void column_vertices(const Breakpoint& b, std::vector<QuadVertex>* out) const {
        out->clear();
        out->push_back(vertex(b, b.span.p_lo, b.span.y_lo));
        for (int r = 1; r < rows; ++r) { // rows between: linear in the image row
            const double y = b.span.y_lo + (b.span.y_hi - b.span.y_lo) * r / rows;
            out->push_back(vertex(b, face_point(*room, face, b.h, map->slope_of_y(y)), y));
        }
        out->push_back(vertex(b, b.span.p_hi, b.span.y_hi));
    }

    void emit(const std::vector<Breakpoint>& bps, std::vector<QuadVertex>& prev, std::vector<QuadVertex>& cur) const {
        for (size_t k = 0; k < bps.size(); ++k) {
            column_vertices(bps[k], &cur);
            if (k > 0) {
                const Span& s0 = bps[k - 1].span;
                const Span& s1 = bps[k].span;
                if (s0.y_lo > s0.y_hi || s1.y_lo > s1.y_hi) { // not empty on both sides
                    for (size_t r = 0; r < static_cast<size_t>(rows); ++r) {
                        PanoQuad q;
                        q.v[0] = prev[r];
                        q.v[1] = cur[r];
                        q.v[2] = cur[r + 1];
                        q.v[3] = prev[r + 1];
                        quads->push_back(q);
                    }
                }
            }
            std::swap(prev, cur);
        }
    }
};

// Appends the breakpoints after `a` up to and including `b`, bisecting while a chord is off the
// curve by more than the tolerance at its midpoint (the chords' ends lie on the curves).
void refine(const QuadrantPiece& piece, const Breakpoint& a, const Breakpoint& b, double max_err_px,
            double min_dphi, int depth, std::vector<Breakpoint>* out) {
    if (depth > 0 && b.phi - a.phi > min_dphi) {
        // The bisector of two directions less than 180 degrees apart is the mid azimuth.
        const glm::dvec2 h = glm::normalize(a.h + b.h);
        const Breakpoint m{0.5 * (a.phi + b.phi), h, piece.span_at(h)};
        const double err = std::max(std::fabs(m.span.y_lo - 0.5 * (a.span.y_lo + b.span.y_lo)),
                                    std::fabs(m.span.y_hi - 0.5 * (a.span.y_hi + b.span.y_hi)));
        if (err > max_err_px) {
            refine(piece, a, m, max_err_px, min_dphi, depth - 1, out);
            refine(piece, m, b, max_err_px, min_dphi, depth - 1, out);
            return;
        }
    }
    out->push_back(b);
}

Breakpoint breakpoint_at(const QuadrantPiece& piece, const glm::dvec3& p, double sx) {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    const glm::dvec2 h(p.x / rho, p.z / rho);
    return {phi_of(p, sx), h, piece.span_at(h)};
}

// The breakpoints of one quadrant of one piece: its own slices (vertices and, on a cylinder,
// where the boundary crosses the image's top or bottom edge), each refined by bisection or
// split into tess.level columns.
void quadrant_breakpoints(const QuadrantPiece& piece, const PanoMap& map, double sx, const TessOptions& tess,
                          Scratch* sc, std::vector<Breakpoint>* bps) {
    const std::vector<glm::dvec3>& poly = piece.poly;
    std::vector<glm::dvec3>& at = sc->at; // the points whose azimuths cut the piece into slices
    at.clear();
    for (const glm::dvec3& p : poly) {
        if (p.x == 0.0 && p.z == 0.0) continue; // below/above the eye: every azimuth
        at.push_back(p);
    }
    if (map.cyl) {
        for (size_t i = 0; i < poly.size(); ++i) {
            cone_crossings(poly[i], poly[(i + 1) % poly.size()], map.top, &at);
            cone_crossings(poly[i], poly[(i + 1) % poly.size()], map.bottom, &at);
        }
    }
    bps->clear();
    if (at.size() < 2) return;
    std::vector<std::pair<double, size_t>>& order = sc->order;
    order.clear();
    for (size_t i = 0; i < at.size(); ++i) order.push_back({phi_of(at[i], sx), i});
    std::sort(order.begin(), order.end());
    const double min_dphi = 2.0 * kPi / map.width * 1e-3;
    for (const auto& [phi, i] : order) {
        if (!bps->empty() && phi - bps->back().phi <= kMinGap) continue;
        const Breakpoint b = breakpoint_at(piece, at[i], sx);
        if (bps->empty()) {
            bps->push_back(b);
            continue;
        }
        const Breakpoint a = bps->back();
        if (tess.level > 0) {
            for (int c = 1; c < tess.level; ++c) {
                const double ph = a.phi + (b.phi - a.phi) * c / tess.level;
                const glm::dvec2 h(std::sin(ph), -std::cos(ph));
                bps->push_back({ph, h, piece.span_at(h)});
            }
            bps->push_back(b);
        } else {
            refine(piece, a, b, tess.max_error_px, min_dphi, 20, bps);
        }
    }
}

// Adds to `own` every azimuth of `shared` strictly inside own's range, so that pieces of one
// beam on two faces cut their common room edge at the same azimuths: the same vertices on both
// sides of the edge, which GL rasterizes without a crack or an overlap. (Refined apart, each
// face's chords of the curved edge differ by up to max_error_px, and texel centres in the
// sliver between them stayed dark.)
void merge_breakpoints(const QuadrantPiece& piece, const std::vector<double>& shared, std::vector<Breakpoint>* own,
                       std::vector<Breakpoint>* out) {
    out->clear();
    if (own->empty()) return;
    const double lo = own->front().phi, hi = own->back().phi;
    auto it = std::upper_bound(shared.begin(), shared.end(), lo + kMinGap);
    for (const Breakpoint& b : *own) {
        for (; it != shared.end() && *it < b.phi - kMinGap && *it < hi - kMinGap; ++it) {
            if (!out->empty() && *it - out->back().phi <= kMinGap) continue;
            const glm::dvec2 h(std::sin(*it), -std::cos(*it));
            out->push_back({*it, h, piece.span_at(h)});
        }
        while (it != shared.end() && *it <= b.phi + kMinGap) ++it; // the same azimuth as b
        out->push_back(b);
    }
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

void tessellate_pieces(const Scene& scene, const Light& light, int width, int height, const TessOptions& tess,
                       std::span<HighlightPiece> pieces) {
    for (HighlightPiece& piece : pieces) piece.quads.clear();
    if (width <= 0 || height <= 0 || pieces.empty()) return;
    const PanoMap map = make_map(scene.panorama.frame, width, height);
    if (map.cyl && !(map.top > map.bottom)) return;
    const int rows = tess.level > 0 ? tess.level : 1;
    const double scale = std::max(1.0, glm::length(scene.room.max - scene.room.min));
    // One quadrant at a time: every piece's part of it, its own breakpoints, then all of them merged.
    struct Part {
        size_t piece;
        std::vector<glm::dvec3> poly;
        std::vector<double> slope;
        std::vector<Breakpoint> bps;
    };
    Scratch sc;
    std::vector<Part> parts;
    std::vector<double> shared;
    std::vector<Breakpoint> merged;
    std::vector<glm::dvec3> half;
    for (double sx : {-1.0, 1.0}) {
        for (double sz : {-1.0, 1.0}) {
            parts.clear();
            shared.clear();
            for (size_t k = 0; k < pieces.size(); ++k) {
                if (pieces[k].polygon.size() < 3) continue;
                clip_axis(pieces[k].polygon, 0, sx, &half);
                if (half.size() < 3) continue;
                Part part{k, {}, {}, {}};
                clip_axis(half, 2, sz, &part.poly);
                if (part.poly.size() < 3 || polygon_area(part.poly) <= 1e-18 * scale * scale) continue;
                for (const glm::dvec3& p : part.poly) part.slope.push_back(slope_of(p));
                const QuadrantPiece qp{&map, &scene.room, pieces[k].face, part.poly, part.slope, sc.side, sc.dist};
                quadrant_breakpoints(qp, map, sx, tess, &sc, &part.bps);
                for (const Breakpoint& b : part.bps) shared.push_back(b.phi);
                parts.push_back(std::move(part));
            }
            std::sort(shared.begin(), shared.end());
            for (Part& part : parts) {
                HighlightPiece& piece = pieces[part.piece];
                const QuadrantPiece qp{&map, &scene.room, piece.face, part.poly, part.slope, sc.side, sc.dist};
                if (parts.size() > 1) merge_breakpoints(qp, shared, &part.bps, &merged);
                else merged.swap(part.bps);
                const VertexShading shading = make_shading(scene.windows[static_cast<size_t>(piece.window)], light);
                const Emitter emitter{&map, &shading, &scene.room, piece.face, rows, &piece.quads};
                emitter.emit(merged, sc.prev, sc.cur);
            }
        }
    }
}

void tessellate_piece(const Scene& scene, const Light& light, int width, int height, const TessOptions& tess,
                      HighlightPiece* piece) {
    tessellate_pieces(scene, light, width, height, tess, std::span<HighlightPiece>(piece, 1));
}

} // namespace pl
