// paper.cpp: the printed method as a product baseline. For a rectangular window on a wall, each
// corner ray (light -> corner) is intersected with the opposite wall's plane, eq. (3) with
// t = (Z - L1z) / (W1z - L1z). The patch on that plane is cut at the room's corner lines; the part
// beyond a corner goes to the side wall, its corners re-found by intersecting their rays with the
// side wall's plane (READING.md, section 3.1). Each part's corners are mapped to the panorama
// (eq. (4), corrected: C = r * R / rho, height r * R_y / rho) and joined by straight lines in
// pixel space. The printed method ignores floor and ceiling: corners that land beyond them stay
// on the wall planes and the quads are clipped at the image's edges.
#include "geometry/paper.h"
#include <algorithm>
#include <cmath>
#include "geometry/beam_internal.h"
#include "scene/room_box.h"
#include "geometry/tessellate.h"

namespace pl {

namespace {

// A 3D vertex that remembers which window corner's ray made it (-1: a cut point).
struct Tagged {
    glm::dvec3 p;
    int corner;
};

// Keeps sign * (p[axis] - value) >= 0; cut points lie exactly on p[axis] = value.
std::vector<Tagged> clip_tagged(const std::vector<Tagged>& poly, int axis, double value, double sign) {
    std::vector<Tagged> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const Tagged& a = poly[i];
        const Tagged& b = poly[(i + 1) % n];
        const double da = sign * (a.p[axis] - value), db = sign * (b.p[axis] - value);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            glm::dvec3 p = a.p + (b.p - a.p) * (da / (da - db));
            p[axis] = value;
            out.push_back({p, -1});
        }
    }
    return out;
}

// A panorama-space vertex with the attributes interpolated along 2D clips.
struct PixelVertex {
    glm::dvec2 px;
    glm::dvec2 window_uv;
    double irradiance;
};
PixelVertex lerp(const PixelVertex& a, const PixelVertex& b, double s) {
    return {a.px + (b.px - a.px) * s, a.window_uv + (b.window_uv - a.window_uv) * s,
            a.irradiance + (b.irradiance - a.irradiance) * s};
}

// Keeps sign * (px[axis] - value) >= 0.
std::vector<PixelVertex> clip_px(const std::vector<PixelVertex>& poly, int axis, double value, double sign) {
    std::vector<PixelVertex> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const PixelVertex& a = poly[i];
        const PixelVertex& b = poly[(i + 1) % n];
        const double da = sign * (a.px[axis] - value), db = sign * (b.px[axis] - value);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            PixelVertex v = lerp(a, b, da / (da - db));
            v.px[axis] = value;
            out.push_back(v);
        }
    }
    return out;
}

QuadVertex to_quad_vertex(const PixelVertex& v) { return {v.px, v.window_uv, v.irradiance}; }

// Fans a convex pixel polygon into quads (a last triangle repeats its final corner).
void fan_quads(const std::vector<PixelVertex>& poly, std::vector<PanoQuad>* quads) {
    for (size_t i = 1; i + 1 < poly.size(); i += 2) {
        PanoQuad q;
        q.v[0] = to_quad_vertex(poly[0]);
        q.v[1] = to_quad_vertex(poly[i]);
        q.v[2] = to_quad_vertex(poly[i + 1]);
        q.v[3] = to_quad_vertex(i + 2 < poly.size() ? poly[i + 2] : poly[i + 1]);
        quads->push_back(q);
    }
}

