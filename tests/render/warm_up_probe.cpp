// warm_up_probe.cpp: one run of the renderer for warm_up_cli.py, which runs it with an empty
// MESA_SHADER_CACHE_DIR and counts the files Mesa writes there (one per compiled program and
// per shader variant; written by Mesa's cache thread, complete once the display is closed).
//
//   warm_up_probe SCENE WxH WARM_UP PART [METHOD]
//     WARM_UP: after | before | none (the renderer's warm-up after the first frame, as the player
//              does; before it; never)
//     PART:    first (the first frame alone) | exercise (then frames that use every combination:
//              views that magnify and minify, caps near a pole where the panorama has them, the
//              sun swept so that the light map's texture takes sizes that are and are not powers
//              of two, lit and unlit cells)
//     METHOD:  quads (default) | paper | exact
// Prints one line: what the exercise's frames used (for the script to check it used everything),
// and whether the warm-up left the picture and the light map as they were (`unchanged yes`): the
// first frame drawn again after it is the same to the bit, the light map reads back the same.
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <GLES2/gl2.h>
#include <vector>
#include "display/display.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace {

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

struct Usage {
    int frames = 0, trilinear = 0, bilinear = 0, lit = 0, unlit = 0, caps = 0;
    std::set<int> light_shapes; // light-map texture: 2 * (width is a power of two) + (height is)
};

bool frame(pl::PanoramaRenderer& r, pl::Display& d, const pl::Light& light, const pl::Camera& cam, Usage* u,
           std::string* error) {
    if (!r.set_light(light, error) || !r.draw(d.framebuffer(), d.width(), d.height(), cam, error)) return false;
    const pl::ViewPass& v = r.view();
    ++u->frames;
    u->trilinear += v.trilinear_triangles() > 0;
    // Mesh triangles sampled bilinear (the caps, counted in mesh_triangles, are trilinear).
    u->bilinear += v.bilinear_only() || (!v.caps_drawn() && v.trilinear_triangles() < v.mesh_triangles());
    u->caps += v.caps_drawn();
    (v.lit_cells() > 0 ? u->lit : u->unlit) += 1;
    const pl::LightLayer& l = r.lightmap().layer();
    if (!l.empty() && v.lit_cells() > 0)
        u->light_shapes.insert(2 * int(power_of_two(l.tex_width)) + int(power_of_two(l.tex_height)));
    return true;
}

// The sun round the sky, and for each sun position four views, toward the sun's patch and away:
// down at the floor with a wide field of view, level and narrow, up at the ceiling, and so narrow
// that it magnifies (bilinear only; the clamp keeps a cylindrical panorama's views inside it).
bool exercise(pl::PanoramaRenderer& r, pl::Display& d, Usage* u, std::string* error) {
    int i = 0;
    for (int az = -180; az < 180; az += 15)
        for (const double el : {8.0, 25.0, 45.0, 65.0}) {
            pl::Light light;
            light.azimuth_deg = az;
            light.elevation_deg = el;
            const double yaw = az + 180.0 * (i++ % 2);
            for (const pl::Camera& cam : {pl::Camera{yaw, -85.0, 110.0}, pl::Camera{yaw + 30.0, 0.0, 40.0},
                                          pl::Camera{yaw - 30.0, 85.0, 70.0}, pl::Camera{yaw, -20.0, 6.0}})
                if (!frame(r, d, light, cam, u, error)) return false;
        }
    return true;
}

std::vector<unsigned char> read_frame(const pl::Display& d) {
    std::vector<unsigned char> px(size_t(d.width()) * size_t(d.height()) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, d.framebuffer());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, d.width(), d.height(), GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
}

int fail(const std::string& what) {
    std::fprintf(stderr, "warm_up_probe: %s\n", what.c_str());
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 5) return fail("usage: warm_up_probe SCENE WxH before|after|none first|exercise [METHOD]");
    const std::string warm = argv[3], part = argv[4];
    pl::DisplayOptions o;
    o.backend = "headless";
    if (!pl::parse_size(argv[2], &o.width, &o.height)) return fail(std::string("bad size ") + argv[2]);
    std::string error;
    pl::Scene scene;
    if (!pl::load_scene(argv[1], &scene, &error)) return fail(error);
    pl::RendererOptions ro;
    // A light map a quarter of the bundled panorama's width: the sweep's patches then take
    // textures of 64 to a few hundred texels a side, each side a power of two or not.
    ro.lightmap_width = 1024;
    if (argc > 5 && !pl::parse_method(argv[5], &ro.lightmap.method)) return fail(std::string("bad method ") + argv[5]);
    std::unique_ptr<pl::Display> display = pl::open_display(o, &error);
    if (!display) return fail(error);
    Usage u;
    int draws = 0;
    bool unchanged = false;
    std::string sampling;
    {
        pl::PanoramaRenderer r;
        if (!r.init(ro, &error) || !r.load_scene(scene, &error)) return fail(error);
        sampling = r.sampling_path();
        const auto warm_up = [&] {
            draws = r.warm_up(display->framebuffer(), display->width(), display->height(), &error);
            return draws >= 0;
        };
        if (warm == "before" && !warm_up()) return fail(error);
        const pl::Camera first{0.0, 0.0, 70.0};
        if (!frame(r, *display, scene.light, first, &u, &error)) return fail(error);
        const std::vector<unsigned char> picture = read_frame(*display);
        std::vector<unsigned char> map, map_after;
        int channels = 0;
        if (!r.lightmap().read_back(&map, &channels, &error)) return fail(error);
        if (warm == "after" && !warm_up()) return fail(error);
        if (!r.lightmap().read_back(&map_after, &channels, &error)) return fail(error);
        if (!r.draw(display->framebuffer(), display->width(), display->height(), first, &error)) return fail(error);
        unchanged = map_after == map && read_frame(*display) == picture;
        if (part == "exercise" && !exercise(r, *display, &u, &error)) return fail(error);
        if (!display->present(&error)) return fail(error);
    }
    display.reset(); // eglTerminate: Mesa's cache thread finishes its writes
    std::printf("warm_up_probe: %s %s: %d warm-up draws, unchanged %s; sampling %s; frames %d: trilinear %d, "
                "bilinear %d, lit %d, unlit %d, caps %d, light-map shapes",
                warm.c_str(), part.c_str(), draws, unchanged ? "yes" : "no", sampling.c_str(), u.frames, u.trilinear,
                u.bilinear, u.lit, u.unlit, u.caps);
    for (const int s : u.light_shapes)
        std::printf(" %s", s == 3 ? "pot,pot" : s == 2 ? "pot,npot" : s == 1 ? "npot,pot" : "npot,npot");
    std::printf("\n");
    return 0;
}
