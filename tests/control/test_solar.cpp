// test_solar.cpp: solar_position() against values published elsewhere (NREL's SPA report, the
// NOAA spreadsheet, Meeus' worked example) and against solstice/equinox geometry.
#include <gtest/gtest.h>
#include <cmath>
#include "control/solar.h"

namespace pl {
namespace {

// Reda & Andreas, "Solar Position Algorithm for Solar Radiation Applications", NREL/TP-560-34302,
// table A5.1: Golden CO, 2003-10-17 12:30:30 MST (19:30:30 UTC). The SPA is a different, more
// exact algorithm, so this is an independent reference.
constexpr double kGoldenLat = 39.742476, kGoldenLon = -105.1786;

TEST(SolarTime, UnixAndJulianDayOfKnownInstants) {
    EXPECT_DOUBLE_EQ(unix_from_utc(1970, 1, 1, 0, 0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(unix_from_utc(2000, 1, 1, 12, 0, 0.0), 946728000.0);
    EXPECT_DOUBLE_EQ(julian_day_from_unix(946728000.0), 2451545.0); // J2000.0
    EXPECT_DOUBLE_EQ(unix_from_utc(1969, 12, 31, 0, 0, 0.0), -86400.0);
    EXPECT_DOUBLE_EQ(unix_from_utc(2024, 3, 1, 0, 0, 0.0) - unix_from_utc(2024, 2, 28, 0, 0, 0.0),
                     2 * 86400.0); // leap day
    // NREL table A5.1's Julian day.
    EXPECT_NEAR(julian_day_from_unix(unix_from_utc(2003, 10, 17, 19, 30, 30.0)), 2452930.312847, 1e-6);
}

TEST(SolarPosition, NrelSpaReferenceGolden2003) {
    const double t = unix_from_utc(2003, 10, 17, 19, 30, 30.0);
    const SolarPosition geo = solar_position(t, kGoldenLat, kGoldenLon, Refraction::none);
    EXPECT_NEAR(geo.azimuth_deg, 194.34024, 0.1);
    EXPECT_NEAR(geo.elevation_deg, 39.872046, 0.1);  // SPA's e0, without refraction
    EXPECT_NEAR(geo.declination_deg, -9.31434, 0.02);
    EXPECT_NEAR(geo.equation_of_time_min, 14.641503, 0.05);
    const SolarPosition app = solar_position(t, kGoldenLat, kGoldenLon, Refraction::standard);
    EXPECT_NEAR(90.0 - app.elevation_deg, 50.11162, 0.1); // SPA's topocentric zenith with refraction
    EXPECT_NEAR(app.azimuth_deg, 194.34024, 0.1);
    EXPECT_GT(app.refraction_deg, 0.0);
    RecordProperty("azimuth_error_deg", std::to_string(geo.azimuth_deg - 194.34024));
    RecordProperty("elevation_error_deg", std::to_string(geo.elevation_deg - 39.872046));
}

// NOAA_Solar_Calculations_day spreadsheet, its example row: 2010-06-21 00:06 local at UTC-7,
// latitude 40, longitude -105 (the sun far below the horizon, just east of north).
TEST(SolarPosition, NoaaSpreadsheetExampleRow) {
    const double t = unix_from_utc(2010, 6, 21, 7, 6, 0.0);
    const SolarPosition p = solar_position(t, 40.0, -105.0, Refraction::standard);
    EXPECT_NEAR(julian_day_from_unix(t), 2455368.79583333, 1e-7);
    EXPECT_NEAR(p.declination_deg, 23.4383706192869, 1e-4);
    EXPECT_NEAR(p.right_ascension_deg, 89.8094800844214, 1e-4);
    EXPECT_NEAR(p.equation_of_time_min, -1.71536757846953, 1e-3);
    EXPECT_NEAR(p.geometric_elevation_deg, -26.5537621191813, 1e-3);
    EXPECT_NEAR(p.refraction_deg, 0.0115456865919242, 1e-5);
    EXPECT_NEAR(p.elevation_deg, -26.5422164325893, 1e-3);
    EXPECT_NEAR(p.azimuth_deg, 1.09867118388445, 1e-3);
}

// Meeus, Astronomical Algorithms, example 25.a: 1992-10-13 0h (JD 2448908.5).
TEST(SolarPosition, MeeusExample25a) {
    const SolarPosition p = solar_position(unix_from_utc(1992, 10, 13, 0, 0, 0.0), 0.0, 0.0);
    EXPECT_NEAR(p.declination_deg, -7.78507, 0.01);
    EXPECT_NEAR(p.right_ascension_deg, 198.38083, 0.01);
    EXPECT_NEAR(p.equation_of_time_min, 13.71, 0.05); // example 28.b: 13m 42.6s
}

// The instant in [t0, t1] where f crosses zero (f changes sign once), by bisection.
template <class F> double crossing(double t0, double t1, F f) {
    const bool rising = f(t1) > f(t0);
    for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (t0 + t1);
        if ((f(m) > 0.0) == rising) t1 = m; else t0 = m;
    }
    return 0.5 * (t0 + t1);
}

// NREL's SPA web calculator for Golden CO (pvlib's reference fixture): 2015-01-02 sunrise 07:21:55,
// transit 12:04:45, sunset 16:47:43 MST; 2015-08-02 sunrise 05:00:27, transit 12:06:58. NREL's report
// (TP-560-34302) gives 2003-10-17 sunrise 06:12:43 MST. Sunrise and sunset are the sun's centre
// at -0.8333 degrees geometric elevation (radius + refraction), as in NOAA's calculator.
// (SPA's sunsets that fall on the next UT day, 2003-10-17 17:20:19 and 2015-08-02 19:13:58 MST,
// are left out: SPA takes them from the previous UT day's ephemeris and is 60-90 s late there.)
TEST(SolarPosition, SunriseTransitSunsetMatchNrelWithinOneMinute) {
    auto h = [](double t) {
        return solar_position(t, kGoldenLat, kGoldenLon, Refraction::none).geometric_elevation_deg + 0.8333;
    };
    auto ha = [](double t) { return solar_position(t, kGoldenLat, kGoldenLon, Refraction::none).hour_angle_deg; };
    struct Event { int y, m, d, hh, mm, ss; bool transit; };
    const Event events[] = {
        {2015, 1, 2, 14, 21, 55, false}, {2015, 1, 2, 19, 4, 45, true}, {2015, 1, 2, 23, 47, 43, false},
        {2015, 8, 2, 12, 0, 27, false},  {2015, 8, 2, 19, 6, 58, true}, {2003, 10, 17, 13, 12, 43, false},
    };
    for (const Event& e : events) {
        const double published = unix_from_utc(e.y, e.m, e.d, e.hh, e.mm, e.ss);
        const double found = e.transit ? crossing(published - 3600.0, published + 3600.0, ha)
                                       : crossing(published - 3600.0, published + 3600.0, h);
        EXPECT_NEAR(found, published, 60.0) << e.y << "-" << e.m << "-" << e.d << " " << e.hh << ":" << e.mm;
    }
}

// At a solstice or equinox instant the declination is +-obliquity or 0; the day's highest sun
// stands at 90 - |lat - decl| (geometric).
TEST(SolarPosition, SolsticeAndEquinoxGeometry) {
    EXPECT_NEAR(solar_position(unix_from_utc(2024, 3, 20, 3, 6, 0.0), 0, 0).declination_deg, 0.0, 0.01);
    EXPECT_NEAR(solar_position(unix_from_utc(2024, 6, 20, 20, 51, 0.0), 0, 0).declination_deg, 23.438, 0.01);
    EXPECT_NEAR(solar_position(unix_from_utc(2024, 12, 21, 9, 20, 0.0), 0, 0).declination_deg, -23.438, 0.01);
    struct Case { int y, m, d; double lat, lon, expect; };
    const Case cases[] = {
        {2024, 6, 20, 40.0, -105.0, 90.0 - 40.0 + 23.44},
        {2024, 12, 21, 40.0, -105.0, 90.0 - 40.0 - 23.44},
        {2024, 12, 21, -33.87, 151.21, 90.0 - 33.87 + 23.44},
        {2024, 3, 20, 48.14, 133.5, 90.0 - 48.14}, // noon there is the equinox instant
    };
    for (const Case& c : cases) {
        double best = -90.0;
        const double day = unix_from_utc(c.y, c.m, c.d, 0, 0, 0.0) - c.lon / 15.0 * 3600.0; // local midnight
        for (int s = 0; s < 86400; s += 30) // one-day sweep, 30 s steps
            best = std::fmax(best, solar_position(day + s, c.lat, c.lon, Refraction::none).geometric_elevation_deg);
        EXPECT_NEAR(best, c.expect, 0.1) << c.y << "-" << c.m << "-" << c.d << " lat " << c.lat;
    }
}

TEST(SolarPosition, AzimuthQuadrantsAtTheEquinox) {
    // Northern mid-latitude, equinox: the sun rises due east, is due south at solar noon, sets west.
    const double noon = unix_from_utc(2024, 3, 20, 12, 7, 30.0); // equation of time -7.5 min
    const SolarPosition am = solar_position(noon - 4 * 3600.0, 45.0, 0.0);
    const SolarPosition pm = solar_position(noon + 4 * 3600.0, 45.0, 0.0);
    const SolarPosition mid = solar_position(noon, 45.0, 0.0);
    EXPECT_GT(am.azimuth_deg, 90.0);
    EXPECT_LT(am.azimuth_deg, 180.0);
    EXPECT_GT(pm.azimuth_deg, 180.0);
    EXPECT_LT(pm.azimuth_deg, 270.0);
    EXPECT_NEAR(mid.azimuth_deg, 180.0, 0.5);
    EXPECT_NEAR(am.azimuth_deg + pm.azimuth_deg, 360.0, 0.5); // symmetric about the meridian
}

TEST(SolarPosition, RefractionModelIsNoaas) {
    EXPECT_DOUBLE_EQ(solar_refraction_deg(89.0), 0.0);
    EXPECT_NEAR(solar_refraction_deg(0.0), 1735.0 / 3600.0, 1e-12); // ~0.48 deg at the horizon
    EXPECT_NEAR(solar_refraction_deg(45.0), (58.1 - 0.07 + 0.000086) / 3600.0, 1e-9);
    EXPECT_LT(solar_refraction_deg(-5.0), 0.1);
}

TEST(SolarAzimuth, CompassToSceneShiftsByNorth) {
    EXPECT_DOUBLE_EQ(compass_to_scene_azimuth(0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(compass_to_scene_azimuth(180.0, 0.0), -180.0); // wrapped to [-180, 180)
    EXPECT_DOUBLE_EQ(compass_to_scene_azimuth(0.0, 90.0), 90.0);    // north lies at phi = 90
    EXPECT_DOUBLE_EQ(compass_to_scene_azimuth(270.0, 90.0), 0.0);   // so west is straight ahead
    EXPECT_DOUBLE_EQ(compass_to_scene_azimuth(90.0, -45.0), 45.0);
    for (double north = -360.0; north <= 360.0; north += 37.5)
        for (double c = 0.0; c < 360.0; c += 13.0)
            EXPECT_NEAR(scene_to_compass_azimuth(compass_to_scene_azimuth(c, north), north), c, 1e-9);
}

TEST(SolarAzimuth, WrapHelpers) {
    EXPECT_DOUBLE_EQ(wrap_deg_180(180.0), -180.0);
    EXPECT_DOUBLE_EQ(wrap_deg_180(-190.0), 170.0);
    EXPECT_DOUBLE_EQ(wrap_deg_360(-1e-20), 0.0);
    EXPECT_DOUBLE_EQ(wrap_deg_360(725.0), 5.0);
}

} // namespace
} // namespace pl
