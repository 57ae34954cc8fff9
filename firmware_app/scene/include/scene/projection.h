// projection.h: the panorama's projections, direction <-> texture coordinate.
// This is the convention every command, scene file and test shares:
//   right-handed, +y up, eye at the origin, image centre column looks along -z, +x to its right.
//   azimuth phi = atan2(x, -z): image left edge at -180 deg, right edge at +180 deg.
//   u = phi / 360deg + 0.5 in [0, 1), v in [0, 1] with v = 0 at the image's top edge.
//   cylindrical: rows linear in t = y / sqrt(x^2 + z^2), t = top at v = 0, bottom at v = 1.
//   equirectangular: rows linear in elevation, +90 deg at v = 0, -90 deg at v = 1.
//   texel (i, j), row 0 at top, is sampled at its centre u = (i + 0.5) / W, v = (j + 0.5) / H.
//   yaw_deg: the scene-frame azimuth of the image's centre column (scene key panorama.yaw_deg).
//   Directions here are in the scene frame; the image azimuth is phi - yaw.
#pragma once
#include <glm/glm.hpp>

namespace pl {

enum class Projection { cylindrical, equirectangular };

struct PanoramaFrame {
    Projection projection = Projection::cylindrical;
    double top = 1.5;     // cylindrical only: t at the image's top edge
    double bottom = -1.5; // cylindrical only: t at the image's bottom edge
    double yaw_deg = 0.0; // scene-frame azimuth of the image's centre column
    bool operator==(const PanoramaFrame&) const = default;
};

// Turns a direction about +y so that its azimuth grows by `deg` (exactly the identity at 0).
glm::dvec3 rotate_azimuth(const glm::dvec3& dir, double deg);

// Azimuth phi = atan2(x, -z) in radians, in [-pi, pi] (of the direction as given: no yaw).
double azimuth_of(const glm::dvec3& dir);

// Direction (need not be unit) to texture coordinate. u in [0, 1); v may leave [0, 1]
// for cylindrical directions above `top` or below `bottom` (poles give +-inf).
glm::dvec2 direction_to_uv(const PanoramaFrame& frame, const glm::dvec3& dir);

// Texture coordinate to unit direction.
glm::dvec3 uv_to_direction(const PanoramaFrame& frame, const glm::dvec2& uv);

// Texel centre of (i, j) in a W x H image, as a unit direction.
glm::dvec3 texel_direction(const PanoramaFrame& frame, int i, int j, int width, int height);

} // namespace pl
