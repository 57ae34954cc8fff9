// camera.h: the view camera (yaw, pitch, vertical fov; pinhole, square pixels, no roll), its ray
// basis, and the clamp that keeps a cylindrical view inside the image's top and bottom.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include "scene/projection.h"

namespace pl {

struct Camera {
    double yaw_deg = 0.0;   // azimuth phi of the view centre (projection.h)
    double pitch_deg = 0.0; // positive up
    double vfov_deg = 60.0; // vertical field of view
};

// The ray through the pixel at normalised device position (x, y) in [-1, 1]^2 (y up) is
// forward + x * right + y * up (not unit). right and up are scaled by the half-fov tangents.
struct CameraRays {
    glm::dvec3 forward, right, up;
};
CameraRays camera_rays(const Camera& camera, double aspect);

// Ray through the centre of output pixel (px, py), row 0 at the top, of a width x height image.
glm::dvec3 pixel_ray(const CameraRays& rays, int px, int py, int width, int height);

// Limits: fov within [1, 150] degrees and pitch within [-90, 90] for equirectangular; for
// cylindrical also no ray of the view above `top` or below `bottom` (fov first, then pitch).
Camera clamp_camera(const PanoramaFrame& frame, const Camera& camera, double aspect);

// What the clamp changed, for the one log line a caller writes ("pitch -35 -> -20.81 (the
// panorama's vertical extent)"): empty when pitch and fov are drawn as asked. The pitch used is
// `used.pitch_deg` (`panolight run` puts it in its trace as view_pitch_deg).
std::string describe_view_clamp(const Camera& asked, const Camera& used);

} // namespace pl
