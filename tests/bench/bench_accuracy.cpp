// bench_accuracy.cpp: accuracy against cost for each method over the fixed scene set (the two
// bundled rooms against the CPU oracle, the nine POV-Ray truth cases against their masks).
// Each point: 1 - IoU and the largest wrong-texel distance of the GL light map's mask, the
// quad count, CPU microseconds per recompute, milliseconds per light-map update and per frame
// (light map + view pass, 1280x720) while the light moves every frame. Writes accuracy.csv.
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>
#include "bench_common.h"
#include "render/camera.h"
#include "render/image_load.h"
#include "render/lightmap_pass.h"
#include "render/texture_tiles.h"
#include "render/view_pass.h"

namespace pl::bench {
namespace {

struct MethodPoint {
    std::string series;  // chart series: paper, quads_fixed, quads_adaptive, exact_gl
    Method method;
    TessOptions tess;
    double setting;      // level, bound in px, or 0
};

std::vector<MethodPoint> method_points(bool quick) {
    std::vector<MethodPoint> v;
    v.push_back({"paper", Method::paper, {}, 0});
    const std::vector<int> levels = quick ? std::vector<int>{1, 8} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
    for (int l : levels) v.push_back({"quads_fixed", Method::quads, TessOptions{l, 0.2}, double(l)});
    const std::vector<double> bounds =
        quick ? std::vector<double>{1.0, 0.2} : std::vector<double>{4, 2, 1, 0.5, 0.25, 0.2, 0.1, 0.05};
    for (double b : bounds) v.push_back({"quads_adaptive", Method::quads, TessOptions{0, b}, b});
    v.push_back({"exact_gl", Method::exact, {}, 0});
    return v;
}

struct BenchScene {
    std::string name;
    Scene scene;
    std::vector<unsigned char> truth;
    int width = 0, height = 0;
    std::string truth_kind; // "pov" or "oracle"
};

bool load_cases(const SuiteOptions& o, std::vector<BenchScene>* out, std::string* error) {
    struct Room { const char* name; const char* file; int w, h; };
    const std::vector<Room> rooms = {{"brick_room", "brick_room/scene.toml", 2048, 978},
                                     {"brick_room_equirect", "brick_room/scene_equirect.toml", 2048, 1024}};
    for (const Room& r : rooms) {
        if (o.quick && out->size() >= 1) break;
        BenchScene b;
        b.name = r.name;
        if (!load_scene(o.content_dir + "/" + r.file, &b.scene, error)) return false;
        b.width = r.w;
        b.height = r.h;
        b.truth = oracle_mask(b.scene, b.scene.light, r.w, r.h);
        b.truth_kind = "oracle";
        out->push_back(std::move(b));
    }
    const std::vector<std::string> cases =
        o.quick ? std::vector<std::string>{"straight"}
                : std::vector<std::string>{"straight", "corner", "floor_cyl", "floor_sph", "grazing", "point_close",
                                           "point_far", "ceiling", "corner_4k"};
    for (const std::string& c : cases) {
        BenchScene b;
        b.name = c;
        const std::string dir = o.truth_dir + "/" + c;
        if (!load_scene(dir + "/scene.toml", &b.scene, error)) return false;
        if (!load_mask(dir + "/mask.png", &b.truth, &b.width, &b.height, error)) return false;
        b.truth_kind = "pov";
        out->push_back(std::move(b));
    }
    return true;
}

// The view's yaw: the column with the most lit truth texels, so the patch is in the frame.
double patch_yaw(const BenchScene& b) {
    int best = 0;
    int64_t best_count = -1;
    for (int i = 0; i < b.width; ++i) {
        int64_t n = 0;
        for (int j = 0; j < b.height; ++j) n += b.truth[size_t(j) * size_t(b.width) + size_t(i)] != 0;
        if (n > best_count) {
            best_count = n;
            best = i;
        }
    }
    return (best + 0.5) / b.width * 360.0 - 180.0;
}

} // namespace

bool run_accuracy(const SuiteOptions& o, std::string* error) {
    std::vector<BenchScene> scenes;
    if (!load_cases(o, &scenes, error)) return false;
    CsvFile csv;
    if (!csv.open(o.out_dir + "/accuracy.csv",
                  {"scene", "truth", "width", "height", "series", "method", "setting", "quads", "status", "iou",
                   "error", "max_distance_px", "wrong_px", "truth_lit", "cpu_us", "lightmap_ms", "frame_ms"},
                  error))
        return false;
    const GlCaps caps = query_gl_caps();
    LightmapPass lightmap;
    ViewPass view;
    if (!lightmap.init(caps, error) || !view.init(caps, error)) return false;
    const int fw = 1280, fh = 720;
    Target target;
    if (!make_target(fw, fh, &target, error)) return false;
    const int cpu_reps = o.quick ? 5 : 41, gl_reps = o.quick ? 3 : 7, frame_reps = o.quick ? 3 : 5;
    const std::vector<MethodPoint> points = method_points(o.quick);
    for (const BenchScene& b : scenes) {
        Image image;
        PanoramaTexture pano;
        if (!load_image(b.scene.panorama.image, ImageLoadOptions{}, &image, error)) return false;
        if (!upload_panorama(image, caps, effective_max_texture_size(caps, 0), &pano, error)) return false;
        Camera cam;
        cam.yaw_deg = patch_yaw(b);
        cam.pitch_deg = -10;
        cam = clamp_camera(b.scene.panorama.frame, cam, double(fw) / fh);
        const Light light = b.scene.light;
        DistanceCache cache;
        std::fprintf(stderr, "accuracy: %s (%dx%d)\n", b.name.c_str(), b.width, b.height);
        for (const MethodPoint& m : points) {
            const Highlight h = compute_highlight(b.scene, light, m.method, b.width, b.height, m.tess);
            const std::string status = m.method == Method::exact ? "ok" : check_quads(h, b.width, b.height);
            int k = 0;
            const double cpu_us = median_us(
                [&] {
                    const Highlight hh =
                        compute_highlight(b.scene, nudged_light(light, ++k), m.method, b.width, b.height, m.tess);
                    if (hh.pieces.size() > 1000000) std::fprintf(stderr, "?");
                },
                cpu_reps, cpu_reps * 4, 0.15);
            LightmapOptions lo;
            lo.method = m.method;
            lo.tess = m.tess;
            lo.mask = true;
            std::vector<unsigned char> mask;
            int channels = 0;
            if (!lightmap.update(b.scene, light, lo, b.width, b.height, nullptr, error)) return false;
            if (!lightmap.read_back(&mask, &channels, error)) return false;
            if (channels != 1) {
                *error = "light map mask read back with " + std::to_string(channels) + " channels";
                return false;
            }
            const MaskScore s = score_mask(b.truth, mask, b.width, b.height, &cache);
            lo.mask = false;
            const double lightmap_us = median_us(
                [&] {
                    std::string e;
                    lightmap.update(b.scene, nudged_light(light, ++k), lo, b.width, b.height, nullptr, &e);
                    gl_finish();
                },
                gl_reps, gl_reps, 0.0);
            const CompositeOptions composite;
            const double frame_us = median_us(
                [&] {
                    std::string e;
                    lightmap.update(b.scene, nudged_light(light, ++k), lo, b.width, b.height, nullptr, &e);
                    view.draw(pano, b.scene.panorama.frame, cam, target.fbo, fw, fh, &lightmap.layer(), composite, &e);
                    gl_finish();
                },
                frame_reps, frame_reps, 0.0);
            std::fprintf(stderr, "  %s %g: quads %d, 1-IoU %.3g, cpu %.0f us, lightmap %.2f ms, frame %.2f ms\n",
                         m.series.c_str(), m.setting, h.quad_count(), 1.0 - s.iou, cpu_us, lightmap_us / 1000,
                         frame_us / 1000);
            csv.row({b.name, b.truth_kind, fmt(b.width), fmt(b.height), m.series, method_name(m.method), fmt(m.setting),
                     fmt(h.quad_count()), status, fmt(s.iou), fmt(1.0 - s.iou), fmt(s.max_distance), fmt(s.wrong),
                     fmt(s.truth_lit), fmt(cpu_us), fmt(lightmap_us / 1000.0), fmt(frame_us / 1000.0)});
        }
        destroy_panorama(&pano);
    }
    destroy_target(&target);
    return true;
}

} // namespace pl::bench
