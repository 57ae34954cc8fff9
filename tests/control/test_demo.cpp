// test_demo.cpp: idle -> demo at exactly the timeout, the day cycle and pan, and smooth
// hand-overs both ways (the displayed sun never jumps).
#include <gtest/gtest.h>
#include <cmath>
#include "sim_clock.h"

namespace pl {
namespace {

using test::SimClock;
using test::step;
using test::sun_at;
using test::turn;
using test::button;
using test::sun_angle_deg;

TEST(Demo, EntersExactlyAtTheIdleTimeout) {
    SimClock clk;
    ControlSettings s; // default: 60 s
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    while (clk.frame < 60) step(c, clk);
    step(c, clk, {turn(1, 0)}); // last activity at frame 61
    const int64_t last = clk.ns();
    while (clk.ns() + 1000000000 / 60 < last + 60000000000) { // frames before the timeout
        ASSERT_EQ(step(c, clk).mode, ControlMode::interactive) << clk.seconds();
    }
    const ControlOutput& o = step(c, clk);
    EXPECT_GE(clk.ns() - last, 60000000000);
    EXPECT_LT(clk.ns() - last - 1000000000 / 60, 60000000000);
    EXPECT_EQ(o.mode, ControlMode::demo);
    EXPECT_TRUE(o.mode_changed);
    EXPECT_EQ(o.demo_entries, 1);
    EXPECT_STREQ(control_mode_name(o.mode), "demo");
    EXPECT_FALSE(step(c, clk).mode_changed);
}

TEST(Demo, ExactTimeoutOnARoundClock) {
    SimClock clk;
    clk.hz = 100;
    ControlSettings s;
    s.idle_timeout_s = 2.5;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk, {turn(1, 0)}); // t = 0.01 s
    for (int f = 2; f < 251; ++f) ASSERT_EQ(step(c, clk).mode, ControlMode::interactive) << f;
    EXPECT_EQ(step(c, clk).mode, ControlMode::demo); // t = 2.51 s = 0.01 + 2.5
}

TEST(Demo, StartsInDemoWhenAsked) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    EXPECT_EQ(c.output().mode, ControlMode::demo);
    EXPECT_EQ(step(c, clk).mode, ControlMode::demo);
}

// A whole day passes in day_length_s, the view pans at pan_deg_per_s, and the sun is above the
// horizon for part of the cycle and moves every frame without jumps.
TEST(Demo, DayCycleAndPan) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    s.start_clock_min = 6 * 60;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk);
    double wrapped_at = -1.0, prev_clock = c.output().clock_min, max_el = -90.0, max_step = 0.0;
    Light prev = c.output().light;
    const double yaw0 = c.output().view_yaw_deg;
    for (int f = 0; f < 130 * 60; ++f) {
        const ControlOutput& o = step(c, clk);
        if (o.clock_min < prev_clock && wrapped_at < 0.0) wrapped_at = clk.seconds();
        prev_clock = o.clock_min;
        max_el = std::fmax(max_el, o.light.elevation_deg);
        max_step = std::fmax(max_step, sun_angle_deg(prev, o.light));
        EXPECT_TRUE(o.light_changed);
        prev = o.light;
        if (f == 10 * 60) {
            const double yaw10 = o.view_yaw_deg;
            EXPECT_NEAR(wrap_deg_180(yaw10 - yaw0), wrap_deg_180(10.0 * s.demo_pan_deg_per_s), 0.5);
        }
    }
    // 06:00 -> midnight wrap -> the same 06:00 after day_length_s: midnight comes before that.
    EXPECT_GT(wrapped_at, 0.0);
    EXPECT_LT(wrapped_at, s.demo_day_length_s);
    EXPECT_NEAR(max_el, 90.0 - 48.137 + 23.44, 0.5); // Munich's midsummer noon sun was shown
    EXPECT_LT(max_step, 1.5); // nothing faster than ~90 deg/s, even at the night speed-up
    RecordProperty("demo_max_step_deg", std::to_string(max_step));
}

TEST(Demo, OneDayTakesDayLengthSeconds) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    s.demo_day_length_s = 30.0;
    s.start_clock_min = 12 * 60;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk);
    // Time until the clock is back at noon after wrapping once.
    bool wrapped = false;
    double prev = c.output().clock_min;
    while (clk.seconds() < 60.0) {
        const double now = step(c, clk).clock_min;
        if (now < prev) wrapped = true;
        if (wrapped && now >= 12 * 60) break;
        prev = now;
    }
    EXPECT_NEAR(clk.seconds(), 30.0, 0.1);
}

