// test_controller.cpp: knob -> sun on a fixed 60 Hz clock: easing bounds and lag, limits,
// axis switching, time of day across sunrise and sunset, counters, light_changed.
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

ControlSettings quiet_settings() {
    ControlSettings s;
    s.idle_timeout_s = 0.0; // no demo unless a test asks for it
    return s;
}

TEST(Controller, StartsAtTheSceneLightWithoutEasing) {
    SimClock clk;
    Controller c(quiet_settings(), sun_at(30.0, 20.0), clk.ns());
    const ControlOutput& o = step(c, clk);
    EXPECT_DOUBLE_EQ(o.light.azimuth_deg, 30.0);
    EXPECT_DOUBLE_EQ(o.light.elevation_deg, 20.0);
    EXPECT_TRUE(o.light_changed); // the first frame always draws
    EXPECT_EQ(o.mode, ControlMode::interactive);
    EXPECT_STREQ(control_mode_name(o.mode), "interactive");
    EXPECT_FALSE(step(c, clk).light_changed); // still: nothing to recompute
}

TEST(Controller, OneDetentEasesWithin5PercentBy150msWithoutOvershoot) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk);
    double prev = step(c, clk, {turn(1, 0)}).light.azimuth_deg;
    EXPECT_GT(prev, 0.0); // moves in the same frame
    const int64_t start = clk.ns();
    double at150 = 0.0;
    while (clk.ns() - start < 150000000) {
        const ControlOutput& o = step(c, clk);
        EXPECT_GE(o.light.azimuth_deg, prev);                    // monotonic
        EXPECT_LE(o.light.azimuth_deg, s.degrees_per_detent);    // no overshoot
        EXPECT_LE(o.light.azimuth_deg - prev, 0.6);              // no jump: < 0.6 deg a frame
        prev = at150 = o.light.azimuth_deg;
    }
    EXPECT_GE(at150, 0.95 * s.degrees_per_detent);
    for (int i = 0; i < 60; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, s.degrees_per_detent); // settles exactly
    EXPECT_FALSE(c.output().light_changed);
}

// A steady hand at 10 detents a second (a brisk turn): the displayed sun trails the knob by a
// constant time; it must stay under 150 ms, and catch up within 150 ms once the hand stops.
TEST(Controller, LagAtANormalTurningSpeedIsUnder150ms) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    Controller c(s, sun_at(-90.0, 20.0), clk.ns());
    std::vector<double> target_by_frame, shown_by_frame;
    for (int f = 0; f < 120; ++f) { // 2 s of turning: one detent every 6 frames
        const ControlOutput& o = step(c, clk, f % 6 == 0 ? std::vector<InputEvent>{turn(1, 0)} : std::vector<InputEvent>{});
        target_by_frame.push_back(o.target_azimuth_deg);
        shown_by_frame.push_back(o.light.azimuth_deg);
    }
    // Lag: the delay d that best explains shown(t) ~ target(t - d) over the last second.
    int best_d = 0;
    double best_err = 1e9;
    for (int d = 0; d < 30; ++d) {
        double err = 0.0;
        for (size_t f = 60; f < target_by_frame.size(); ++f) err += std::fabs(shown_by_frame[f] - target_by_frame[f - d]);
        if (err < best_err) { best_err = err; best_d = d; }
    }
    const double lag_ms = best_d * 1000.0 / 60.0;
    RecordProperty("lag_ms", std::to_string(lag_ms));
    EXPECT_LT(lag_ms, 150.0);
    // The gap never exceeds what 150 ms of turning covers (1.5 detents).
    for (size_t f = 60; f < target_by_frame.size(); ++f)
        EXPECT_LT(target_by_frame[f] - shown_by_frame[f], 1.5 * s.degrees_per_detent);
    // Stop: within 5% of a detent of the final place after 150 ms (9 frames).
    for (int f = 0; f < 9; ++f) step(c, clk);
    EXPECT_NEAR(c.output().light.azimuth_deg, c.output().target_azimuth_deg, 0.05 * s.degrees_per_detent);
}

TEST(Controller, ElevationClampsToItsLimits) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    s.start_axis = KnobAxis::elevation;
    Controller c(s, sun_at(0.0, 80.0), clk.ns());
    for (int i = 0; i < 20; ++i) {
        const ControlOutput& o = step(c, clk, {turn(3, 0)});
        EXPECT_LE(o.light.elevation_deg, 85.0);
        EXPECT_LE(o.target_elevation_deg, 85.0);
    }
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.elevation_deg, 85.0);
    for (int i = 0; i < 100; ++i) EXPECT_GE(step(c, clk, {turn(-2, 0)}).light.elevation_deg, -5.0);
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.elevation_deg, -5.0);
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, 0.0); // the other axis is untouched
    EXPECT_EQ(c.output().detents, 20 * 3 - 100 * 2);
}

