// test_oracle.cpp: the beams' planes and refusals (light behind the wall, in its plane, inside
// the room) and the CPU oracle's basic behaviour; test_oracle_truth.cpp checks it against POV-Ray.
#include <gtest/gtest.h>
#include <cmath>
#include "geometry/highlight.h"

namespace pl {
namespace {

Scene simple_scene() {
    Scene s;
    s.room = {{-2, -1.5, -2}, {2, 1, 2}};
    s.panorama.frame = {Projection::cylindrical, 1.5, -1.5};
    Window w;
    w.corners = {{-0.6, -0.5, -2}, {0.6, -0.5, -2}, {0.6, 0.6, -2}, {-0.6, 0.6, -2}};
    w.face = Face::z_min;
    s.windows.push_back(w);
    return s;
}

Light sun(double az, double el) {
    Light l;
    l.type = LightType::sun;
    l.azimuth_deg = az;
    l.elevation_deg = el;
    return l;
}
Light point(glm::dvec3 p) {
    Light l;
    l.type = LightType::point;
    l.position = p;
    return l;
}

TEST(Beams, PlanesAreUnitAndHoldTheWindowEdges) {
    const Scene s = simple_scene();
    for (const Light& l : {sun(10, 20), point({0.3, 0.9, -2.4})}) {
        const std::vector<Beam> beams = light_beams(s, l);
        ASSERT_EQ(beams.size(), 1u);
        ASSERT_EQ(beams[0].planes.size(), 5u);
        EXPECT_EQ(beams[0].face, Face::z_min);
        for (const BeamPlane& p : beams[0].planes) {
            EXPECT_NEAR(glm::length(p.n), 1.0, 1e-12);
            for (const glm::dvec3& c : s.windows[0].corners) EXPECT_GE(glm::dot(p.n, c) + p.d, -1e-12);
        }
        // The room's centre region behind the eye is on the inner side of the window plane.
        EXPECT_GT(glm::dot(beams[0].planes[0].n, glm::dvec3(0, 0, 0)) + beams[0].planes[0].d, 0.0);
    }
}

TEST(Beams, NoBeamWhenTheLightCannotShineIn) {
    const Scene s = simple_scene();
    EXPECT_TRUE(light_beams(s, sun(180, 10)).empty());   // behind the window's wall
    EXPECT_TRUE(light_beams(s, sun(90, 0)).empty());     // in the window's plane
    EXPECT_TRUE(light_beams(s, sun(0, 90)).empty());     // straight up: parallel to the wall
    EXPECT_TRUE(light_beams(s, point({0, 0, 0})).empty());      // inside the room
    EXPECT_TRUE(light_beams(s, point({0.3, 0.2, -2})).empty()); // in the window's plane
    EXPECT_TRUE(light_beams(s, point({0, 0, NAN})).empty());
    EXPECT_EQ(light_beams(s, sun(0, 0)).size(), 1u);
    const std::vector<unsigned char> m = oracle_mask(s, sun(90, 0), 256, 64);
    for (unsigned char v : m) EXPECT_EQ(v, 0);
}

TEST(Oracle, LooksOutOfTheWindowUnlitAndOppositeWallLit) {
    const Scene s = simple_scene();
    const int W = 512, H = 128;
    const std::vector<unsigned char> m = oracle_mask(s, sun(0, 0), W, H);
    // Straight ahead (through the window): 0. Straight behind at the horizon: the patch.
    EXPECT_EQ(m[static_cast<size_t>(H / 2) * W + W / 2], 0);
    EXPECT_EQ(m[static_cast<size_t>(H / 2) * W + 0], 255);
    EXPECT_EQ(m[static_cast<size_t>(H / 2) * W + W - 1], 255);
}

} // namespace
} // namespace pl
