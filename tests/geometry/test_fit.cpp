// test_fit.cpp: `panolight fit`'s solver on generated rooms of known geometry (fit_cases.h), its
// points-file parser and every rejection the contract names (docs/scene-format.md).
#include <gtest/gtest.h>
#include <cmath>
#include "fit_cases.h"
#include "geometry/fit.h"

namespace pl {
namespace {

TEST(Fit, ExactMarksGiveTheRoomBack) {
    for (uint32_t seed = 1; seed <= 40; ++seed) {
        for (bool cyl : {false, true}) {
            const test::FitCase c = test::make_fit_case(seed, 0.0, cyl);
            FitResult r;
            std::string err;
            ASSERT_TRUE(fit_room(c.input, {}, &r, &err)) << "seed " << seed << ": " << err;
            const test::FitErrors e = test::fit_errors(c, r.scene);
            EXPECT_LT(e.floor_rel, 1e-6) << seed;
            EXPECT_LT(e.ceiling_m, 1e-6) << seed;
            EXPECT_LT(e.window_m, 1e-6) << seed;
            EXPECT_LT(r.residuals[size_t(r.worst)].px, 1e-3) << seed;
            EXPECT_EQ(r.residuals.size(), c.input.floor.size() + c.input.ceiling.size() + 4 * c.input.windows.size());
        }
    }
}

// The issue's bounds at 0.3 px of noise on a 4096-wide panorama: every floor corner within 0.5% of
// its distance from the camera (all four marked; with three, the fourth rests on single marks:
// within 1%), the ceiling within 1 cm, every window corner within 3 cm.
TEST(Fit, AccuracyAtPointThreePixelsOfNoise) {
    test::FitErrors worst4, worst3;
    int n4 = 0, n3 = 0;
    for (uint32_t seed = 100; seed < 400; ++seed) {
        for (bool cyl : {false, true}) {
            const test::FitCase c = test::make_fit_case(seed, 0.3, cyl);
            FitResult r;
            std::string err;
            ASSERT_TRUE(fit_room(c.input, {}, &r, &err)) << "seed " << seed << ": " << err;
            const test::FitErrors e = test::fit_errors(c, r.scene);
            const bool four = c.input.floor.size() == 4;
            EXPECT_LE(e.floor_rel, four ? 0.005 : 0.01) << "seed " << seed << (cyl ? " cyl" : " equirect");
            if (c.input.ceiling.empty()) {
                EXPECT_LT(e.ceiling_m, 1e-9);
            }
            EXPECT_LE(e.ceiling_m, 0.01) << "seed " << seed;
            EXPECT_LE(e.window_m, 0.03) << "seed " << seed;
            test::FitErrors& w = four ? worst4 : worst3;
            w.floor_rel = std::max(w.floor_rel, e.floor_rel);
            w.ceiling_m = std::max(w.ceiling_m, e.ceiling_m);
            w.window_m = std::max(w.window_m, e.window_m);
            ++(four ? n4 : n3);
        }
    }
    EXPECT_GT(n3, 50); // both kinds were tried
    std::printf("fit at 0.3 px: %d rooms with 4 floor corners: worst floor corner %.4f %% of its distance, ceiling "
                "%.2f mm, window corner %.2f mm; %d rooms with 3: %.4f %%, %.2f mm, %.2f mm\n",
                n4, 100 * worst4.floor_rel, 1000 * worst4.ceiling_m, 1000 * worst4.window_m, n3, 100 * worst3.floor_rel,
                1000 * worst3.ceiling_m, 1000 * worst3.window_m);
}

TEST(Fit, YawIsFoundAndTheSceneHasIt) {
    const test::FitCase c = test::make_fit_case(7, 0.0, false);
    FitResult r;
    std::string err;
    ASSERT_TRUE(fit_room(c.input, {}, &r, &err)) << err;
    const double d = std::remainder(r.scene.panorama.frame.yaw_deg - c.truth.panorama.frame.yaw_deg, 90.0);
    EXPECT_NEAR(d, 0.0, 1e-6);
    EXPECT_GT(r.scene.panorama.frame.yaw_deg, -45.0 - 1e-6);
    EXPECT_LE(r.scene.panorama.frame.yaw_deg, 45.0 + 1e-6);
    // The written scene loads and gives the same room.
    const std::string text = fit_scene_toml(r, "room.jpg", "test");
    Scene s;
    ASSERT_TRUE(parse_scene(text, "fitted.toml", &s, &err, false)) << err << "\n" << text;
    EXPECT_NEAR(s.panorama.frame.yaw_deg, r.scene.panorama.frame.yaw_deg, 1e-5);
    EXPECT_NEAR(s.room.min.x, r.scene.room.min.x, 1e-5);
    EXPECT_EQ(s.windows.size(), c.truth.windows.size());
}

FitInput good_input() { return test::make_fit_case(3, 0.0, false).input; }

std::string fit_error(const FitInput& in, double bound = 3.0) {
    FitResult r;
    std::string err;
    FitOptions o;
    o.max_residual_px = bound;
    EXPECT_FALSE(fit_room(in, o, &r, &err));
    return err;
}

TEST(Fit, PointsNoBoxFitsNameTheWorst) {
    FitInput in = good_input();
    in.floor[1].px.x += 40.0; // a wrong mark
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("no room fits the points"), std::string::npos) << err;
    EXPECT_NE(err.find("px from the fitted room"), std::string::npos) << err;
    EXPECT_NE(err.find("--max-residual-px 3"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos);
    // A looser bound accepts it.
    FitResult r;
    FitOptions loose;
    loose.max_residual_px = 1000;
    std::string e2;
    EXPECT_TRUE(fit_room(in, loose, &r, &e2)) << e2;
    EXPECT_GT(r.residuals[size_t(r.worst)].px, 3.0);
}

TEST(Fit, PointOutsideTheImage) {
    FitInput in = good_input();
    in.floor[2].px.x = 5000;
    EXPECT_NE(fit_error(in).find("key 'fit.floor_corners[2]': (5000, "), std::string::npos) << fit_error(in);
    in = good_input();
    in.windows[0].corners[1].px.y = -3;
    EXPECT_NE(fit_error(in).find("is outside the image (4096 x 2048 pixels"), std::string::npos);
}

TEST(Fit, TwoCornersAtOnePlace) {
    FitInput in = good_input();
    in.floor[3].px = in.floor[1].px + glm::dvec2(0.3, 0.2);
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("key 'fit.floor_corners[3]': two corners at one place"), std::string::npos) << err;
    EXPECT_NE(err.find("fit.floor_corners[1]"), std::string::npos) << err;
}

TEST(Fit, FloorCornerAboveTheHorizon) {
    FitInput in = good_input();
    in.floor[0].px.y = 100;
    EXPECT_NE(fit_error(in).find("not below the horizon"), std::string::npos) << fit_error(in);
}

TEST(Fit, WindowOnNoWall) {
    FitInput in = good_input();
    // A "window" whose corners are marked on the floor.
    for (int k = 0; k < 4; ++k) in.windows[0].corners[size_t(k)].px = {1000.0 + 60.0 * (k % 2), 1900.0 + 40.0 * (k / 2)};
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("falls on no wall"), std::string::npos) << err;
    EXPECT_NE(err.find("floor"), std::string::npos) << err;
}

