// solar.h: where the sun stands for a place and a UTC instant, with NOAA's solar position
// equations (the "General Solar Position" series of the NOAA Solar Calculator spreadsheet,
// after Meeus). Good to about 0.01 degree for 1901..2099; see docs/control.md for the checks.
#pragma once
#include <cstdint>

namespace pl {

struct SolarPosition {
    double azimuth_deg = 0.0;              // compass bearing of the sun: 0 = north, 90 = east, [0, 360)
    double elevation_deg = 0.0;            // above the horizon; apparent if refraction was asked for
    double geometric_elevation_deg = 0.0;  // without atmospheric refraction
    double refraction_deg = 0.0;           // what refraction added (0 when not asked for)
    double declination_deg = 0.0;
    double right_ascension_deg = 0.0;      // [0, 360)
    double equation_of_time_min = 0.0;     // apparent minus mean solar time, minutes
    double hour_angle_deg = 0.0;           // negative before local solar noon, (-180, 180]
};

enum class Refraction { none, standard }; // standard: NOAA's piecewise model for ~1010 hPa, 10 C

// Seconds since 1970-01-01 00:00 UTC for a proleptic Gregorian UTC date and time.
// Leap seconds are ignored (as unix time does); `second` may carry a fraction.
double unix_from_utc(int year, int month, int day, int hour, int minute, double second);
// Julian day (UT) of a unix instant: 2440587.5 at the unix epoch.
double julian_day_from_unix(double unix_s);

// The sun seen from (latitude, longitude) at `unix_s`. Latitude north positive, longitude east
// positive, both in degrees. UT1 - UTC and TT - UT are neglected (under 0.001 degree here).
SolarPosition solar_position(double unix_s, double latitude_deg, double longitude_deg,
                             Refraction refraction = Refraction::standard);

// NOAA's refraction correction (degrees to add) for a geometric elevation in degrees.
double solar_refraction_deg(double geometric_elevation_deg);

// Compass azimuth (clockwise from true north) to the scene's azimuth phi (projection.h) and
// back. `north_azimuth_deg` is the room-frame phi that points at true north. Both angles grow
// clockwise seen from above, so the map is a shift; results are wrapped to [-180, 180) for the
// scene and [0, 360) for the compass.
double compass_to_scene_azimuth(double compass_deg, double north_azimuth_deg);
double scene_to_compass_azimuth(double scene_deg, double north_azimuth_deg);

// Angle helpers shared with the controller.
double wrap_deg_180(double deg); // to [-180, 180)
double wrap_deg_360(double deg); // to [0, 360)

} // namespace pl
