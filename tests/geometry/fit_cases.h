// fit_cases.h: generated rooms with known geometry for `panolight fit`'s accuracy (the test
// test_fit.cpp and the chart tool fit_accuracy.cpp): a box around a level camera, turned by a
// random yaw, windows on its walls, and the pixels where a person would mark the corners, with
// Gaussian noise of a given standard deviation on each coordinate.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include "geometry/fit.h"
#include "scene/room_box.h"

namespace pl::test {

struct FitCase {
    Scene truth;        // the room as it is (yaw in truth.panorama.frame)
    double camera_height = 1.5;
    FitInput input;     // what was marked
};

// Marks on a 4096-wide panorama (equirectangular 4096 x 2048 or cylindrical 4096 x 1956,
// top 1.5, bottom -1.5). Every corner is visible in both projections. Each wall is 1.6 m to
// `max_wall` from the camera (default: rooms 3.2 to 8 m on a side), the camera 1.2 to 1.8 m high.
inline FitCase make_fit_case(uint32_t seed, double noise_px, bool cylindrical, double max_wall = 4.0) {
    std::mt19937 rng(seed);
    auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    std::normal_distribution<double> noise(0.0, 1.0);
    FitCase c;
    c.camera_height = U(1.2, 1.8);
    const double ceiling = U(2.4, 3.4);
    Scene& s = c.truth;
    s.room.min = {-U(1.6, max_wall), -c.camera_height, -U(1.6, max_wall)};
    s.room.max = {U(1.6, max_wall), ceiling - c.camera_height, U(1.6, max_wall)};
    s.panorama.frame.projection = cylindrical ? Projection::cylindrical : Projection::equirectangular;
    s.panorama.frame.top = 1.5;
    s.panorama.frame.bottom = -1.5;
    s.panorama.frame.yaw_deg = U(-180.0, 180.0);
    const int nwin = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < nwin; ++k) { // a level rectangle on a wall, corners in order
        const Face f = std::array<Face, 4>{Face::x_min, Face::x_max, Face::z_min, Face::z_max}[rng() % 4];
        const int ax = face_axis(f), h = ax == 0 ? 2 : 0;
        const double lo = s.room.min[h], hi = s.room.max[h];
        const double w = U(0.5, std::min(2.0, 0.8 * (hi - lo)));
        const double h0 = U(lo + 0.05, hi - 0.05 - w);
        const double y0 = U(s.room.min.y + 0.3, 0.2), y1 = U(y0 + 0.4, s.room.max.y - 0.1);
        Window win;
        win.face = f;
        for (glm::dvec2 q : {glm::dvec2(h0, y0), glm::dvec2(h0 + w, y0), glm::dvec2(h0 + w, y1), glm::dvec2(h0, y1)}) {
            glm::dvec3 p;
            p[ax] = face_value(s.room, f);
            p[h] = q.x;
            p.y = q.y;
            win.corners.push_back(p);
        }
        s.windows.push_back(win);
    }
    FitInput& in = c.input;
    in.path = "generated.toml";
    in.frame = s.panorama.frame;
    in.frame.yaw_deg = 0.0;
    in.width = 4096;
    in.height = cylindrical ? 1956 : 2048;
    in.camera_height = c.camera_height;
    auto mark = [&](const glm::dvec3& p, const std::string& key) {
        glm::dvec2 px = scene_point_to_pixel(s.panorama.frame, in.width, in.height, p);
        px += glm::dvec2(noise(rng), noise(rng)) * noise_px;
        px.x = std::fmod(px.x + in.width, double(in.width));
        return FitPoint{px, key, 1};
    };
    std::vector<glm::dvec3> corners;
    for (int sx = 0; sx < 2; ++sx)
        for (int sz = 0; sz < 2; ++sz)
            corners.push_back({sx ? s.room.max.x : s.room.min.x, 0.0, sz ? s.room.max.z : s.room.min.z});
    std::shuffle(corners.begin(), corners.end(), rng); // any order
    const size_t nfloor = rng() % 4 == 0 ? 3 : 4;
    for (size_t k = 0; k < nfloor; ++k)
        in.floor.push_back(mark({corners[k].x, s.room.min.y, corners[k].z}, "fit.floor_corners[" + std::to_string(k) + "]"));
    if (rng() % 5 == 0) {
        in.ceiling_height = ceiling;
    } else {
        const size_t nceil = 1 + rng() % 4;
        for (size_t k = 0; k < nceil; ++k)
            in.ceiling.push_back(
                mark({corners[k].x, s.room.max.y, corners[k].z}, "fit.ceiling_corners[" + std::to_string(k) + "]"));
    }
    for (size_t w = 0; w < s.windows.size(); ++w) {
        FitWindowMarks m;
        m.key = "fit.window[" + std::to_string(w) + "].corners";
        for (size_t k = 0; k < 4; ++k)
            m.corners.push_back(mark(s.windows[w].corners[k], m.key + "[" + std::to_string(k) + "]"));
        in.windows.push_back(m);
    }
    return c;
}

struct FitErrors {
    double floor_rel = 0.0;  // worst floor corner error / its distance from the camera
    double ceiling_m = 0.0;  // |fitted ceiling - true ceiling|
    double window_m = 0.0;   // worst window corner error
};

// Compares in the image's frame (a fit may name the walls differently: yaw 90 degrees apart).
inline FitErrors fit_errors(const FitCase& c, const Scene& fitted) {
    FitErrors e;
    auto image_frame = [](const Scene& s, const glm::dvec3& p) { return rotate_azimuth(p, -s.panorama.frame.yaw_deg); };
    for (int sx = 0; sx < 2; ++sx)
        for (int sz = 0; sz < 2; ++sz) {
            const Room& t = c.truth.room;
            const glm::dvec3 truth = image_frame(c.truth, {sx ? t.max.x : t.min.x, t.min.y, sz ? t.max.z : t.min.z});
            double best = INFINITY;
            for (int fx = 0; fx < 2; ++fx)
                for (int fz = 0; fz < 2; ++fz) {
                    const Room& f = fitted.room;
                    const glm::dvec3 p = image_frame(fitted, {fx ? f.max.x : f.min.x, f.min.y, fz ? f.max.z : f.min.z});
                    best = std::min(best, glm::length(p - truth));
                }
            e.floor_rel = std::max(e.floor_rel, best / glm::length(truth));
        }
    e.ceiling_m = std::fabs(fitted.room.max.y - c.truth.room.max.y);
    for (size_t w = 0; w < c.truth.windows.size() && w < fitted.windows.size(); ++w)
        for (size_t k = 0; k < c.truth.windows[w].corners.size(); ++k)
            e.window_m = std::max(e.window_m, glm::length(image_frame(fitted, fitted.windows[w].corners[k]) -
                                                          image_frame(c.truth, c.truth.windows[w].corners[k])));
    return e;
}

} // namespace pl::test
