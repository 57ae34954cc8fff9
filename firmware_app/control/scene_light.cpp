// scene_light.cpp: the patch as the camera sees it, from the lit polygons of compute_highlight
// (method exact: polygons only, no tessellation). See scene_light.h and docs/control.md.
#include "control/scene_light.h"

#include <algorithm>
#include <cmath>
#include "control/solar.h"
#include "scene/room_box.h"
#include "base/units.h"

namespace pl {
namespace {


// camera.h's basis (camera_rays), unit length: the same view the renderer draws.
struct Basis {
    glm::dvec3 forward, right, up;
};
Basis view_basis(double yaw_deg, double pitch_deg) {
    const double y = yaw_deg * kDegToRad, p = pitch_deg * kDegToRad;
    Basis b;
    b.forward = {std::cos(p) * std::sin(y), std::sin(p), -std::cos(p) * std::cos(y)};
    b.right = {std::cos(y), 0.0, std::sin(y)};
    b.up = glm::cross(b.right, b.forward);
    return b;
}

// Keeps the part of a convex polygon where dot(plane, p) >= 0 (Sutherland-Hodgman).
std::vector<glm::dvec3> clip(const std::vector<glm::dvec3>& poly, const glm::dvec3& plane) {
    std::vector<glm::dvec3> out;
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = glm::dot(plane, a), db = glm::dot(plane, b);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

double cosine_on(const Light& light, Face face, const glm::dvec3& at) {
    const glm::dvec3 n_in = -face_outward_normal(face);
    if (light.type == LightType::sun)
        return std::max(0.0, glm::dot(sun_direction(light.azimuth_deg, light.elevation_deg), n_in));
    const glm::dvec3 to = light.position - at;
    const double d2 = glm::dot(to, to);
    return d2 > 0.0 ? std::max(0.0, glm::dot(to, n_in)) / (d2 * std::sqrt(d2)) : 0.0;
}

} // namespace

std::vector<PatchGroup> patch_groups(const Highlight& h, const Light& light) {
    std::vector<PatchGroup> groups;
    for (const HighlightPiece& piece : h.pieces) {
        const std::vector<glm::dvec3>& v = piece.polygon;
        if (v.size() < 3) continue;
        double area = 0.0;
        glm::dvec3 c(0.0);
        for (size_t i = 1; i + 1 < v.size(); ++i) {
            const double a = 0.5 * glm::length(glm::cross(v[i] - v[0], v[i + 1] - v[0]));
            area += a;
            c += a * (v[0] + v[i] + v[i + 1]) / 3.0;
        }
        if (!(area > 1e-12)) continue;
        c /= area;
        const double w = area * cosine_on(light, piece.face, c);
        if (!(w > 0.0) || !std::isfinite(w)) continue;
        auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const PatchGroup& g) { return g.window == piece.window; });
        if (it == groups.end()) {
            groups.push_back({piece.window, glm::dvec3(0.0), 0.0, 0.0, 0.0});
            it = groups.end() - 1;
        }
        it->centre += w * c; // weighted sum; divided below
        it->weight += w;
    }
    for (PatchGroup& g : groups) {
        g.centre /= g.weight;
        g.yaw_deg = azimuth_of(g.centre) / kDegToRad;
        g.pitch_deg = std::atan2(g.centre.y, std::hypot(g.centre.x, g.centre.z)) / kDegToRad;
    }
    std::sort(groups.begin(), groups.end(), [](const PatchGroup& a, const PatchGroup& b) {
        return a.weight > b.weight || (a.weight == b.weight && a.window < b.window);
    });
    return groups;
}