TEST(Controller, AzimuthClampModeStopsAtItsLimits) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    s.azimuth_wrap = false;
    s.azimuth_min_deg = -30.0;
    s.azimuth_max_deg = 40.0;
    Controller c(s, sun_at(100.0, 20.0), clk.ns()); // starts clamped
    EXPECT_DOUBLE_EQ(step(c, clk).light.azimuth_deg, 40.0);
    for (int i = 0; i < 50; ++i) EXPECT_GE(step(c, clk, {turn(-1, 0)}).light.azimuth_deg, -30.0);
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, -30.0);
}

TEST(Controller, AzimuthWrapEasesTheShortWayAcross180) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    Controller c(s, sun_at(179.0, 20.0), clk.ns());
    step(c, clk);
    Light prev = step(c, clk, {turn(1, 0)}).light; // target 181 -> -179
    EXPECT_DOUBLE_EQ(c.output().target_azimuth_deg, -179.0);
    for (int i = 0; i < 30; ++i) {
        const Light now = step(c, clk).light;
        EXPECT_LT(test::sun_angle_deg(prev, now), 0.6); // never the long way round
        EXPECT_GE(now.azimuth_deg, -180.0);
        EXPECT_LT(now.azimuth_deg, 180.0);
        prev = now;
    }
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, -179.0);
}

