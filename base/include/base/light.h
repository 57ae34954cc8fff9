// light.h: the light that falls through a room's windows, as plain data, and the one function
// that turns a sun's azimuth and elevation into a direction. The scene loader, the highlight
// geometry, the controller and the renderer all use these.
#pragma once
#include <glm/glm.hpp>

namespace pl {

enum class LightType { sun, point };

struct Light {
    LightType type = LightType::sun;
    double azimuth_deg = 180.0;     // sun: where the sun is, seen from the eye (same azimuth as phi)
    double elevation_deg = 10.0;    // sun: above the horizon, degrees
    glm::dvec3 position{0.0, 0.8, 3.0}; // point light position
    bool operator==(const Light&) const = default;
};

// Unit vector from the eye toward the sun: (cos el sin az, sin el, -cos el cos az). Exact at
// the poles: elevation +-90 gives a pure vertical.
glm::dvec3 sun_direction(double azimuth_deg, double elevation_deg);

} // namespace pl
