// run_view.h: the camera of `panolight run` that keeps the light on screen ([view],
// control/view_follow.h), and what it reads: the scene's survey and the shown light's lit
// polygons (never pixels). Used by the Player (app/player.h) once a frame and on a reload.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>
#include "config/config.h"
#include "app/run_loop.h"
#include "control/controller.h"
#include "control/view_follow.h"
#include "geometry/highlight.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace pl {

// The light as drawn and traced: its angles rounded to the trace's 6 decimals.
Light shown_light(const Light& l);

struct Showcase {
    PanoramaFrame pano;
    ViewFrame frame;
    double aspect = 1.0;
    ViewFollower follower{ViewSettings{}, ViewFrame{}, ViewAim{}};
    Highlight highlight;                  // the shown light's lit polygons
    std::vector<PatchGroup> groups;
    Light preview_of;                     // the preview light the aim below was taken for
    std::optional<ViewAim> preview;
    int64_t last_ns = 0;
};

// (Re)reads a scene: the follower's frame, the survey, and the controller's range and demo sun.
void showcase_scene(Showcase* sc, const Scene& scene, const Config& config, const RunOptions& o, int w, int h,
                    Controller* controller);

// One frame's camera: the follower eased toward the shown light's patch (or the demo's next
// one), clamped like the renderer clamps and rounded to the trace's 6 decimals.
Camera showcase_camera(Showcase* sc, const Scene& scene, const ControlOutput& out, const Light& shown,
                       bool light_changed, int64_t now_ns, double pan_deg_per_s);

} // namespace pl