double lit_screen_fraction(const Highlight& h, double yaw_deg, double pitch_deg, double vfov_deg,
                           double aspect) {
    const Basis b = view_basis(yaw_deg, pitch_deg);
    const double tv = std::tan(0.5 * vfov_deg * kDegToRad), th = tv * aspect;
    // Frustum planes in camera coordinates (X right, Y up, Z forward), all through the eye but
    // the near one (which only removes what is behind it).
    const glm::dvec3 planes[4] = {{-1.0, 0.0, th}, {1.0, 0.0, th}, {0.0, -1.0, tv}, {0.0, 1.0, tv}};
    double sum = 0.0;
    for (const HighlightPiece& piece : h.pieces) {
        std::vector<glm::dvec3> poly;
        poly.reserve(piece.polygon.size());
        for (const glm::dvec3& p : piece.polygon)
            poly.push_back({glm::dot(p, b.right), glm::dot(p, b.up), glm::dot(p, b.forward)});
        // Near plane Z >= 1e-6: clip() wants a plane through the origin, so shift the points.
        for (glm::dvec3& p : poly) p.z -= 1e-6;
        poly = clip(poly, {0.0, 0.0, 1.0});
        for (glm::dvec3& p : poly) p.z += 1e-6;
        for (const glm::dvec3& pl : planes) {
            if (poly.size() < 3) break;
            poly = clip(poly, pl);
        }
        if (poly.size() < 3) continue;
        double area2 = 0.0; // twice the signed area in normalised device units [-1, 1]^2
        for (size_t i = 0; i < poly.size(); ++i) {
            const glm::dvec3& p = poly[i];
            const glm::dvec3& q = poly[(i + 1) % poly.size()];
            const double px = p.x / (p.z * th), py = p.y / (p.z * tv);
            const double qx = q.x / (q.z * th), qy = q.y / (q.z * tv);
            area2 += px * qy - qx * py;
        }
        sum += 0.5 * std::fabs(area2) / 4.0; // the screen is 2 x 2
    }
    return std::isfinite(sum) ? std::min(1.0, sum) : 0.0;
}

double aim_pitch(const PatchGroup& g, const ViewFrame& frame, double max_pitch_deg) {
    const double lo = std::max(frame.pitch_min_deg, -max_pitch_deg);
    const double hi = std::min(frame.pitch_max_deg, max_pitch_deg);
    return lo <= hi ? std::clamp(g.pitch_deg, lo, hi) : 0.5 * (lo + hi);
}

double best_view_fraction(const Scene& scene, const Light& light, const ViewFrame& frame,
                          double max_pitch_deg) {
    const Highlight h = compute_highlight(scene, light, Method::exact, 64, 32);
    const std::vector<PatchGroup> groups = patch_groups(h, light);
    if (groups.empty()) return 0.0;
    return lit_screen_fraction(h, groups[0].yaw_deg, aim_pitch(groups[0], frame, max_pitch_deg),
                               frame.vfov_deg, frame.aspect);
}

LightSurvey survey_scene(const Scene& scene, const ViewFrame& frame, double max_pitch_deg) {
    LightSurvey s;
    s.n_az = static_cast<int>(std::lround(360.0 / s.az_step_deg));
    s.n_el = static_cast<int>(std::lround((85.0 - s.el_min_deg) / s.el_step_deg)) + 1;
    s.score.assign(static_cast<size_t>(s.n_az) * s.n_el, 0.0f);
    Light sun;
    sun.type = LightType::sun;
    for (int e = 0; e < s.n_el; ++e) {
        sun.elevation_deg = s.el_min_deg + e * s.el_step_deg;
        if (sun.elevation_deg <= 0.0) continue; // the ground is in the way
        for (int a = 0; a < s.n_az; ++a) {
            sun.azimuth_deg = -180.0 + a * s.az_step_deg;
            s.score[static_cast<size_t>(e) * s.n_az + a] =
                static_cast<float>(best_view_fraction(scene, sun, frame, max_pitch_deg));
        }
    }
    return s;
}

double LightSurvey::score_at(double az_deg, double el_deg) const {
    if (score.empty() || !std::isfinite(az_deg) || !std::isfinite(el_deg) || el_deg <= 0.0) return 0.0;
    const double fe = (el_deg - el_min_deg) / el_step_deg;
    if (fe < 0.0 || fe > n_el - 1) return 0.0;
    const double fa = wrap_deg_360(az_deg + 180.0) / az_step_deg;
    const int a0 = static_cast<int>(std::floor(fa)) % n_az, a1 = (a0 + 1) % n_az;
    const int e0 = std::min(static_cast<int>(std::floor(fe)), n_el - 1), e1 = std::min(e0 + 1, n_el - 1);
    const double ta = fa - std::floor(fa), te = fe - e0;
    auto at = [&](int e, int a) { return static_cast<double>(score[static_cast<size_t>(e) * n_az + a]); };
    const double lo = at(e0, a0) * (1 - ta) + at(e0, a1) * ta;
    const double hi = at(e1, a0) * (1 - ta) + at(e1, a1) * ta;
    return lo * (1 - te) + hi * te;
}

} // namespace pl
