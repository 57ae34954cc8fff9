// light.cpp: sun_direction (light.h).
#include "base/light.h"
#include <cmath>
#include "base/units.h"

namespace pl {

glm::dvec3 sun_direction(double azimuth_deg, double elevation_deg) {
    // Written as deg * pi / 180 (not deg * kDegToRad): the truth masks and goldens were made
    // with this rounding.
    const double az = azimuth_deg * kPi / 180.0;
    const double el = elevation_deg * kPi / 180.0;
    const bool pole = std::fabs(elevation_deg) == 90.0;
    const double ce = pole ? 0.0 : std::cos(el);
    const double se = pole ? std::copysign(1.0, elevation_deg) : std::sin(el);
    return {ce * std::sin(az), se, -ce * std::cos(az)};
}

} // namespace pl
