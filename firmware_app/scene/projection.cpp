// projection.cpp: direction <-> panorama texture coordinate, for both projections
// (conventions in projection.h). Every caller that maps texels or quad corners uses these.
#include "scene/projection.h"
#include "base/units.h"
#include <cmath>

namespace pl {

double azimuth_of(const glm::dvec3& dir) { return std::atan2(dir.x, -dir.z); }

glm::dvec3 rotate_azimuth(const glm::dvec3& d, double deg) {
    if (deg == 0.0) return d;
    const double a = deg * kPi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    return {d.x * c - d.z * s, d.y, d.z * c + d.x * s};
}

glm::dvec2 direction_to_uv(const PanoramaFrame& frame, const glm::dvec3& scene_dir) {
    const double pi = kPi;
    const glm::dvec3 dir = rotate_azimuth(scene_dir, -frame.yaw_deg); // into the image's frame
    double u = azimuth_of(dir) / (2.0 * pi) + 0.5;
    if (u >= 1.0) u -= 1.0; // phi = +180 deg is the left edge, u = 0
    if (u < 0.0) u = 0.0;
    const double rho = std::hypot(dir.x, dir.z);
    double v;
    if (frame.projection == Projection::cylindrical) {
        double t;
        if (rho > 0.0)
            t = dir.y / rho;
        else // a pole: infinitely far above or below; the zero vector maps to the horizon
            t = dir.y > 0.0 ? INFINITY : dir.y < 0.0 ? -INFINITY : 0.0;
        v = (frame.top - t) / (frame.top - frame.bottom);
    } else {
        const double elevation = std::atan2(dir.y, rho);
        v = 0.5 - elevation / pi;
    }
    return {u, v};
}

glm::dvec3 uv_to_direction(const PanoramaFrame& frame, const glm::dvec2& uv) {
    const double pi = kPi;
    const double phi = (uv.x - 0.5) * 2.0 * pi;
    const double s = std::sin(phi), c = std::cos(phi);
    if (frame.projection == Projection::cylindrical) {
        const double t = frame.top + (frame.bottom - frame.top) * uv.y;
        return rotate_azimuth(glm::normalize(glm::dvec3(s, t, -c)), frame.yaw_deg);
    }
    const double elevation = (0.5 - uv.y) * pi;
    const double ce = std::cos(elevation);
    return rotate_azimuth({ce * s, std::sin(elevation), -ce * c}, frame.yaw_deg);
}

glm::dvec3 texel_direction(const PanoramaFrame& frame, int i, int j, int width, int height) {
    return uv_to_direction(frame, {(i + 0.5) / width, (j + 0.5) / height});
}

} // namespace pl
