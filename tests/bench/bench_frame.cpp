// bench_frame.cpp: frame cost against output resolution (640x360 to 3840x2160) through the
// renderer's API on the brick room: a bare textured blit of the same size (the yardstick, in
// the same run), the view pass alone, with a still highlight, and with the light moving every
// frame (quads default and exact). Milliseconds per frame to glFinish, medians. frame.csv.
#include <memory>
#include "bench_common.h"
#include "render/blit_pass.h"
#include "render/renderer.h"

namespace pl::bench {

bool run_frame(const SuiteOptions& o, std::string* error) {
    CsvFile csv;
    if (!csv.open(o.out_dir + "/frame.csv", {"width", "height", "mode", "frame_ms", "ratio_to_blit", "frames"}, error))
        return false;
    Scene scene;
    if (!load_scene(o.content_dir + "/brick_room/scene.toml", &scene, error)) return false;
    PanoramaRenderer quads, exact;
    RendererOptions ro;
    if (!quads.init(ro, error) || !quads.load_scene(scene, error)) return false;
    ro.lightmap.method = Method::exact;
    if (!exact.init(ro, error) || !exact.load_scene(scene, error)) return false;
    BlitPass blit;
    if (!blit.init(quads.caps(), error)) return false;
    const unsigned pano_texture = quads.panorama().tiles.at(0).texture;
    struct Size { int w, h; };
    const std::vector<Size> sizes = o.quick ? std::vector<Size>{{640, 360}, {1280, 720}}
                                            : std::vector<Size>{{640, 360}, {1280, 720}, {1920, 1080},
                                                                {2560, 1440}, {3840, 2160}};
    const int reps = o.quick ? 3 : 9;
    Camera cam;
    cam.yaw_deg = 10; // the default sun's patch, on the wall ahead and the floor
    cam.pitch_deg = -15;
    for (const Size& sz : sizes) {
        Target t;
        if (!make_target(sz.w, sz.h, &t, error)) return false;
        std::fprintf(stderr, "frame: %dx%d\n", sz.w, sz.h);
        int k = 0;
        bool ok = true;
        auto frame = [&](PanoramaRenderer& r) {
            std::string e;
            ok = r.draw(t.fbo, sz.w, sz.h, cam, &e) && ok;
            gl_finish();
        };
        // Warm-up: first draws compile, allocate and fault in.
        blit.draw(pano_texture, t.fbo, sz.w, sz.h);
        frame(quads);
        const double blit_us = median_us([&] { blit.draw(pano_texture, t.fbo, sz.w, sz.h); gl_finish(); }, reps, reps, 0);
        std::vector<std::pair<std::string, double>> rows;
        ok = quads.set_light(std::nullopt, error) && ok;
        rows.push_back({"view", median_us([&] { frame(quads); }, reps, reps, 0)});
        ok = quads.set_light(scene.light, error) && ok;
        frame(quads);
        rows.push_back({"view_highlight", median_us([&] { frame(quads); }, reps, reps, 0)});
        rows.push_back({"view_moving_quads", median_us(
                                                 [&] {
                                                     std::string e;
                                                     ok = quads.set_light(nudged_light(scene.light, ++k), &e) && ok;
                                                     frame(quads);
                                                 },
                                                 reps, reps, 0)});
        rows.push_back({"view_moving_exact", median_us(
                                                 [&] {
                                                     std::string e;
                                                     ok = exact.set_light(nudged_light(scene.light, ++k), &e) && ok;
                                                     frame(exact);
                                                 },
                                                 reps, reps, 0)});
        destroy_target(&t);
        if (!ok) {
            *error = "frame: a draw failed at " + std::to_string(sz.w) + "x" + std::to_string(sz.h);
            return false;
        }
        csv.row({fmt(sz.w), fmt(sz.h), "blit", fmt(blit_us / 1000), "1", fmt(reps)});
        for (const auto& r : rows)
            csv.row({fmt(sz.w), fmt(sz.h), r.first, fmt(r.second / 1000), fmt(r.second / blit_us), fmt(reps)});
    }
    return true;
}

} // namespace pl::bench