TEST(Controller, ClickTogglesAxisAndLongPressEntersTimeOfDay) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    EXPECT_EQ(step(c, clk).axis, KnobAxis::azimuth);
    step(c, clk, {button(InputEventType::press, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::azimuth); // acts on release (a long press may follow)
    EXPECT_EQ(step(c, clk, {button(InputEventType::release, 0)}).axis, KnobAxis::elevation);
    step(c, clk, {turn(5, 0)});
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.elevation_deg, 30.0);
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, 0.0);
    step(c, clk, {button(InputEventType::press, 0), button(InputEventType::release, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::azimuth);
    step(c, clk, {turn(-5, 0)});
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, -10.0);
    EXPECT_DOUBLE_EQ(c.output().light.elevation_deg, 30.0);
    EXPECT_EQ(c.output().presses, 2);

    // Long press: to time_of_day; its release does not toggle. Another long press goes back.
    step(c, clk, {button(InputEventType::press, 0)});
    step(c, clk, {button(InputEventType::long_press, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::time_of_day);
    EXPECT_EQ(step(c, clk, {button(InputEventType::release, 0)}).axis, KnobAxis::time_of_day);
    EXPECT_EQ(step(c, clk, {button(InputEventType::press, 0), button(InputEventType::release, 0)}).axis,
              KnobAxis::time_of_day); // a click does nothing in time_of_day
    step(c, clk, {button(InputEventType::press, 0), button(InputEventType::long_press, 0),
                  button(InputEventType::release, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::azimuth); // back to the axis it came from
    EXPECT_EQ(c.output().long_presses, 2);
}

TEST(Controller, LongPressIntoTimeOfDayPicksTheClockNearestTheShownSun) {
    SimClock clk;
    ControlSettings s = quiet_settings();
    s.north_azimuth_deg = 0.0;
    // Munich, midsummer: the sun passes about az 180 (scene -180), el 65 at solar noon (~13:14 CEST,
    // 12:14 at UTC+1).
    Controller c(s, sun_at(-180.0, 65.0), clk.ns());
    step(c, clk);
    step(c, clk, {button(InputEventType::press, 0), button(InputEventType::long_press, 0)});
    EXPECT_EQ(c.output().axis, KnobAxis::time_of_day);
    EXPECT_NEAR(c.output().clock_min, 12 * 60 + 14, 8.0);
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_LT(test::sun_angle_deg(c.output().light, sun_at(-180.0, 65.0)), 1.0);
}

// Golden CO, 2015-01-02 (NREL's SPA calculator: sunrise 07:21:55, sunset 16:47:43 MST). The knob
// scrubs a minute per detent; the displayed sun's centre (apparent elevation, refraction on)
// crosses 0 within 2 minutes of the published times, which count the upper limb and so come
// about 1.6 minutes earlier at sunrise (later at sunset).
TEST(Controller, TimeOfDayCrossesTheHorizonAtThePublishedSunriseAndSunset) {
    ControlSettings s = quiet_settings();
    s.start_axis = KnobAxis::time_of_day;
    s.minutes_per_detent = 1.0;
    s.latitude_deg = 39.742476;
    s.longitude_deg = -105.1786;
    s.utc_offset_hours = -7.0;
    s.year = 2015; s.month = 1; s.day = 2;
    auto find_crossing = [&](double from_min, double to_min) {
        s.start_clock_min = from_min;
        SimClock clk;
        Controller c(s, Light{}, clk.ns());
        step(c, clk);
        double prev_el = c.output().light.elevation_deg, prev_clock = c.output().clock_min;
        while (c.output().clock_min < to_min) {
            step(c, clk, {turn(1, 0)});
            for (int i = 0; i < 20; ++i) step(c, clk); // let the display settle on this minute
            const double el = c.output().light.elevation_deg;
            if ((prev_el < 0.0) != (el < 0.0))
                return prev_clock + (c.output().clock_min - prev_clock) * (0.0 - prev_el) / (el - prev_el);
            prev_el = el;
            prev_clock = c.output().clock_min;
        }
        return -1.0;
    };
    const double published_rise = 7 * 60 + 21 + 55 / 60.0, published_set = 16 * 60 + 47 + 43 / 60.0;
    const double rise = find_crossing(6 * 60 + 40, 8 * 60);
    const double set = find_crossing(16 * 60, 17 * 60 + 30);
    EXPECT_NEAR(rise, published_rise, 2.0);
    EXPECT_NEAR(set, published_set, 2.0);
    EXPECT_GT(rise, published_rise); // the centre rises after the upper limb
    EXPECT_LT(set, published_set);
    RecordProperty("sunrise_offset_min", std::to_string(rise - published_rise));
    RecordProperty("sunset_offset_min", std::to_string(set - published_set));
}

TEST(Controller, TimeOfDayFollowsTheSunAndNorthAzimuth) {
    ControlSettings s = quiet_settings();
    s.start_axis = KnobAxis::time_of_day;
    s.north_azimuth_deg = 90.0; // north lies at scene phi 90
    s.latitude_deg = 39.742476;
    s.longitude_deg = -105.1786;
    s.utc_offset_hours = -7.0;
    s.year = 2003; s.month = 10; s.day = 17;
    s.start_clock_min = 12 * 60 + 30 + 30.0 / 60.0; // NREL's instant
    SimClock clk;
    Controller c(s, Light{}, clk.ns());
    const ControlOutput& o = step(c, clk);
    EXPECT_NEAR(o.light.azimuth_deg, wrap_deg_180(194.34024 + 90.0), 0.1);
    EXPECT_NEAR(o.light.elevation_deg, 90.0 - 50.11162, 0.1);
}

TEST(Controller, CountsDeviceEventsWithoutCallingThemActivity) {
    SimClock clk;
    ControlSettings s;
    s.idle_timeout_s = 1.0;
    Controller c(s, sun_at(0.0, 20.0), clk.ns());
    step(c, clk, {button(InputEventType::lost, 0)});
    EXPECT_FALSE(c.output().device_present);
    EXPECT_EQ(c.output().events, 1);
    EXPECT_EQ(c.output().oldest_event_t_ns, clk.ns());
    for (int i = 0; i < 30; ++i) step(c, clk);
    step(c, clk, {button(InputEventType::connected, 0)});
    EXPECT_TRUE(c.output().device_present);
    EXPECT_EQ(c.output().device_lost, 1);
    EXPECT_EQ(c.output().device_connected, 1);
    for (int i = 0; i < 30; ++i) step(c, clk);
    EXPECT_EQ(c.output().mode, ControlMode::demo); // plugging is not a visitor
    EXPECT_EQ(c.output().events, 0);
}

TEST(Controller, BadSettingsAreRejectedByName) {
    ControlSettings s;
    std::string why;
    EXPECT_TRUE(validate_control_settings(s, &why));
    s.elevation_min_deg = 50.0;
    s.elevation_max_deg = 40.0;
    EXPECT_FALSE(validate_control_settings(s, &why));
    EXPECT_NE(why.find("elevation"), std::string::npos);
    s = ControlSettings{};
    s.degrees_per_detent = std::nan("");
    EXPECT_FALSE(validate_control_settings(s, &why));
    EXPECT_NE(why.find("degrees_per_detent"), std::string::npos);
    s = ControlSettings{};
    s.month = 2; s.day = 30;
    EXPECT_FALSE(validate_control_settings(s, &why));
    KnobAxis a = KnobAxis::azimuth;
    EXPECT_TRUE(parse_knob_axis("time_of_day", &a));
    EXPECT_EQ(a, KnobAxis::time_of_day);
    EXPECT_FALSE(parse_knob_axis("sideways", &a));
}

TEST(Controller, TimeGoingBackwardsIsZeroTime) {
    Controller c(quiet_settings(), sun_at(0.0, 20.0), 1000000000);
    c.update({}, 1000000000);
    const InputEvent e = turn(1, 0);
    c.update(std::span<const InputEvent>(&e, 1), 500000000); // clock jumped back
    EXPECT_DOUBLE_EQ(c.output().light.azimuth_deg, 0.0);      // no time passed: not moved yet
    c.update({}, 1100000000);
    EXPECT_GT(c.output().light.azimuth_deg, 0.0);
}

} // namespace
} // namespace pl
