// clip.cpp: Sutherland-Hodgman clipping of a face rectangle by a beam's planes.
#include "geometry/clip.h"
#include <algorithm>
#include <cmath>
#include "scene/room_box.h"

namespace pl {

std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& poly, const BeamPlane& plane) {
    std::vector<glm::dvec3> out;
    const size_t n = poly.size();
    if (n == 0) return out;
    out.reserve(n + 1);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = glm::dot(plane.n, a) + plane.d;
        const double db = glm::dot(plane.n, b) + plane.d;
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) {
            // da and db have opposite signs (one may be 0 on the kept side): |da - db| >= |da|, |db|.
            const double s = da / (da - db);
            out.push_back(a + (b - a) * s);
        }
    }
    return out;
}

std::vector<glm::dvec3> face_rectangle(const Room& room, Face face) {
    const int ax = face_axis(face), ua = face_u_axis(face), va = face_v_axis(face);
    glm::dvec3 p(0.0);
    p[ax] = face_value(room, face);
    const double u[4] = {room.min[ua], room.max[ua], room.max[ua], room.min[ua]};
    const double v[4] = {room.min[va], room.min[va], room.max[va], room.max[va]};
    std::vector<glm::dvec3> r(4, p);
    for (int i = 0; i < 4; ++i) {
        r[static_cast<size_t>(i)][ua] = u[i];
        r[static_cast<size_t>(i)][va] = v[i];
    }
    // (u, v) with u < v axes is counter-clockwise around +ax; flip where the inward normal is +ax's opposite.
    const glm::dvec3 inward = -face_outward_normal(face);
    const glm::dvec3 nrm = glm::cross(r[1] - r[0], r[2] - r[0]);
    if (glm::dot(nrm, inward) < 0.0) std::swap(r[1], r[3]);
    return r;
}

std::vector<glm::dvec3> lit_polygon(const Room& room, Face face, const Beam& beam) {
    std::vector<glm::dvec3> poly;
    if (face == beam.face) return poly;
    poly = face_rectangle(room, face);
    // Most faces are wholly outside one of the beam's planes: reject those before clipping.
    for (size_t k = 1; k < beam.planes.size(); ++k) {
        const BeamPlane& pl = beam.planes[k];
        bool any_inside = false;
        for (const glm::dvec3& p : poly) any_inside = any_inside || glm::dot(pl.n, p) + pl.d >= 0.0;
        if (!any_inside) return {};
    }
    const int ax = face_axis(face);
    const double value = face_value(room, face);
    const double scale = std::max(1.0, glm::length(room.max - room.min));
    for (size_t k = 1; k < beam.planes.size() && !poly.empty(); ++k) poly = clip_polygon(poly, beam.planes[k]);
    // Snap onto the face, and drop vertices that coincide (a plane through a vertex repeats it).
    std::vector<glm::dvec3> clean;
    const double tol = 1e-12 * scale;
    for (glm::dvec3 p : poly) {
        p[ax] = value;
        for (int a = 0; a < 3; ++a) p[a] = std::clamp(p[a], room.min[a], room.max[a]);
        if (clean.empty() || glm::length(p - clean.back()) > tol) clean.push_back(p);
    }
    while (clean.size() > 1 && glm::length(clean.front() - clean.back()) <= tol) clean.pop_back();
    if (clean.size() < 3) return {};
    // Area: a sliver thinner than ~1e-9 of the room is nothing a texel can see.
    glm::dvec3 area(0.0);
    for (size_t i = 1; i + 1 < clean.size(); ++i) area += glm::cross(clean[i] - clean[0], clean[i + 1] - clean[0]);
    if (0.5 * glm::length(area) <= 1e-18 * scale * scale) return {};
    return clean;
}

} // namespace pl
