// cmd_render.cpp: `panolight render` draws one view of a panorama (or a scene, with its light
// patch) through the real GLES path, headless or in an X11 window, and writes it as a PNG.
//   panolight render (--scene FILE | --image FILE --projection cylindrical|equirectangular
//                     [--top T --bottom B]) (--view YAW,PITCH,FOV --out FILE.png | --views LIST) --size WxH
//                    [--sun AZ,EL | --point X,Y,Z] [--method ...] [--display headless|x11] [--overlay]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
#include "app/command.h"
#include "config/config.h" // error_at_key
#include "base/log.h"
#include "display/display.h"

#include "geometry/overlay.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pl {
namespace {

struct RenderArgs {
    std::string scene, image, projection, view, size, out, sun, point, method = "quads", display = "headless";
    std::string composite = "multiply", window_alpha = "none";
    double top = 1.5, bottom = -1.5, gain = -1.0;
    int max_texture_size = 0;
    long long max_pixels = 16384LL * 8192;
    bool no_light = false, sun_disc = false;
    bool overlay = false; // --overlay: the model's lines over the view
    std::string lightmap_size;
    std::string views; // --views FILE: many views in one start (one GL context, one upload)
};

struct ViewJob {
    Camera camera;
    std::string out;
};

// --views FILE: a line "YAW,PITCH,FOV OUT.png" per view; blank lines and '#' comments skipped.
// A batch pays the process start, the EGL context, the shader compiles and the panorama upload
// once: tests/sim/check_showcase.py draws 60 unlit views a run, which cost 60 starts before.
bool read_view_jobs(const std::string& path, std::vector<ViewJob>* jobs, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = path + ": cannot read the view list";
        return false;
    }
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string view, out, extra;
        if (!(words >> view) || view[0] == '#') continue;
        double v[3];
        if (!(words >> out) || (words >> extra) || !parse_doubles(view, 3, v)) {
            *error = path + ":" + std::to_string(n) + ": expected YAW,PITCH,FOV OUT.png, got '" + line + "'";
            return false;
        }
        jobs->push_back({Camera{v[0], v[1], v[2]}, out});
    }
    if (jobs->empty()) *error = path + ": no views";
    return !jobs->empty();
}

// Draws one view and writes its PNG; the renderer holds the panorama and the light.
bool render_view(PanoramaRenderer& renderer, Display& display, const Scene& scene, bool has_scene, bool overlay,
                 int w, int h, const ViewJob& job, std::string* error) {
    const Camera cam = renderer.clamp(job.camera, w, h);
    if (const std::string note = describe_view_clamp(job.camera, cam); !note.empty())
        PL_INFO("render: --view clamped to the panorama's vertical extent: %s", note.c_str());
    std::vector<unsigned char> rgba;
    if (!renderer.draw(display.framebuffer(), w, h, cam, error) || !read_framebuffer_rgba(display, &rgba, error) ||
        !display.present(error))
        return false;
    if (overlay) {
        const CameraRays rays = camera_rays(cam, double(w) / double(h));
        draw_overlay(overlay_view_lines(scene, {rays.forward, rays.right, rays.up}, w, h, has_scene), w, h, 1.5, &rgba);
    }
    if (!save_png(job.out, w, h, 4, rgba.data(), error)) return false;
    PL_INFO("render: wrote %s (%dx%d, %s, %d tile(s) drawn)", job.out.c_str(), w, h, display.name(),
            renderer.tiles_drawn());
    return true;
}

// Every message has the shape of run's: "panolight: error: ..." through pl_log.
int usage(const std::string& msg) {
    PL_ERROR("%s", msg.c_str());
    return exit_usage;
}

