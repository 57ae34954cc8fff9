// solar.cpp: NOAA's solar position equations, step by step in the spreadsheet's order
// (Julian century, mean longitude and anomaly, equation of centre, apparent longitude,
// obliquity, declination, equation of time, hour angle, zenith, refraction, azimuth).
#include "control/solar.h"
#include "base/units.h"

#include <cmath>

namespace pl {
namespace {

double rad(double deg) { return deg * (kPi / 180.0); }
double deg(double r) { return r * (180.0 / kPi); }

// Days since 1970-01-01 of a proleptic Gregorian date (era arithmetic, valid for all years).
int64_t days_from_civil(int64_t y, int64_t m, int64_t d) {
    y -= m <= 2 ? 1 : 0;
    const int64_t era = (y >= 0 ? y : y - 399) / 400;
    const int64_t yoe = y - era * 400;                                 // [0, 399]
    const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1; // [0, 365]
    const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;         // [0, 146096]
    return era * 146097 + doe - 719468;
}

} // namespace

double wrap_deg_360(double d) {
    double w = std::fmod(d, 360.0);
    if (w < 0.0) w += 360.0;
    if (w >= 360.0) w -= 360.0; // fmod of a tiny negative can round up to 360
    return w;
}

double wrap_deg_180(double d) { return wrap_deg_360(d + 180.0) - 180.0; }

double unix_from_utc(int year, int month, int day, int hour, int minute, double second) {
    const double days = static_cast<double>(days_from_civil(year, month, day));
    return days * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
}

double julian_day_from_unix(double unix_s) { return unix_s / 86400.0 + 2440587.5; }

double solar_refraction_deg(double e) {
    // NOAA's piecewise fit (arc seconds): Saemundsson-like above 5 degrees, a polynomial near
    // the horizon, and a 1/tan tail below it. Nothing above 85 degrees.
    double arcsec = 0.0;
    if (e > 85.0) {
        arcsec = 0.0;
    } else if (e > 5.0) {
        const double t = std::tan(rad(e));
        arcsec = 58.1 / t - 0.07 / (t * t * t) + 0.000086 / std::pow(t, 5.0);
    } else if (e > -0.575) {
        arcsec = 1735.0 + e * (-518.2 + e * (103.4 + e * (-12.79 + e * 0.711)));
    } else {
        arcsec = -20.772 / std::tan(rad(e));
    }
    return arcsec / 3600.0;
}

SolarPosition solar_position(double unix_s, double latitude_deg, double longitude_deg,
                             Refraction refraction) {
    const double jd = julian_day_from_unix(unix_s);
    const double jc = (jd - 2451545.0) / 36525.0; // Julian centuries since J2000.0

    const double mean_long = wrap_deg_360(280.46646 + jc * (36000.76983 + jc * 0.0003032));
    const double mean_anom = 357.52911 + jc * (35999.05029 - 0.0001537 * jc);
    const double ecc = 0.016708634 - jc * (0.000042037 + 0.0000001267 * jc);
    const double m = rad(mean_anom);
    const double centre = std::sin(m) * (1.914602 - jc * (0.004817 + 0.000014 * jc)) +
                          std::sin(2.0 * m) * (0.019993 - 0.000101 * jc) +
                          std::sin(3.0 * m) * 0.000289;
    const double true_long = mean_long + centre;
    const double omega = rad(125.04 - 1934.136 * jc); // Moon's ascending node: nutation terms
    const double app_long = true_long - 0.00569 - 0.00478 * std::sin(omega);
    const double obliq_mean =
        23.0 + (26.0 + (21.448 - jc * (46.815 + jc * (0.00059 - jc * 0.001813))) / 60.0) / 60.0;
    const double obliq = obliq_mean + 0.00256 * std::cos(omega);

    const double lambda = rad(app_long), eps = rad(obliq);
    SolarPosition p;
    p.right_ascension_deg =
        wrap_deg_360(deg(std::atan2(std::cos(eps) * std::sin(lambda), std::cos(lambda))));
    const double decl = std::asin(std::sin(eps) * std::sin(lambda));
    p.declination_deg = deg(decl);

    const double y = std::tan(eps / 2.0) * std::tan(eps / 2.0);
    const double l0 = rad(mean_long);
    p.equation_of_time_min =
        4.0 * deg(y * std::sin(2.0 * l0) - 2.0 * ecc * std::sin(m) +
                  4.0 * ecc * y * std::sin(m) * std::cos(2.0 * l0) -
                  0.5 * y * y * std::sin(4.0 * l0) - 1.25 * ecc * ecc * std::sin(2.0 * m));

    // True solar time at the place, minutes after local apparent midnight.
    double day_s = std::fmod(unix_s, 86400.0);
    if (day_s < 0.0) day_s += 86400.0;
    double tst = std::fmod(day_s / 60.0 + p.equation_of_time_min + 4.0 * longitude_deg, 1440.0);
    if (tst < 0.0) tst += 1440.0;
    p.hour_angle_deg = tst / 4.0 - 180.0; // [-180, 180)

    const double lat = rad(latitude_deg), ha = rad(p.hour_angle_deg);
    double cos_zen = std::sin(lat) * std::sin(decl) + std::cos(lat) * std::cos(decl) * std::cos(ha);
    cos_zen = std::fmax(-1.0, std::fmin(1.0, cos_zen));
    p.geometric_elevation_deg = 90.0 - deg(std::acos(cos_zen));
    p.refraction_deg =
        refraction == Refraction::standard ? solar_refraction_deg(p.geometric_elevation_deg) : 0.0;
    p.elevation_deg = p.geometric_elevation_deg + p.refraction_deg;

    // Azimuth from the hour angle with atan2 (the spreadsheet's acos form, without its
    // precision loss near the zenith); atan2 measures from south, +180 makes it from north.
    const double az_south = std::atan2(std::sin(ha), std::cos(ha) * std::sin(lat) -
                                                         std::tan(decl) * std::cos(lat));
    p.azimuth_deg = wrap_deg_360(deg(az_south) + 180.0);
    return p;
}

double compass_to_scene_azimuth(double compass_deg, double north_azimuth_deg) {
    return wrap_deg_180(compass_deg + north_azimuth_deg);
}

double scene_to_compass_azimuth(double scene_deg, double north_azimuth_deg) {
    return wrap_deg_360(scene_deg - north_azimuth_deg);
}

} // namespace pl
