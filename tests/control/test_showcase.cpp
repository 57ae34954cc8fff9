// test_showcase.cpp: the light as the camera sees it (scene_light.h), the camera that follows it
// (view_follow.h) and what the scene's survey does to the knob and the demo (controller.h).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <string>
#include "control/scene_light.h"
#include "control/view_follow.h"
#include "sim_clock.h"

namespace pl {
namespace {

using test::SimClock;
using test::step;
using test::sun_at;
using test::turn;

HighlightPiece square_piece(double z, double x0, double x1, double y0, double y1, Face face, int window) {
    HighlightPiece p;
    p.face = face;
    p.window = window;
    p.polygon = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
    return p;
}

TEST(LitScreenFraction, FromTheFrustum) {
    Highlight h;
    h.pieces.push_back(square_piece(-1.0, -10, 10, -10, 10, Face::z_min, 0)); // fills the view ahead
    EXPECT_NEAR(lit_screen_fraction(h, 0.0, 0.0, 70.0, 16.0 / 9.0), 1.0, 1e-9);
    EXPECT_NEAR(lit_screen_fraction(h, 180.0, 0.0, 70.0, 16.0 / 9.0), 0.0, 1e-12); // behind
    h.pieces[0] = square_piece(-1.0, 0.0, 10, -10, 10, Face::z_min, 0);             // the right half
    EXPECT_NEAR(lit_screen_fraction(h, 0.0, 0.0, 70.0, 16.0 / 9.0), 0.5, 1e-9);
    // A 0.2 x 0.2 square at 1 m, square view with a 90 degree fov (the screen spans 2 x 2 m):
    h.pieces[0] = square_piece(-1.0, -0.1, 0.1, -0.1, 0.1, Face::z_min, 0);
    EXPECT_NEAR(lit_screen_fraction(h, 0.0, 0.0, 90.0, 1.0), 0.01, 1e-9);
}

TEST(PatchGroups, IrradianceWeightedCentrePerWindow) {
    Light sun = sun_at(0.0, 0.0); // toward -z, level: lights the wall z = +2 squarely (cos 1)
    Highlight h;
    h.pieces.push_back(square_piece(2.0, -1, 1, -1, 1, Face::z_max, 0)); // area 4, cos 1
    HighlightPiece floor;
    floor.face = Face::y_min; // cos 0 from a level sun: no weight
    floor.window = 0;
    floor.polygon = {{-1, -1.5, 0}, {1, -1.5, 0}, {1, -1.5, 1}, {-1, -1.5, 1}};
    h.pieces.push_back(floor);
    h.pieces.push_back(square_piece(2.0, 1.5, 2.0, 0.0, 0.5, Face::z_max, 1)); // area 0.25
    const std::vector<PatchGroup> g = patch_groups(h, sun);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g[0].window, 0);
    EXPECT_NEAR(g[0].weight, 4.0, 1e-9);
    EXPECT_NEAR(g[0].centre.x, 0.0, 1e-9);
    EXPECT_NEAR(g[0].centre.z, 2.0, 1e-9);
    EXPECT_NEAR(std::fabs(g[0].yaw_deg), 180.0, 1e-9); // +z is phi 180
    EXPECT_EQ(g[1].window, 1);
    EXPECT_NEAR(g[1].centre.x, 1.75, 1e-9);
}

ViewInput frame_input(double dt, const std::vector<PatchGroup>& groups, bool demo = false) {
    ViewInput in;
    in.dt_s = dt;
    in.demo = demo;
    in.groups = groups;
    return in;
}

PatchGroup group_at(int window, double yaw, double pitch, double weight) {
    PatchGroup g;
    g.window = window;
    g.yaw_deg = yaw;
    g.pitch_deg = pitch;
    g.weight = weight;
    return g;
}

double yaw_step(const ViewAim& a, const ViewAim& b) { return std::fabs(wrap_deg_180(b.yaw_deg - a.yaw_deg)); }

TEST(ViewFollow, StartsOnThePatchEasesWithoutOvershootAndHoldsStill) {
    ViewFrame frame;
    frame.pitch_min_deg = -20.0;
    frame.pitch_max_deg = 20.0;
    ViewFollower f(ViewSettings{}, frame, ViewAim{0.0, 0.0});
    const double dt = 1.0 / 30.0;
    std::vector<PatchGroup> g = {group_at(0, 100.0, -45.0, 1.0)};
    ViewAim a = f.update(frame_input(dt, g));
    EXPECT_DOUBLE_EQ(a.yaw_deg, 100.0);   // the first picture already looks at it
    EXPECT_DOUBLE_EQ(a.pitch_deg, -20.0); // pitch held inside the panorama
    g = {group_at(0, -150.0, 10.0, 1.0)}; // the patch jumps 110 degrees round (through 180)
    double max_step = 0.0;
    ViewAim prev = a;
    for (int i = 0; i < 300; ++i) {
        a = f.update(frame_input(dt, g));
        max_step = std::max(max_step, yaw_step(prev, a));
        // never beyond the target: the distance left only shrinks
        const double left = std::fabs(wrap_deg_180(a.yaw_deg - -150.0));
        EXPECT_LE(left, std::fabs(wrap_deg_180(prev.yaw_deg - -150.0)) + 1e-9) << i;
        prev = a;
    }
    EXPECT_LE(max_step, ViewSettings{}.max_speed_deg_s * dt + 1e-9);
    EXPECT_DOUBLE_EQ(a.yaw_deg, -150.0); // settled exactly
    EXPECT_DOUBLE_EQ(a.pitch_deg, 10.0);
    for (int i = 0; i < 300; ++i) { // a still patch: a still picture, to the last bit
        const ViewAim b = f.update(frame_input(dt, g));
        ASSERT_EQ(b.yaw_deg, a.yaw_deg);
        ASSERT_EQ(b.pitch_deg, a.pitch_deg);
    }
}

TEST(ViewFollow, OnePatchAcrossTwoWindowsWithoutPingPong) {
    ViewFollower f(ViewSettings{}, ViewFrame{}, ViewAim{0.0, 0.0});
    const double dt = 1.0 / 30.0;
    int switches = 0, last_window = -2;
    ViewAim prev{};
    double max_step = 0.0;
    // Window 0's light fades while window 1's grows, with a wobble around equal weights.
    for (int i = 0; i <= 600; ++i) {
        const double s = i / 600.0;
        const double wobble = 0.05 * std::sin(i * 0.7);
        std::vector<PatchGroup> g = {group_at(0, -40.0 + 20.0 * s, -10.0, 1.0 - s + wobble),
                                     group_at(1, 60.0 + 10.0 * s, 0.0, s)};
        std::sort(g.begin(), g.end(), [](const PatchGroup& a, const PatchGroup& b) { return a.weight > b.weight; });
        const ViewAim a = f.update(frame_input(dt, g));
        if (f.followed_window() != last_window) ++switches;
        last_window = f.followed_window();
        if (i > 0) max_step = std::max(max_step, yaw_step(prev, a));
        prev = a;
    }
    EXPECT_EQ(switches, 2); // window 0 at the start, window 1 once: no back and forth
    EXPECT_EQ(last_window, 1);
    EXPECT_LE(max_step, ViewSettings{}.max_speed_deg_s * dt + 1e-9);
}

TEST(ViewFollow, ToursWhenNothingIsLitAndTakesOverWithoutAJump) {
    ViewFollower f(ViewSettings{}, ViewFrame{}, ViewAim{30.0, 0.0});
    const double dt = 1.0 / 30.0;
    ViewAim a = f.update(frame_input(dt, {}, true));
    EXPECT_DOUBLE_EQ(a.yaw_deg, 30.0);
    ViewInput in = frame_input(dt, {}, true);
    in.tour_deg_per_s = 3.0;
    for (int i = 0; i < 300; ++i) a = f.update(in); // 10 s of tour
    EXPECT_GT(wrap_deg_180(a.yaw_deg - 30.0), 20.0);
    // The visitor takes over (interactive, still nothing lit): the camera glides to a stop.
    ViewAim prev = a;
    for (int i = 0; i < 120; ++i) {
        const ViewAim b = f.update(frame_input(dt, {}, false));
        EXPECT_LE(yaw_step(prev, b), 3.0 * dt + 1e-9) << i;
        prev = b;
    }
    const ViewAim still = f.update(frame_input(dt, {}, false));
    EXPECT_EQ(still.yaw_deg, f.update(frame_input(dt, {}, false)).yaw_deg);
}

TEST(ViewFollow, FixedAndPan) {
    ViewSettings s;
    s.follow = ViewFollow::fixed;
    ViewFollower f(s, ViewFrame{}, ViewAim{12.0, -5.0});
    std::vector<PatchGroup> g = {group_at(0, 100.0, 0.0, 1.0)};
    ViewAim a = f.update(frame_input(0.1, g));
    EXPECT_DOUBLE_EQ(a.yaw_deg, 12.0);
    EXPECT_DOUBLE_EQ(a.pitch_deg, -5.0);
    s.follow = ViewFollow::pan;
    f.reconfigure(s, ViewFrame{}, ViewAim{12.0, -5.0});
    ViewInput in = frame_input(0.1, g);
    in.pan_yaw_deg = 8.0;
    EXPECT_DOUBLE_EQ(f.update(in).yaw_deg, 20.0);
    ViewFollow parsed;
    EXPECT_TRUE(parse_view_follow("pan", &parsed));
    EXPECT_EQ(parsed, ViewFollow::pan);
    EXPECT_FALSE(parse_view_follow("Patch", &parsed));
}

// A survey that shows a patch for suns in the southern half (scene phi 90..270 through 180,
// i.e. a window in the wall z = +2) between 5 and 60 degrees high.
LightSurvey southern_survey() {
    LightSurvey s;
    s.n_az = 180;
    s.n_el = 19;
    s.score.assign(static_cast<size_t>(s.n_az) * s.n_el, 0.0f);
    for (int e = 0; e < s.n_el; ++e) {
        const double el = s.el_min_deg + e * s.el_step_deg;
        for (int a = 0; a < s.n_az; ++a) {
            const double az = -180.0 + a * s.az_step_deg;
            if (el >= 5.0 && el <= 60.0 && std::fabs(az) >= 100.0) s.score[static_cast<size_t>(e) * s.n_az + a] = 0.05f;
        }
    }
    return s;
}

TEST(KnobRange, FromTheSceneStopsAtTheEnds) {
    SimClock clk;
    ControlSettings s;
    Controller c(s, sun_at(-170.0, 20.0), clk.ns());
    c.set_light_survey(southern_survey());
    const KnobRange r = c.knob_range();
    EXPECT_FALSE(r.azimuth_wraps);
    EXPECT_TRUE(r.from_scene);
    EXPECT_NEAR(r.azimuth_lo_deg, 100.0, 1.01);
    EXPECT_NEAR(wrap_deg_180(r.azimuth_lo_deg + r.azimuth_span_deg), -100.0, 1.01);
    // The survey is read bilinearly: the range reaches into the grid cell beyond the last row.
    EXPECT_GE(r.elevation_lo_deg, 0.0);
    EXPECT_LE(r.elevation_lo_deg, 5.0);
    EXPECT_GE(r.elevation_hi_deg, 60.0);
    EXPECT_LE(r.elevation_hi_deg, 65.0);
    // 100 detents of 2 degrees from -170: the sun stops at the arc's end (-100), no dead zone.
    for (int i = 0; i < 100; ++i) step(c, clk, {turn(1, 0)});
    for (int i = 0; i < 60; ++i) step(c, clk);
    EXPECT_NEAR(c.output().light.azimuth_deg, -100.0, 1.01);
    for (int i = 0; i < 120; ++i) step(c, clk, {turn(-1, 0)}); // back through 180 to the other end
    for (int i = 0; i < 60; ++i) step(c, clk);
    EXPECT_NEAR(c.output().light.azimuth_deg, 100.0, 1.01);
}

TEST(KnobRange, ConfiguredRangeAndWrapWin) {
    SimClock clk;
    ControlSettings s;
    s.azimuth_range_given = true; // azimuth_wrap = true named in the file
    Controller c(s, sun_at(-170.0, 20.0), clk.ns());
    c.set_light_survey(southern_survey());
    EXPECT_TRUE(c.knob_range().azimuth_wraps);
    s.azimuth_wrap = false;
    s.azimuth_min_deg = -30.0;
    s.azimuth_max_deg = 30.0;
    s.elevation_range_given = true;
    Controller d(s, sun_at(0.0, 20.0), clk.ns());
    d.set_light_survey(southern_survey());
    EXPECT_FALSE(d.knob_range().from_scene);
    EXPECT_DOUBLE_EQ(d.knob_range().azimuth_lo_deg, -30.0);
    EXPECT_DOUBLE_EQ(d.knob_range().elevation_hi_deg, 85.0);
}

TEST(TimeOfDay, SkipsTheHoursWithoutAPatch) {
    SimClock clk;
    ControlSettings s;
    s.start_axis = KnobAxis::time_of_day;
    s.start_clock_min = 12 * 60;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    c.set_light_survey(southern_survey());
    ASSERT_GT(c.shown_minutes(), 60.0);
    ASSERT_LT(c.shown_minutes(), 1440.0);
    LightSurvey sv = southern_survey();
    for (int i = 0; i < 200; ++i) { // 200 detents of 10 minutes: more than a day
        const ControlOutput& o = step(c, clk, {turn(1, 0)});
        EXPECT_TRUE(sv.shown(o.target_azimuth_deg, o.target_elevation_deg))
            << "clock " << o.clock_min << " az " << o.target_azimuth_deg << " el " << o.target_elevation_deg;
    }
}

TEST(DemoSun, AutoPicksRealOrShowcaseAndTheShowcaseAlwaysShows) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    c.set_light_survey(southern_survey()); // Munich in June through a south window: hours of light
    EXPECT_EQ(c.demo_sun(), DemoSun::real);
    // A north window (phi -80..80): the June sun barely reaches it: showcase.
    LightSurvey north = southern_survey();
    for (int e = 0; e < north.n_el; ++e)
        for (int a = 0; a < north.n_az; ++a) {
            float& v = north.score[static_cast<size_t>(e) * north.n_az + a];
            const double az = -180.0 + a * north.az_step_deg, el = north.el_min_deg + e * north.el_step_deg;
            v = (std::fabs(az) <= 80.0 && el >= 30.0 && el <= 60.0) ? 0.05f : 0.0f;
        }
    Controller d(s, sun_at(0.0, 20.0), clk.ns());
    d.set_light_survey(north);
    EXPECT_EQ(d.demo_sun(), DemoSun::showcase);
    double max_move = 0.0;
    Light prev = d.output().light;
    for (int i = 0; i < 60 * 120; ++i) { // two cycles of the default 60 s
        const ControlOutput& o = step(d, clk);
        ASSERT_EQ(o.mode, ControlMode::demo);
        if (i > 30) {
            EXPECT_TRUE(north.shown(o.light.azimuth_deg, o.light.elevation_deg)) << i;
        }
        max_move = std::max(max_move, test::sun_angle_deg(prev, o.light));
        prev = o.light;
    }
    EXPECT_LT(max_move, 0.5); // degrees per 60 Hz frame: smooth
    s.demo_sun = DemoSun::real;
    Controller e(s, sun_at(0.0, 20.0), clk.ns());
    e.set_light_survey(north);
    EXPECT_EQ(e.demo_sun(), DemoSun::real);
    DemoSun parsed;
    EXPECT_TRUE(parse_demo_sun("showcase", &parsed));
    EXPECT_EQ(parsed, DemoSun::showcase);
    EXPECT_STREQ(demo_sun_name(DemoSun::automatic), "auto");
}

TEST(Survey, BundledRoomShowsThroughTheSouthWindowOnly) {
    Scene scene;
    std::string error;
    ASSERT_TRUE(load_scene(PANOLIGHT_BUNDLED_SCENE, &scene, &error)) << error;
    ViewFrame frame;
    frame.pitch_min_deg = -21.0;
    frame.pitch_max_deg = 21.0;
    const LightSurvey s = survey_scene(scene, frame, 55.0);
    EXPECT_TRUE(s.shown(-170.0, 20.0));  // the scene's own sun, through the window
    EXPECT_FALSE(s.shown(0.0, 20.0));    // behind the window wall
    EXPECT_FALSE(s.shown(-170.0, -3.0)); // below the horizon
    // Against a direct evaluation of the same geometry.
    Light sun = sun_at(150.0, 30.0);
    EXPECT_NEAR(s.score_at(150.0, 30.0), best_view_fraction(scene, sun, frame, 55.0), 1e-6);
}

} // namespace
} // namespace pl