int run_render(const RenderArgs& a) {
    if (a.scene.empty() && a.image.empty()) return usage("give --scene FILE or --image FILE");
    std::vector<ViewJob> jobs;
    std::string error;
    if (!a.views.empty()) {
        if (!read_view_jobs(a.views, &jobs, &error)) return usage(error);
    } else {
        double view[3];
        if (a.view.empty() || a.out.empty()) return usage("give --view and --out, or --views FILE");
        if (!parse_doubles(a.view, 3, view)) return usage("--view '" + a.view + "': expected YAW,PITCH,FOV in degrees");
        jobs.push_back({Camera{view[0], view[1], view[2]}, a.out});
    }
    int w = 0, h = 0;
    if (!parse_size(a.size, &w, &h)) return usage("--size '" + a.size + "': expected WxH");

    RendererOptions ro;
    ro.max_texture_size = a.max_texture_size;
    ro.image.max_pixels = a.max_pixels;
    if (!parse_method(a.method, &ro.lightmap.method)) return usage("--method '" + a.method + "': paper, quads or exact");
    if (!parse_window_alpha(a.window_alpha, &ro.lightmap.window_alpha))
        return usage("--window-alpha '" + a.window_alpha + "': none, mullions or soft");
    ro.lightmap.sun_disc = a.sun_disc;
    if (a.composite == "alpha") ro.composite.mode = Composite::alpha;
    else if (a.composite != "multiply") return usage("--composite '" + a.composite + "': multiply or alpha");
    if (a.gain >= 0) ro.composite.gain = a.gain;
    if (!a.lightmap_size.empty() && !parse_size(a.lightmap_size, &ro.lightmap_width, &ro.lightmap_height))
        return usage("--lightmap-size '" + a.lightmap_size + "': expected WxH");

    Scene scene;
    if (!a.scene.empty()) {
        if (!load_scene(a.scene, &scene, &error)) {
            PL_ERROR("%s", error.c_str());
            return exit_failure;
        }
    } else {
        if (a.projection == "cylindrical") scene.panorama.frame.projection = Projection::cylindrical;
        else if (a.projection == "equirectangular") scene.panorama.frame.projection = Projection::equirectangular;
        else return usage("--projection '" + a.projection + "': cylindrical or equirectangular");
        scene.panorama.frame.top = a.top;
        scene.panorama.frame.bottom = a.bottom;
        if (!(a.top > a.bottom)) return usage("--top must be above --bottom");
        scene.panorama.image = a.image;
    }
    std::optional<Light> light;
    if (!a.sun.empty() || !a.point.empty()) {
        Light l;
        double v[3];
        if (!a.sun.empty()) {
            if (!parse_doubles(a.sun, 2, v)) return usage("--sun '" + a.sun + "': expected AZ,EL in degrees");
            l.type = LightType::sun;
            l.azimuth_deg = v[0];
            l.elevation_deg = v[1];
        } else {
            if (!parse_doubles(a.point, 3, v)) return usage("--point '" + a.point + "': expected X,Y,Z in metres");
            l.type = LightType::point;
            l.position = {v[0], v[1], v[2]};
        }
        light = l;
    } else if (!a.scene.empty() && !a.no_light) {
        light = scene.light;
    }

    DisplayOptions dopt;
    dopt.backend = a.display;
    dopt.width = w;
    dopt.height = h;
    dopt.vsync = false;
    std::unique_ptr<Display> display = open_display(dopt, &error);
    if (!display) {
        PL_ERROR("display: %s", error.c_str());
        return exit_failure;
    }
    if (display->width() != w || display->height() != h) {
        PL_ERROR("display: %s display is %dx%d, not the %dx%d asked for", display->name(),
                 display->width(), display->height(), w, h);
        return exit_failure;
    }
    PanoramaRenderer renderer;
    bool ok = renderer.init(ro, &error);
    if (ok && a.scene.empty()) ok = renderer.load_panorama_file(a.image, scene.panorama.frame, &error);
    if (ok && !a.scene.empty() && !(ok = renderer.load_scene(scene, &error)))
        error = error_at_key(scene.path, "panorama.image", scene.panorama.image, error); // name the scene's key
    if (ok) ok = renderer.set_light(light, &error);
    for (size_t i = 0; ok && i < jobs.size(); ++i)
        ok = render_view(renderer, *display, scene, !a.scene.empty(), a.overlay, w, h, jobs[i], &error);
    if (!ok) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    return exit_ok;
}