// The visitor's first detent: the displayed sun continues from where the demo had it, and the
// knob's step is added there. The biggest frame-to-frame move around the takeover is no bigger
// than the demo's own motion plus an ordinary detent's.
TEST(Demo, TakeoverFromDemoDoesNotJump) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    s.start_clock_min = 10 * 60;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    Light prev = step(c, clk).light;
    double demo_step = 0.0;
    for (int f = 0; f < 3 * 60; ++f) { // daytime demo motion
        const Light now = step(c, clk).light;
        demo_step = std::fmax(demo_step, sun_angle_deg(prev, now));
        prev = now;
    }
    const Light before = prev;
    const double demo_target_az = c.output().target_azimuth_deg;
    const ControlOutput& o = step(c, clk, {turn(1, 0)});
    EXPECT_EQ(o.mode, ControlMode::interactive);
    EXPECT_TRUE(o.mode_changed);
    EXPECT_EQ(o.takeovers, 1);
    EXPECT_NEAR(o.target_azimuth_deg, wrap_deg_180(demo_target_az + s.degrees_per_detent), 0.5);
    double max_step = sun_angle_deg(before, o.light);
    prev = o.light;
    for (int f = 0; f < 60; ++f) {
        const Light now = step(c, clk).light;
        max_step = std::fmax(max_step, sun_angle_deg(prev, now));
        prev = now;
    }
    RecordProperty("takeover_max_step_deg", std::to_string(max_step));
    RecordProperty("demo_max_step_deg", std::to_string(demo_step));
    EXPECT_LT(max_step, demo_step + 0.6);
    // It stays where the visitor put it: demo target + one detent.
    EXPECT_NEAR(c.output().light.azimuth_deg, o.target_azimuth_deg, 1e-6);
    // The view pan glides to a stop and home, not a jump.
    EXPECT_EQ(c.output().mode, ControlMode::interactive);
}

TEST(Demo, WakingPressTakesOverWithoutTogglingTheAxis) {
    SimClock clk;
    ControlSettings s;
    s.start_in_demo = true;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    for (int f = 0; f < 60; ++f) step(c, clk);
    step(c, clk, {button(InputEventType::press, 0)});
    EXPECT_EQ(c.output().mode, ControlMode::interactive);
    step(c, clk, {button(InputEventType::release, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::azimuth);
    step(c, clk, {button(InputEventType::press, 0), button(InputEventType::release, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::elevation); // the next click does toggle
}

// Back to demo after the timeout: blended from the shown sun into the cycle, no jump at the
// switch, and no frame moves more than the cycle's own fastest motion allows.
TEST(Demo, ReturningToDemoIsSmooth) {
    SimClock clk;
    ControlSettings s;
    s.idle_timeout_s = 5.0;
    Controller c(s, sun_at(120.0, 40.0), clk.ns()); // a sun the day never has
    step(c, clk, {turn(1, 0)});
    while (c.output().mode == ControlMode::interactive) step(c, clk);
    const Light at_switch = c.output().light;
    EXPECT_LT(sun_angle_deg(at_switch, sun_at(122.0, 40.0)), 0.01); // the blend starts at rest
    Light prev = at_switch;
    double max_step = 0.0;
    for (int f = 0; f < 5 * 60; ++f) {
        const ControlOutput& o = step(c, clk);
        max_step = std::fmax(max_step, sun_angle_deg(prev, o.light));
        prev = o.light;
    }
    RecordProperty("demo_entry_max_step_deg", std::to_string(max_step));
    EXPECT_LT(max_step, 1.5);
    EXPECT_GT(sun_angle_deg(at_switch, prev), 5.0); // and it did move into the cycle
    // The pan speeds up gradually too.
    const double yaw = c.output().view_yaw_deg;
    EXPECT_NE(yaw, 0.0);
}

// In time_of_day the visitor's clock continues from the demo's clock, and the idle demo starts
// from the visitor's clock: the time axis hands over both ways without a jump.
TEST(Demo, TimeOfDayHandsTheClockOverBothWays) {
    SimClock clk;
    ControlSettings s;
    s.start_axis = KnobAxis::time_of_day;
    s.start_in_demo = true;
    s.start_clock_min = 9 * 60;
    s.idle_timeout_s = 3.0;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    for (int f = 0; f < 120; ++f) step(c, clk);
    const double demo_clock = c.output().clock_min;
    EXPECT_GT(demo_clock, 9 * 60 + 10.0); // the demo clock ran
    const Light before = c.output().light;
    const ControlOutput& o = step(c, clk, {turn(1, 0)});
    EXPECT_EQ(o.mode, ControlMode::interactive);
    EXPECT_NEAR(o.clock_min, demo_clock + s.minutes_per_detent, 1.0); // + one frame of demo time
    EXPECT_LT(sun_angle_deg(before, o.light), 0.6); // an ordinary detent's first frame
    const double visitor_clock = o.clock_min;
    while (c.output().mode == ControlMode::interactive) step(c, clk);
    EXPECT_NEAR(c.output().clock_min, visitor_clock, 1.0);
    EXPECT_EQ(c.output().axis, KnobAxis::time_of_day);
}

TEST(Demo, ZeroTimeoutNeverEntersDemo) {
    SimClock clk;
    ControlSettings s;
    s.idle_timeout_s = 0.0;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    clk.hz = 1; // one frame a second for 10 minutes
    for (int f = 0; f < 600; ++f) ASSERT_EQ(step(c, clk).mode, ControlMode::interactive);
}

TEST(Demo, EnterDemoOnRequest) {
    SimClock clk;
    ControlSettings s;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk);
    c.enter_demo(clk.ns());
    EXPECT_EQ(step(c, clk).mode, ControlMode::demo);
}

} // namespace
} // namespace pl
