// cmd_lightmap.cpp: `panolight lightmap` draws the light map of a scene through the real GLES
// path (headless) in the panorama's own projection and vertical extent, and writes it as a PNG:
// irradiance (RGB) or, with --mask, 8-bit 255/0 where a texel centre is lit.
//   panolight lightmap --scene FILE [--sun AZ,EL | --point X,Y,Z] --method paper|quads|exact
//                      --size WxH [--mask] --out FILE.png
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include "app/command.h"
#include "base/log.h"
#include "display/display.h"
#include "render/lightmap_pass.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pl {
namespace {

struct LightmapArgs {
    std::string scene, sun, point, method, size, out, window_alpha = "none";
    bool mask = false, sun_disc = false;
    int tess = 0;
};

// Every message has the shape of run's: "panolight: error: ..." through pl_log.
int usage(const std::string& msg) {
    PL_ERROR("%s", msg.c_str());
    return exit_usage;
}

int run_lightmap(const LightmapArgs& a) {
    LightmapOptions o;
    if (!parse_method(a.method, &o.method)) return usage("--method '" + a.method + "': paper, quads or exact");
    int w = 0, h = 0;
    if (!parse_size(a.size, &w, &h)) return usage("--size '" + a.size + "': expected WxH");
    if (!parse_window_alpha(a.window_alpha, &o.window_alpha))
        return usage("--window-alpha '" + a.window_alpha + "': none, mullions or soft");
    o.mask = a.mask;
    o.sun_disc = a.sun_disc;
    o.tess.level = a.tess;
    Scene scene;
    std::string error;
    if (!load_scene(a.scene, &scene, &error)) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    Light light = scene.light;
    double v[3];
    if (!a.sun.empty()) {
        if (!parse_doubles(a.sun, 2, v)) return usage("--sun '" + a.sun + "': expected AZ,EL in degrees");
        light.type = LightType::sun;
        light.azimuth_deg = v[0];
        light.elevation_deg = v[1];
    } else if (!a.point.empty()) {
        if (!parse_doubles(a.point, 3, v)) return usage("--point '" + a.point + "': expected X,Y,Z in metres");
        light.type = LightType::point;
        light.position = {v[0], v[1], v[2]};
    }
    DisplayOptions dopt;
    dopt.backend = "headless";
    dopt.width = 16;
    dopt.height = 16;
    std::unique_ptr<Display> display = open_display(dopt, &error);
    if (!display) {
        PL_ERROR("display: %s", error.c_str());
        return exit_failure;
    }
    LightmapPass pass;
    std::vector<unsigned char> pixels;
    int channels = 0;
    bool ok = pass.init(query_gl_caps(), &error);
    if (ok) ok = pass.update(scene, light, o, w, h, nullptr, &error);
    if (ok) ok = pass.read_back(&pixels, &channels, &error);
    if (ok) ok = save_png(a.out, w, h, channels, pixels.data(), &error);
    if (!ok) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    PL_INFO("lightmap: wrote %s (%dx%d %s, method %s, %d quads)", a.out.c_str(), w, h, a.mask ? "mask" : "irradiance",
            method_name(o.method), pass.quads_drawn());
    return exit_ok;
}

CommandRun setup_lightmap(CLI::App& sub) {
    auto a = std::make_shared<LightmapArgs>();
    sub.add_option("--scene", a->scene, "Scene file (TOML)")->required();
    auto* sun = sub.add_option("--sun", a->sun, "AZ,EL: a sun instead of the scene's light");
    auto* point = sub.add_option("--point", a->point, "X,Y,Z: a point light instead of the scene's light");
    auto* method = sub.add_option("--method", a->method, "paper, quads or exact")->required();
    sub.add_option("--size", a->size, "Light map WxH (the panorama's projection and extent)")->required();
    sub.add_flag("--mask", a->mask, "8-bit mask: 255 where a texel centre is lit, else 0");
    sub.add_option("--out", a->out, "Output PNG")->required();
    sub.add_option("--window-alpha", a->window_alpha, "Window alpha texture: none, mullions, soft");
    auto* sun_disc = sub.add_flag("--sun-disc", a->sun_disc, "exact method: soften edges by the sun's 0.53 degree disc");
    auto* tess = sub.add_option("--tess", a->tess, "quads: fixed tessellation level (0 = adaptive)");
    // Contradictions (main.cpp refuses them with one line naming both; tests/cli/check_cli.py).
    forbid_together(sun, point, "one light at a time");
    forbid_together(sun_disc, point, "a point light has no disc");
    forbid_together(sun_disc, method, "the sun's disc softens the exact method's edges only",
                    [a] { return a->method != "exact"; });
    forbid_together(tess, method, "only the quads method tessellates", [a] { return a->method != "quads"; });
    return [a]() { return run_lightmap(*a); };
}

} // namespace
PL_COMMAND("lightmap", "Write a scene's light map (or --mask) in panorama space, through GLES", setup_lightmap);
} // namespace pl
