// run_view.cpp: the camera of `panolight run` (run_view.h).
#include "app/run_view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/log.h"
#include "control/scene_light.h"
#include "control/solar.h"
#include "input/input.h"

namespace pl {

namespace {

// Angles the trace writes with 6 decimals are drawn as exactly those decimals, so that
// `panolight render --view YAW,PITCH,FOV --sun AZ,EL` of the traced numbers is the same picture.
double q6(double x) { return std::round(x * 1e6) / 1e6; }

// The follower's frame: the pitch range inside which camera.h's clamp leaves the view alone.
ViewFrame view_frame_for(const PanoramaFrame& pano, double fov_deg, double aspect) {
    ViewFrame f;
    const Camera up = clamp_camera(pano, Camera{0.0, 89.0, fov_deg}, aspect);
    const Camera down = clamp_camera(pano, Camera{0.0, -89.0, fov_deg}, aspect);
    f.vfov_deg = up.vfov_deg;
    f.aspect = aspect;
    f.pitch_max_deg = up.pitch_deg - 0.01;
    f.pitch_min_deg = down.pitch_deg + 0.01;
    if (f.pitch_min_deg > f.pitch_max_deg) f.pitch_min_deg = f.pitch_max_deg = 0.5 * (up.pitch_deg + down.pitch_deg);
    return f;
}

} // namespace

Light shown_light(const Light& l) {
    Light s = l;
    s.azimuth_deg = q6(l.azimuth_deg);
    s.elevation_deg = q6(l.elevation_deg);
    return s;
}

// (Re)reads a scene: the follower's frame, the survey, and the controller's range and demo sun.
void showcase_scene(Showcase* sc, const Scene& scene, const Config& config, const RunOptions& o, int w, int h,
                    Controller* controller) {
    sc->pano = scene.panorama.frame;
    sc->aspect = static_cast<double>(w) / std::max(h, 1);
    sc->frame = view_frame_for(sc->pano, o.fov_deg, sc->aspect);
    sc->follower.reconfigure(config.control.view, sc->frame, ViewAim{o.yaw_deg, o.pitch_deg});
    // A --pitch/--fov the panorama cannot show is drawn clamped: say what is drawn instead.
    const Camera asked{o.yaw_deg, o.pitch_deg, o.fov_deg};
    if (const std::string note = describe_view_clamp(asked, clamp_camera(sc->pano, asked, sc->aspect)); !note.empty())
        PL_INFO("run: the view is clamped to the panorama's vertical extent: %s (trace: view_pitch_deg)", note.c_str());
    const int64_t t0 = monotonic_now_ns();
    const LightSurvey survey = survey_scene(scene, sc->frame, config.control.view.max_pitch_deg);
    PL_INFO("scene survey: %d sun directions in %.0f ms (view pitch %.1f..%.1f, fov %.1f), follow = %s",
            survey.n_az * survey.n_el, static_cast<double>(monotonic_now_ns() - t0) / 1e6, sc->frame.pitch_min_deg,
            sc->frame.pitch_max_deg, sc->frame.vfov_deg, view_follow_name(config.control.view.follow));
    controller->set_light_survey(survey);
    sc->preview.reset();
}

// One frame's camera: the follower eased toward the shown light's patch (or the demo's next
// one), clamped like the renderer clamps and rounded to the trace's 6 decimals.
Camera showcase_camera(Showcase* sc, const Scene& scene, const ControlOutput& out, const Light& shown,
                       bool light_changed, int64_t now_ns, double pan_deg_per_s) {
    if (light_changed) {
        sc->highlight = compute_highlight(scene, shown, Method::exact, 64, 32);
        sc->groups = patch_groups(sc->highlight, shown);
    }
    std::optional<ViewAim> preview;
    if (out.has_preview && sc->groups.empty()) {
        const Light& p = out.preview_light;
        if (!sc->preview || p.azimuth_deg != sc->preview_of.azimuth_deg || p.elevation_deg != sc->preview_of.elevation_deg) {
            const Highlight h = compute_highlight(scene, p, Method::exact, 64, 32);
            const std::vector<PatchGroup> g = patch_groups(h, p);
            sc->preview = g.empty() ? std::nullopt : std::optional<ViewAim>(ViewAim{g[0].yaw_deg, g[0].pitch_deg});
            sc->preview_of = p;
        }
        preview = sc->preview;
    }
    ViewInput in;
    in.dt_s = sc->last_ns > 0 && now_ns > sc->last_ns ? static_cast<double>(now_ns - sc->last_ns) * 1e-9 : 0.0;
    sc->last_ns = now_ns;
    in.demo = out.mode == ControlMode::demo;
    in.groups = sc->groups;
    in.preview = preview;
    in.tour_deg_per_s = pan_deg_per_s;
    in.pan_yaw_deg = out.view_yaw_deg;
    const ViewAim aim = sc->follower.update(in);
    Camera c = clamp_camera(sc->pano, Camera{aim.yaw_deg, aim.pitch_deg, sc->frame.vfov_deg}, sc->aspect);
    c.yaw_deg = q6(wrap_deg_180(c.yaw_deg));
    if (c.yaw_deg >= 180.0) c.yaw_deg -= 360.0;
    c.pitch_deg = q6(c.pitch_deg);
    c.vfov_deg = q6(c.vfov_deg);
    // Rounding must not carry the view past the clamp's edge (the renderer would move it again).
    const Camera again = clamp_camera(sc->pano, c, sc->aspect);
    if (again.vfov_deg != c.vfov_deg) c.vfov_deg = std::floor(again.vfov_deg * 1e6) / 1e6;
    if (again.pitch_deg != c.pitch_deg)
        c.pitch_deg = (c.pitch_deg > 0 ? std::floor(again.pitch_deg * 1e6) : std::ceil(again.pitch_deg * 1e6)) / 1e6;
    return c;
}

} // namespace pl
