// scene_light.h: what a sun's patch looks like to the camera, from the highlight geometry only
// (never from pixels): the irradiance-weighted centre of each window's light, the fraction of a
// view that the patch lights, and the survey over sun directions (light_survey.h).
#pragma once
#include <vector>
#include <glm/glm.hpp>
#include "control/light_survey.h"
#include "geometry/highlight.h"
#include "scene/scene.h"

namespace pl {

// The views the camera may take: the fov and aspect it draws with, and the pitch range that keeps
// the view inside the panorama (camera.h's clamp; the run loop asks it).
struct ViewFrame {
    double vfov_deg = 70.0;
    double aspect = 16.0 / 9.0;
    double pitch_min_deg = -89.0, pitch_max_deg = 89.0;
    bool operator==(const ViewFrame&) const = default;
};

// One window's light over every face it reaches.
struct PatchGroup {
    int window = -1;
    glm::dvec3 centre{0.0};     // irradiance-weighted centre (room metres)
    double weight = 0.0;        // sum of area * cosine of incidence (m^2)
    double yaw_deg = 0.0;       // direction of `centre` from the eye: scene azimuth phi
    double pitch_deg = 0.0;     //   and elevation
};

// Groups the highlight's pieces by window, heaviest first. `light` gives the cosine (sun: the
// same on a whole face). Pieces without area are left out.
std::vector<PatchGroup> patch_groups(const Highlight& highlight, const Light& light);

// Fraction of the pixels of a pinhole view (yaw, pitch, vertical fov, aspect; camera.h's
// convention) that look at a lit point: each lit polygon is clipped to the view's frustum and its
// projected area summed (capped at 1). Exact for the pinhole, no pixels read.
double lit_screen_fraction(const Highlight& highlight, double yaw_deg, double pitch_deg,
                           double vfov_deg, double aspect);

// The pitch a camera aims with at a patch: its centre's, inside the frame's limits.
double aim_pitch(const PatchGroup& g, const ViewFrame& frame, double max_pitch_deg);

// The lit fraction of the view aimed at the heaviest patch of `light` (0 when nothing is lit).
double best_view_fraction(const Scene& scene, const Light& light, const ViewFrame& frame,
                          double max_pitch_deg);

// The table over sun directions (2 x 5 degree grid; about 3400 highlights, polygons only).
LightSurvey survey_scene(const Scene& scene, const ViewFrame& frame, double max_pitch_deg);

} // namespace pl