void add_part(const Scene& scene, const VertexShading& shading, Face face, int window, const std::vector<Tagged>& part,
              int width, int height, Highlight* out) {
    if (part.size() < 3) return;
    HighlightPiece piece;
    piece.face = face;
    piece.window = window;
    std::vector<PixelVertex> px;
    const PanoramaFrame& frame = scene.panorama.frame;
    for (const Tagged& t : part) {
        piece.polygon.push_back(t.p);
        const glm::dvec2 uv = direction_to_uv(frame, t.p);
        QuadVertex v = shade_point(shading, t.p, face);
        double y = uv.y * height;
        if (!std::isfinite(y)) y = uv.y > 0 ? 1e9 : -1e9; // a pole: far off the image
        px.push_back({{uv.x * width, std::clamp(y, -1e9, 1e9)}, v.window_uv, v.irradiance});
    }
    // Straight lines in panorama space cannot cross the seam: unwrap a part that spans it and
    // draw it twice, once on each side, clipped at the image's edges.
    double xmin = INFINITY, xmax = -INFINITY;
    for (const PixelVertex& v : px) {
        xmin = std::min(xmin, v.px.x);
        xmax = std::max(xmax, v.px.x);
    }
    const double W = width, H = height;
    std::vector<std::vector<PixelVertex>> copies;
    if (xmax - xmin > 0.5 * W) {
        for (PixelVertex& v : px)
            if (v.px.x < 0.5 * W) v.px.x += W;
        std::vector<PixelVertex> shifted = px;
        for (PixelVertex& v : shifted) v.px.x -= W;
        copies.push_back(px);
        copies.push_back(shifted);
    } else {
        copies.push_back(px);
    }
    for (std::vector<PixelVertex> c : copies) {
        c = clip_px(c, 0, 0.0, 1.0);
        c = clip_px(c, 0, W, -1.0);
        c = clip_px(c, 1, 0.0, 1.0);
        c = clip_px(c, 1, H, -1.0);
        if (c.size() >= 3) fan_quads(c, &piece.quads);
    }
    out->pieces.push_back(std::move(piece));
}

} // namespace

bool paper_covers(const Window& w) {
    if (w.corners.size() != 4 || face_axis(w.face) == 1) return false;
    for (size_t i = 0; i < 4; ++i) {
        const glm::dvec3 e0 = w.corners[(i + 1) % 4] - w.corners[i];
        const glm::dvec3 e1 = w.corners[(i + 2) % 4] - w.corners[(i + 1) % 4];
        if (std::fabs(glm::dot(e0, e1)) > 1e-9 * glm::length(e0) * glm::length(e1)) return false;
    }
    return true;
}

Highlight paper_highlight(const Scene& scene, const Light& light, int width, int height) {
    Highlight h;
    if (width <= 0 || height <= 0) return h;
    const glm::dvec3 travel = -sun_direction(light.azimuth_deg, light.elevation_deg);
    for (size_t wi = 0; wi < scene.windows.size(); ++wi) {
        const Window& w = scene.windows[wi];
        if (!paper_covers(w) || !light_reaches_window(scene, light, w)) continue;
        const int ax = face_axis(w.face);
        const int ha = ax == 0 ? 2 : 0; // the walls' other horizontal axis
        const Face opposite = face_of(ax, !face_is_max(w.face));
        const double z_opp = face_value(scene.room, opposite);
        // Eq. (3), corrected: R = W + t (W - L) with t = (Z - W_z) / (W_z - L_z) for a point light,
        // or the sun's travel direction in place of W - L.
        std::vector<glm::dvec3> dirs;
        std::vector<Tagged> patch;
        for (size_t i = 0; i < 4; ++i) {
            const glm::dvec3& c = w.corners[i];
            const glm::dvec3 d = light.type == LightType::sun ? travel : c - light.position;
            dirs.push_back(d);
            // |d[ax]| is bounded away from 0 by light_reaches_window (the light is off the plane).
            const double t = (z_opp - c[ax]) / d[ax];
            glm::dvec3 r = c + d * t;
            r[ax] = z_opp;
            patch.push_back({r, static_cast<int>(i)});
        }
        const VertexShading shading = make_shading(w, light);
        const double lo = scene.room.min[ha], hi = scene.room.max[ha];
        // The opposite wall's part, between the two corner lines.
        add_part(scene, shading, opposite, static_cast<int>(wi),
                 clip_tagged(clip_tagged(patch, ha, lo, 1.0), ha, hi, -1.0), width, height, &h);
        // Beyond a corner line: the side wall; corners move to their ray's hit on its plane.
        for (const double side : {lo, hi}) {
            const double sign = side == hi ? 1.0 : -1.0;
            std::vector<Tagged> part = clip_tagged(patch, ha, side, sign);
            for (Tagged& t : part) {
                if (t.corner < 0) continue;
                const glm::dvec3& c = w.corners[static_cast<size_t>(t.corner)];
                const glm::dvec3& d = dirs[static_cast<size_t>(t.corner)];
                // The corner's ray left through this side wall before the opposite plane, so d[ha]
                // points toward it and is not 0.
                if (d[ha] == 0.0) continue;
                const double s = (side - c[ha]) / d[ha];
                t.p = c + d * s;
                t.p[ha] = side;
            }
            add_part(scene, shading, face_of(ha, side == hi), static_cast<int>(wi), part, width, height, &h);
        }
    }
    return h;
}

} // namespace pl
