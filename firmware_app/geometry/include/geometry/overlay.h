// overlay.h: the scene's model drawn over its photo, for setting up a booth (`render --overlay`,
// `panolight overlay`): the room's twelve edges, each window's outline and the horizon, as
// polylines in output pixels, and a CPU rasterizer that draws them antialiased into RGBA8.
#pragma once
#include <vector>
#include <glm/glm.hpp>
#include "scene/scene.h"

namespace pl {

enum class OverlayKind { room_edge, window, horizon };

struct OverlayLine {
    OverlayKind kind = OverlayKind::room_edge;
    std::vector<glm::dvec2> points; // pixel positions (x right, y down; continuous, texel (i, j) is [i, i+1) x [j, j+1))
};

// The lines in a width x height panorama of scene.panorama.frame (its yaw included). A line that
// crosses the seam is cut there into two polylines; parts above a cylinder's top or below its
// bottom are left out. `room` false: the horizon only (a bare image with no scene).
std::vector<OverlayLine> overlay_panorama_lines(const Scene& scene, int width, int height, bool room = true);

// A pinhole view: the ray through normalised device position (x, y) in [-1, 1]^2 (y up) is
// forward + x * right + y * up, as render/camera.h's CameraRays (scene frame).
struct ViewBasis {
    glm::dvec3 forward, right, up;
};
// The lines as the view sees them (straight room edges stay straight; clipped behind the eye).
std::vector<OverlayLine> overlay_view_lines(const Scene& scene, const ViewBasis& view, int width, int height,
                                            bool room = true);

// Draws the lines into `rgba` (width * height * 4 bytes, row 0 at the top): antialiased, about
// `line_px` wide, over a faint dark halo so that they show on light and dark walls alike. Room
// edges magenta, windows cyan, the horizon yellow.
void draw_overlay(const std::vector<OverlayLine>& lines, int width, int height, double line_px,
                  std::vector<unsigned char>* rgba);

// The colour of a kind (RGB), for the legend in the docs and the tests.
glm::ivec3 overlay_colour(OverlayKind kind);

} // namespace pl
