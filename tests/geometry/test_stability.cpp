// test_stability.cpp: the light swept over the whole sphere (exact poles, the horizon, azimuths
// along the walls and in the window's plane) and point lights on a grid (inside the room, in
// the window's plane, behind its wall): no NaN, no crash, every quad inside the image, the
// quads close to the oracle, and a small light move changing the mask only as much as the
// oracle's does.
#include <gtest/gtest.h>
#include <cmath>
#include "geometry/highlight.h"
#include "geometry/raster.h"
#include "truth.h"

namespace pl {
namespace {

Scene sweep_scene(Projection proj) {
    Scene s;
    s.room = {{-2, -1.5, -2}, {2, 1, 2}};
    s.panorama.frame = {proj, 1.5, -1.5};
    Window w;
    w.corners = {{-0.6, -0.5, -2}, {0.6, -0.5, -2}, {0.6, 0.6, -2}, {-0.6, 0.6, -2}};
    w.face = Face::z_min;
    s.windows.push_back(w);
    // A skylight and a triangle on a side wall reaching the room's edge, for the other faces.
    Window sky;
    sky.corners = {{-0.5, 1, 0.5}, {0.5, 1, 0.5}, {0.5, 1, 1.5}, {-0.5, 1, 1.5}};
    sky.face = Face::y_max;
    s.windows.push_back(sky);
    Window tri;
    tri.corners = {{2, -1.5, 1}, {2, -1.5, 2}, {2, 0.5, 2}};
    tri.face = Face::x_max;
    s.windows.push_back(tri);
    return s;
}

Light sun(double az, double el) {
    Light l;
    l.type = LightType::sun;
    l.azimuth_deg = az;
    l.elevation_deg = el;
    return l;
}

// Checks one light: every vertex finite and inside, quads within edge tolerance of the oracle.
// Returns the rasterized quads mask for the move check.
std::vector<unsigned char> check_light(const Scene& s, const Light& l, int W, int H, const std::string& what,
                                       std::vector<unsigned char>* oracle_out) {
    for (Method m : {Method::quads, Method::paper, Method::exact}) {
        const Highlight h = compute_highlight(s, l, m, W, H);
        for (const HighlightPiece& p : h.pieces) {
            for (const glm::dvec3& v : p.polygon)
                EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << what;
            for (const PanoQuad& q : p.quads)
                for (const QuadVertex& v : q.v) {
                    EXPECT_TRUE(v.px.x >= 0 && v.px.x <= W && v.px.y >= 0 && v.px.y <= H)
                        << what << " " << method_name(m) << " px " << v.px.x << "," << v.px.y;
                    EXPECT_TRUE(std::isfinite(v.irradiance) && std::isfinite(v.window_uv.x) &&
                                std::isfinite(v.window_uv.y))
                        << what << " " << method_name(m);
                }
        }
    }
    for (const Beam& b : light_beams(s, l))
        for (const BeamPlane& p : b.planes) EXPECT_NEAR(glm::length(p.n), 1.0, 1e-9) << what;
    const Highlight h = compute_highlight(s, l, Method::quads, W, H);
    std::vector<unsigned char> mask = rasterize_highlight(h, W, H);
    *oracle_out = oracle_mask(s, l, W, H);
    const test::MaskCompare c = test::compare_masks(mask, *oracle_out);
    const int64_t edge = test::edge_texels(*oracle_out, W, H);
    EXPECT_LE(c.differ(), edge / 2 + 8) << what << " lit " << c.both + c.only_b << " edge " << edge;
    return mask;
}

class SunSweep : public ::testing::TestWithParam<Projection> {};

TEST_P(SunSweep, WholeSphereIncludingDegenerateDirections) {
    const Scene s = sweep_scene(GetParam());
    const int W = 256, H = GetParam() == Projection::cylindrical ? 64 : 128;
    std::vector<double> azs, els;
    for (double a = -180; a <= 180; a += 15) azs.push_back(a);
    for (double a : {-135.0, -45.0, 45.0, 135.0, 90.0 + 1e-9, -90.0 - 1e-9, 1e-12}) azs.push_back(a);
    for (double e = -90; e <= 90; e += 15) els.push_back(e);
    for (double e : {-89.999999, 89.999999, 1e-9, -1e-9, 0.3}) els.push_back(e);
    int lit_cases = 0;
    for (double az : azs) {
        for (double el : els) {
            const std::string what = "sun " + std::to_string(az) + "," + std::to_string(el);
            std::vector<unsigned char> o0, o1;
            const std::vector<unsigned char> m0 = check_light(s, sun(az, el), W, H, what, &o0);
            const std::vector<unsigned char> m1 = check_light(s, sun(az + 0.05, el + (el < 89 ? 0.05 : -0.05)), W, H, what + " moved", &o1);
            // A small move changes the quads' mask no more than it changes the truth, give or take
            // the edge texels a chord may flip.
            const int64_t moved = test::compare_masks(m0, m1).differ();
            const int64_t truth_moved = test::compare_masks(o0, o1).differ();
            const int64_t edge = test::edge_texels(o0, W, H) + test::edge_texels(o1, W, H);
            EXPECT_LE(moved, truth_moved + edge / 2 + 8) << what;
            lit_cases += test::compare_masks(o0, o0).both > 0;
        }
    }
    EXPECT_GT(lit_cases, 50);
}

INSTANTIATE_TEST_SUITE_P(Projections, SunSweep, ::testing::Values(Projection::cylindrical, Projection::equirectangular));

TEST(PointSweep, GridIncludingWindowPlaneInsideAndBehind) {
    const Scene s = sweep_scene(Projection::cylindrical);
    const int W = 256, H = 64;
    int lit_cases = 0;
    for (double x : {-3.0, -2.0, -0.6, 0.0, 0.3, 2.0, 3.0})
        for (double y : {-2.5, -1.5, 0.0, 0.6, 1.0, 2.0})
            for (double z : {-4.0, -2.0, -2.0 - 1e-12, -1.0, 0.0, 2.0, 3.0}) {
                Light l;
                l.type = LightType::point;
                l.position = {x, y, z};
                std::vector<unsigned char> o;
                check_light(s, l, W, H, "point " + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z), &o);
                lit_cases += test::compare_masks(o, o).both > 0;
            }
    EXPECT_GT(lit_cases, 20);
}

TEST(Degenerate, NoPatchWhereTheLightCannotShineIn) {
    const Scene s = sweep_scene(Projection::cylindrical);
    Scene one = s;
    one.windows.resize(1);
    for (const Light& l : {sun(90, 0), sun(-90, 30), sun(180, 10), sun(0, 90), sun(0, -90)}) {
        EXPECT_TRUE(compute_highlight(one, l, Method::quads, 256, 64).pieces.empty());
        EXPECT_TRUE(compute_highlight(one, l, Method::paper, 256, 64).pieces.empty());
    }
    Light inside;
    inside.type = LightType::point;
    inside.position = {0.2, 0.1, 0.3};
    EXPECT_TRUE(compute_highlight(one, inside, Method::quads, 256, 64).pieces.empty());
    Light in_plane = inside;
    in_plane.position = {0.0, 0.0, -2.0};
    EXPECT_TRUE(compute_highlight(one, in_plane, Method::quads, 256, 64).pieces.empty());
    EXPECT_TRUE(compute_highlight(one, in_plane, Method::paper, 256, 64).pieces.empty());
    EXPECT_TRUE(compute_highlight(one, sun(0, 10), Method::quads, 0, 0).quad_count() == 0);
}

} // namespace
} // namespace pl