TEST(Fit, WindowAcrossTwoWalls) {
    const test::FitCase c = test::make_fit_case(3, 0.0, false);
    FitInput in = c.input;
    // Mark one window corner on another wall: halfway round the room.
    in.windows[0].corners[2].px.x = std::fmod(in.windows[0].corners[2].px.x + 2048.0, 4096.0);
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("falls on no wall"), std::string::npos) << err;
}

// Found by fuzz_fit: corners not in order around the opening (so no rectangle) make a window the
// scene loader refuses; the fit refuses it first, naming the window.
TEST(Fit, WindowCornersOutOfOrder) {
    FitInput in = good_input();
    std::swap(in.windows[0].corners[1].px, in.windows[0].corners[2].px);
    in.windows[0].corners.push_back({in.windows[0].corners[3].px + glm::dvec2(-2.0, 1.0), "fit.window[0].corners[4]", 1});
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("key 'fit.window[0].corners': the fitted window is no scene window"), std::string::npos) << err;
}

TEST(Fit, TwoMarksOfOneRoomCorner) {
    FitInput in = good_input();
    in.floor.resize(3);
    in.floor[2].px = in.floor[0].px + glm::dvec2(8.0, 3.0); // two marks near one corner
    const std::string err = fit_error(in);
    EXPECT_NE(err.find("fit.floor_corners"), std::string::npos) << err;
}

