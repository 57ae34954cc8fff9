// test_overlay.cpp: the model's lines over the photo land where the room's corners, edges and the
// horizon project, in the panorama (yaw included, cut at the seam) and in a pinhole view.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include "geometry/fit.h" // scene_point_to_pixel
#include "geometry/overlay.h"

namespace pl {
namespace {

Scene room(Projection p, double yaw) {
    Scene s;
    s.room.min = {-1.0, -1.5, -2.0};
    s.room.max = {3.0, 1.0, 2.0};
    s.panorama.frame = {p, 1.5, -1.5, yaw};
    Window w;
    w.corners = {{-0.6, -0.5, 2.0}, {0.6, -0.5, 2.0}, {0.6, 0.6, 2.0}, {-0.6, 0.6, 2.0}};
    w.face = Face::z_max;
    s.windows.push_back(w);
    return s;
}

glm::ivec3 at(const std::vector<unsigned char>& rgba, int w, double x, double y) {
    const int h = int(rgba.size() / 4 / size_t(w));
    const int ix = std::clamp(int(std::floor(x)), 0, w - 1), iy = std::clamp(int(std::floor(y)), 0, h - 1);
    const size_t i = (size_t(iy) * size_t(w) + size_t(ix)) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

// Some pixel within one of (x, y) shows `colour` (antialiased: a line between two pixel centres
// covers each of them 75%, so "shows" is within 120 levels summed; the grey photo is 385 or more away).
bool drawn_near(const std::vector<unsigned char>& rgba, int w, double x, double y, glm::ivec3 colour) {
    for (double dy : {0.0, -1.0, 1.0})
        for (double dx : {0.0, -1.0, 1.0}) {
            const glm::ivec3 d = at(rgba, w, x + dx, y + dy) - colour;
            if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) <= 120) return true;
        }
    return false;
}

const glm::ivec3 kGrey(100);

TEST(Overlay, PanoramaLinesPassThroughTheCorners) {
    for (Projection p : {Projection::equirectangular, Projection::cylindrical})
        for (double yaw : {0.0, 23.0, -140.0}) {
            const Scene s = room(p, yaw);
            const int W = 1024, H = 512;
            std::vector<unsigned char> rgba(size_t(W) * H * 4, 100);
            const std::vector<OverlayLine> lines = overlay_panorama_lines(s, W, H);
            for (const OverlayLine& l : lines)
                for (const glm::dvec2& q : l.points) {
                    ASSERT_GE(q.x, 0.0);
                    ASSERT_LE(q.x, W);
                }
            draw_overlay(lines, W, H, 1.5, &rgba);
            // Floor corner (x max, z min) and a point halfway up its vertical edge: magenta.
            for (double y : {-1.5, 0.3}) {
                const glm::dvec2 c = scene_point_to_pixel(s.panorama.frame, W, H, {3.0, y, -2.0});
                EXPECT_TRUE(drawn_near(rgba, W, c.x, c.y, overlay_colour(OverlayKind::room_edge))) << yaw << " " << y;
            }
            // A window's edge midpoint: cyan (drawn last, on top).
            const glm::dvec2 wm = scene_point_to_pixel(s.panorama.frame, W, H, {0.3, -0.5, 2.0});
            EXPECT_TRUE(drawn_near(rgba, W, wm.x, wm.y, overlay_colour(OverlayKind::window))) << yaw;
            // The horizon, away from the vertical edges: yellow.
            const double hy = p == Projection::equirectangular ? H / 2.0 : H * 0.5;
            const glm::dvec2 mid = scene_point_to_pixel(s.panorama.frame, W, H, {1.0, 0.0, -2.0});
            EXPECT_TRUE(drawn_near(rgba, W, mid.x, hy, overlay_colour(OverlayKind::horizon))) << yaw;
            // A point of the wall away from every line keeps the photo.
            const glm::dvec2 wall = scene_point_to_pixel(s.panorama.frame, W, H, {1.0, -0.7, -2.0});
            EXPECT_EQ(at(rgba, W, wall.x, wall.y), kGrey) << yaw;
            // Antialiased: beside the line, pixels partly magenta (between the dark halo and full).
            const glm::dvec2 c = scene_point_to_pixel(s.panorama.frame, W, H, {3.0, 0.3, -2.0});
            int partial = 0;
            for (int dx = -3; dx <= 3; ++dx) {
                const glm::ivec3 px = at(rgba, W, c.x + dx, c.y);
                partial += px.x > 60 && px.x < 235 && px.y < 60;
            }
            EXPECT_GE(partial, 1) << yaw;
        }
}

TEST(Overlay, ViewLinesAreThePinholeProjection) {
    const Scene s = room(Projection::equirectangular, 0.0);
    // Looking along -z, 90 degrees both ways: x_ndc = x / -z, y_ndc = y / -z.
    const ViewBasis v{{0, 0, -1}, {1, 0, 0}, {0, 1, 0}};
    const int W = 512, H = 512;
    std::vector<unsigned char> rgba(size_t(W) * H * 4, 100);
    draw_overlay(overlay_view_lines(s, v, W, H), W, H, 1.5, &rgba);
    const glm::ivec3 magenta = overlay_colour(OverlayKind::room_edge);
    EXPECT_TRUE(drawn_near(rgba, W, 128.0, 350.0, magenta)); // the edge x = -1, z = -2: x_ndc = -0.5
    EXPECT_TRUE(drawn_near(rgba, W, 300.0, 448.0, magenta)); // the floor's edge at z = -2: y_ndc = -0.75
    EXPECT_TRUE(drawn_near(rgba, W, 300.0, 128.0, magenta)); // the ceiling's edge at z = -2: y_ndc = 0.5
    EXPECT_TRUE(drawn_near(rgba, W, 300.0, 256.0, overlay_colour(OverlayKind::horizon)));
    EXPECT_EQ(at(rgba, W, 300.0, 350.0), kGrey);
    // Behind the eye: the window (z = +2) is not drawn.
    for (const OverlayLine& l : overlay_view_lines(s, v, W, H)) EXPECT_NE(l.kind, OverlayKind::window);
}

} // namespace
} // namespace pl