CommandRun setup_render(CLI::App& sub) {
    auto a = std::make_shared<RenderArgs>();
    auto* scene = sub.add_option("--scene", a->scene, "Scene file (TOML): panorama, room, windows, light");
    auto* image = sub.add_option("--image", a->image, "Panorama image (JPEG, PNG, 16-bit, EXR/HDR)");
    auto* projection = sub.add_option("--projection", a->projection, "With --image: cylindrical or equirectangular");
    auto* top = sub.add_option("--top", a->top, "With --image, cylindrical: y/sqrt(x^2+z^2) at the top edge (1.5)");
    auto* bottom = sub.add_option("--bottom", a->bottom, "With --image, cylindrical: ... at the bottom edge (-1.5)");
    auto* view = sub.add_option("--view", a->view, "YAW,PITCH,FOV in degrees (azimuth of the centre, up, vertical fov)");
    sub.add_option("--size", a->size, "Output WxH")->required();
    auto* out = sub.add_option("--out", a->out, "Output PNG");
    auto* views = sub.add_option("--views", a->views,
                                 "Many views in one start: a file with a line 'YAW,PITCH,FOV OUT.png' per view");
    auto* sun = sub.add_option("--sun", a->sun, "AZ,EL: a sun instead of the scene's light");
    auto* point = sub.add_option("--point", a->point, "X,Y,Z: a point light instead of the scene's light");
    auto* no_light = sub.add_flag("--no-light", a->no_light, "With --scene: the photo only, no light patch");
    auto* method = sub.add_option("--method", a->method, "Light map method: paper, quads (default), exact");
    method->capture_default_str();
    sub.add_option("--display", a->display, "headless (default), x11, kms or auto");
    auto* composite =
        sub.add_option("--composite", a->composite, "multiply (default: photo * (1 + gain * light)) or alpha");
    auto* gain = sub.add_option("--light-gain", a->gain, "Light gain (default 2.5)");
    auto* alpha = sub.add_option("--window-alpha", a->window_alpha, "Window alpha texture: none, mullions, soft");
    auto* sun_disc = sub.add_flag("--sun-disc", a->sun_disc, "exact method: soften edges by the sun's 0.53 degree disc");
    auto* lightmap_size =
        sub.add_option("--lightmap-size", a->lightmap_size, "Light map WxH (default: panorama width up to 4096)");
    sub.add_option("--max-texture-size", a->max_texture_size, "Tile the panorama at this size (debug)");
    sub.add_flag("--overlay", a->overlay, "Draw the room's edges, the windows' outlines and the horizon over the view");
    sub.add_option("--max-pixels", a->max_pixels, "Refuse images with more pixels (default 16384*8192)");

    // Contradictions (main.cpp refuses them with one line naming both; tests/cli/check_cli.py).
    forbid_together(scene, image, "a scene names its own panorama image");
    forbid_together(scene, projection, "the scene file gives the panorama's projection");
    forbid_together(scene, top, "the scene file gives the panorama's top");
    forbid_together(scene, bottom, "the scene file gives the panorama's bottom");
    for (CLI::Option* edge : {top, bottom})
        forbid_together(edge, projection, "--top and --bottom bound a cylindrical image; equirectangular spans +-90 deg",
                        [a] { return a->projection == "equirectangular"; });
    forbid_together(views, view, "--views names each view");
    forbid_together(views, out, "--views names each output");
    forbid_together(sun, point, "one light at a time");
    for (CLI::Option* light : {sun, point}) {
        forbid_together(light, no_light, "--no-light draws no light patch");
        forbid_together(light, image, "a light needs --scene (the room and its windows)");
    }
    for (CLI::Option* shape : {method, alpha, sun_disc, composite, gain, lightmap_size}) {
        forbid_together(shape, no_light, "--no-light draws no light patch for it to shape");
        forbid_together(shape, image, "an --image alone has no light patch (give --scene)");
    }
    forbid_together(sun_disc, point, "a point light has no disc");
    forbid_together(sun_disc, method, "the sun's disc softens the exact method's edges only",
                    [a] { return a->method != "exact"; });
    return [a]() { return run_render(*a); };
}

} // namespace
PL_COMMAND("render", "Render one view of a panorama to a PNG (headless or X11)", setup_render);
} // namespace pl
