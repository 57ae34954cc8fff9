// random_scene.h: reproducible random rooms, windows and lights for the accuracy and stability
// tests and the benchmark: boxes around the eye, 1-4 convex windows on random faces, a sun or a
// point light placed so that it usually shines through one of them.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include "scene/room_box.h"
#include "scene/scene.h"

namespace pl::test {

struct RandomCase {
    Scene scene;
    Light light;
    int width = 512, height = 128;
};

inline RandomCase random_case(uint32_t seed, int windows = 0) {
    std::mt19937 rng(seed);
    auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto I = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    RandomCase c;
    Scene& s = c.scene;
    s.room.min = {-U(0.5, 3.0), -U(0.5, 2.5), -U(0.5, 3.0)};
    s.room.max = {U(0.5, 3.0), U(0.3, 2.0), U(0.5, 3.0)};
    const bool cyl = I(0, 1) == 0;
    s.panorama.frame.projection = cyl ? Projection::cylindrical : Projection::equirectangular;
    if (cyl) {
        s.panorama.frame.top = U(0.4, 2.0);
        s.panorama.frame.bottom = -U(0.4, 2.0);
    }
    static const int sizes[][2] = {{512, 128}, {512, 256}, {768, 256}, {1024, 256}, {1024, 512}};
    const int k = I(0, 4);
    c.width = sizes[k][0];
    c.height = sizes[k][1];
    const int nw = windows > 0 ? windows : I(1, 4);
    for (int w = 0; w < nw; ++w) {
        Window win;
        win.face = all_faces[static_cast<size_t>(I(0, 5))];
        const int ax = face_axis(win.face), ua = face_u_axis(win.face), va = face_v_axis(win.face);
        // An ellipse inside the face; corners at sorted angles at least 30 degrees apart: convex.
        const double u0 = s.room.min[ua], u1 = s.room.max[ua], v0 = s.room.min[va], v1 = s.room.max[va];
        const double cu = U(u0 + 0.25 * (u1 - u0), u1 - 0.25 * (u1 - u0));
        const double cv = U(v0 + 0.25 * (v1 - v0), v1 - 0.25 * (v1 - v0));
        const double ru = U(0.1, 0.95) * std::min(cu - u0, u1 - cu);
        const double rv = U(0.1, 0.95) * std::min(cv - v0, v1 - cv);
        const int n = I(3, 6);
        const double step = 2.0 * std::numbers::pi / n;
        const double start = U(0.0, 2.0 * std::numbers::pi);
        for (int i = 0; i < n; ++i) {
            const double a = start + step * (i + U(-0.2, 0.2));
            glm::dvec3 p;
            p[ax] = face_value(s.room, win.face);
            p[ua] = cu + ru * std::cos(a);
            p[va] = cv + rv * std::sin(a);
            win.corners.push_back(p);
        }
        s.windows.push_back(win);
    }
    // Aim the light at one window from outside, so most cases have a patch.
    const Window& target = s.windows[static_cast<size_t>(I(0, nw - 1))];
    const glm::dvec3 n_out = face_outward_normal(target.face);
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : target.corners) centre += p;
    centre /= static_cast<double>(target.corners.size());
    glm::dvec3 dir(U(-1, 1), U(-1, 1), U(-1, 1));
    if (glm::length(dir) < 1e-3) dir = n_out;
    dir = glm::normalize(dir);
    if (glm::dot(dir, n_out) < 0.05) dir = glm::normalize(dir + n_out * (0.05 - glm::dot(dir, n_out) + U(0.0, 1.0)));
    if (I(0, 1) == 0) {
        c.light.type = LightType::sun;
        c.light.azimuth_deg = std::atan2(dir.x, -dir.z) * 180.0 / std::numbers::pi;
        c.light.elevation_deg = std::asin(std::clamp(dir.y, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    } else {
        c.light.type = LightType::point;
        c.light.position = centre + dir * U(0.1, 6.0);
    }
    s.light = c.light;
    return c;
}

} // namespace pl::test