const char* kPoints = R"([fit]
image = "room.jpg"
projection = "equirectangular"
camera_height = 1.5
floor_corners = [[812.5, 1490.0], [1530.0, 1402.25], [2610.0, 1415.0], [3400.5, 1500.0]]
ceiling_corners = [[812.0, 610.0]]
[[fit.window]]
corners = [[2000.0, 700.0], [2300.0, 700.0], [2300.0, 900.0], [2000.0, 900.0]]
)";

TEST(FitPoints, ParsesTheContract) {
    FitInput in;
    std::string err;
    ASSERT_TRUE(parse_fit_points(kPoints, "dir/points.toml", &in, &err)) << err;
    EXPECT_EQ(in.image, "dir/room.jpg");
    EXPECT_EQ(in.frame.projection, Projection::equirectangular);
    EXPECT_EQ(in.camera_height, 1.5);
    ASSERT_EQ(in.floor.size(), 4u);
    EXPECT_EQ(in.floor[1].px, glm::dvec2(1530.0, 1402.25));
    EXPECT_EQ(in.floor[1].key, "fit.floor_corners[1]");
    EXPECT_EQ(in.floor[1].line, 5u);
    ASSERT_EQ(in.ceiling.size(), 1u);
    ASSERT_EQ(in.windows.size(), 1u);
    EXPECT_EQ(in.windows[0].corners[3].key, "fit.window[0].corners[3]");
}

std::string parse_error(const std::string& text) {
    FitInput in;
    std::string err;
    EXPECT_FALSE(parse_fit_points(text, "p.toml", &in, &err));
    return err;
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
    const size_t at = s.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    return s.replace(at, a.size(), b);
}

TEST(FitPoints, Rejections) {
    EXPECT_EQ(parse_error(replace(kPoints, "[[812.5, 1490.0], [1530.0, 1402.25], ", "[")),
              "p.toml:5: key 'fit.floor_corners': too few points: the floor needs 3 to 4 (got 2)");
    EXPECT_NE(parse_error(replace(kPoints, "ceiling_corners = [[812.0, 610.0]]", "")).find("key 'fit.ceiling_corners': missing"),
              std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "camera_height = 1.5", "camera_height = 1.5\nceiling_height = 2.5"))
                  .find("not both"),
              std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "[1530.0, 1402.25]", "[1530.0]")).find("key 'fit.floor_corners[1]': expected a pixel"),
              std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "camera_height", "camera_hieght")).find("unknown key"), std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "corners = [[2000.0, 700.0], [2300.0, 700.0], ", "corners = ["))
                  .find("too few points: a window needs at least 3 (got 2)"),
              std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "\"equirectangular\"", "\"cylindrical\"")).find("key 'fit.top': missing"),
              std::string::npos);
    EXPECT_NE(parse_error(replace(kPoints, "[[fit.window]]", "[[fit.windows]]")).find("unknown key"), std::string::npos);
}

} // namespace
} // namespace pl
