// cmd_bench.cpp: `panolight bench render` times, in one run, at 1280x720 and 1920x1080 (headless
// FBO): a bare fullscreen textured blit of the same size, the view alone, the view with the sun
// patch, and the full frame (view turning and sun relit every frame), and prints the medians and
// each row's median ratio to the blit (aims: view <= 1.3 x blit, full frame <= 1.5 x); with
// --probes also the view with one part of its per-pixel work left out (render/view_pass.h's
// ViewProbe), which says where its time goes, and the light-map redraw with no quad drawn
// (its fixed part: the highlight, the clear, the binds and the flush). Every draw ends in glFinish, so the time is the
// GPU's, not the command queue's. --bgra draws both into a BGRA8 framebuffer (the kiosk's XRGB8888
// scanout; llvmpipe 22's linear path takes only B8G8R8A8/X8 targets), the blit from a BGRA8 source.
#include <CLI/CLI.hpp>
#include <GLES2/gl2.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include "app/command.h"
#include "display/display.h"
#include "render/blit_pass.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "base/units.h"

namespace pl {
namespace {

struct BenchArgs {
    std::string what = "render", image, scene = "content/brick_room/scene.toml";
    bool synthetic = false, probes = false, bgra = false;
    int frames = 40;
    std::string view = "-30,-12,70"; // where the view rows' turn starts, its pitch and fov
};

struct Target {
    GLuint texture = 0, fbo = 0;
};
// GL_EXT_texture_format_BGRA8888's format: what a kiosk's XRGB8888 scanout holds in memory.
constexpr GLenum kBgra = 0x80E1; // GL_BGRA_EXT

Target make_target(int w, int h, GLenum format) {
    Target t;
    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), w, h, 0, format, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
    return t;
}

GLuint make_blit_source(int w, int h, GLenum format) {
    std::vector<unsigned char> px(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<unsigned char>((i * 2654435761u) >> 24);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), w, h, 0, format, GL_UNSIGNED_BYTE, px.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// Each row's draw, timed to glFinish. Rows are timed in turn, round after round, so that a burst
// of load from elsewhere on a shared machine hits all of them alike; each ratio is the median
// of the per-round ratios to the blit of the same round.
struct Row {
    const char* name;
    std::function<void(int)> draw;
    std::vector<double> ms, ratio;
};

void time_rows(int frames, std::vector<Row>* rows) {
    for (int i = 0; i < 3; ++i)
        for (Row& r : *rows) r.draw(i);
    glFinish();
    for (int i = 0; i < frames; ++i) {
        for (Row& r : *rows) {
            const auto t0 = std::chrono::steady_clock::now();
            r.draw(i);
            glFinish();
            r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        for (Row& r : *rows) r.ratio.push_back(r.ms.back() / rows->front().ms.back());
    }
}

// Resident memory now, in MB: `key` of /proc/self/status (VmRSS, RssAnon, RssFile).
double rss_mb(const char* key = "VmRSS") {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0;
    char line[256];
    double kb = 0;
    const std::string format = std::string(key) + ": %lf kB";
    while (std::fgets(line, sizeof line, f))
        if (std::sscanf(line, format.c_str(), &kb) == 1) break;
    std::fclose(f);
    return kb / 1024.0;
}

std::string load_average() {
    std::FILE* f = std::fopen("/proc/loadavg", "r");
    char buf[128] = {0};
    if (f) {
        if (!std::fgets(buf, sizeof buf, f)) buf[0] = 0;
        std::fclose(f);
    }
    std::string s(buf);
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s.empty() ? "?" : s;
}

// An 8192 x 2048 cylindrical test pattern (square pixels at the horizon): minified at these
// sizes, so it times the trilinear path.
Image synthetic_panorama() {
    Image pano;
    pano.width = 8192;
    pano.height = 2048;
    pano.rgba.resize(size_t(pano.width) * pano.height * 4);
    for (int j = 0; j < pano.height; ++j)
        for (int i = 0; i < pano.width; ++i) {
            unsigned char* p = &pano.rgba[(size_t(j) * pano.width + i) * 4];
            p[0] = static_cast<unsigned char>(i * 7 + j);
            p[1] = static_cast<unsigned char>(((i / 16 + j / 16) & 1) * 160 + 40);
            p[2] = static_cast<unsigned char>(j / 8);
            p[3] = 255;
        }
    return pano;
}

bool load_bench_panorama(const BenchArgs& a, PanoramaRenderer* renderer, Scene* scene, std::string* source,
                         std::string* error) {
    if (a.synthetic || !a.image.empty()) {
        PanoramaFrame frame;
        frame.projection = Projection::cylindrical;
        frame.top = kPi / 4;
        frame.bottom = -frame.top;
        *source = a.synthetic ? "synthetic 8192x2048 cylindrical" : a.image + " (cylindrical, top pi/4)";
        return a.synthetic ? renderer->load_panorama(synthetic_panorama(), frame, error)
                           : renderer->load_panorama_file(a.image, frame, error);
    }
    if (!load_scene(a.scene, scene, error) || !renderer->load_scene(*scene, error)) return false;
    *source = a.scene + " (" + std::to_string(renderer->panorama().width) + "x" +
              std::to_string(renderer->panorama().height) + ")";
    return true;
}

int run_bench(const BenchArgs& a) {
    if (a.what != "render") {
        std::fprintf(stderr, "bench: unknown benchmark '%s' (render)\n", a.what.c_str());
        return exit_usage;
    }
    if (a.frames < 1) {
        std::fprintf(stderr, "bench: --frames %d: at least 1\n", a.frames);
        return exit_usage;
    }
    double view0[3] = {0, 0, 0};
    if (!parse_doubles(a.view, 3, view0) || view0[2] < 1 || view0[2] > 150) {
        std::fprintf(stderr, "bench: --view '%s': expected YAW,PITCH,FOV in degrees (fov 1 to 150)\n", a.view.c_str());
        return exit_usage;
    }
    DisplayOptions dopt;
    dopt.backend = "headless";
    dopt.width = 64;
    dopt.height = 64;
    std::string error;
    std::unique_ptr<Display> display = open_display(dopt, &error);
    if (!display) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    const double rss_display = rss_mb(), rss_display_file = rss_mb("RssFile");
    PanoramaRenderer renderer;
    Scene scene;
    std::string source;
    if (!renderer.init(RendererOptions{}, &error)) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    const double rss_init = rss_mb();
    if (!load_bench_panorama(a, &renderer, &scene, &source, &error)) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    const double rss_pano = rss_mb();
    const bool lit = a.image.empty() && !a.synthetic;
    BlitPass blit;
    if (!blit.init(renderer.caps(), &error)) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    std::printf("bench render: %s, %s; panorama %s; %d rounds, glFinish after each draw; loadavg %s\n",
                renderer.caps().version.c_str(), renderer.caps().renderer.c_str(), source.c_str(), a.frames,
                load_average().c_str());
    std::printf("%-10s %-34s %10s %10s %8s\n", "size", "row", "median ms", "blit ms", "x blit");
    bool ok = true;
    std::string draw_error;
    for (const std::pair<int, int>& size : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
        // Plain ints, not structured bindings: the lambdas below capture them, which clang
        // before 16 (Debian 12 has 14) rejects for bindings.
        const int w = size.first, h = size.second;
        const GLenum format = a.bgra ? kBgra : GLenum(GL_RGBA);
        const Target target = make_target(w, h, format);
        const GLuint src = make_blit_source(w, h, format);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            std::fprintf(stderr, "bench: --bgra: a BGRA8 framebuffer is not complete on this GL\n");
            return 1;
        }
        // The demo's work: the view turning (1 degree a frame, so every frame samples anew) over
        // the sunlit wall and floor ahead; in the full frame the sun moves every frame too.
        auto view = [&](int i) {
            const Camera asked{view0[0] + double(i % 60), view0[1], view0[2]};
            const Camera cam = clamp_camera(renderer.frame(), asked, double(w) / double(h));
            if (!renderer.draw(target.fbo, w, h, cam, &draw_error)) ok = false;
        };
        int last_sun = 1; // the still-sun row shows the light the full frame drew last: no redraw
        auto sun = [&](int i) {
            Light l = scene.light;
            l.azimuth_deg += 0.25 * double(i % 40) + 0.001 * double(i / 1000);
            if (!renderer.set_light(l, &draw_error)) ok = false;
        };
        std::vector<Row> rows;
        rows.push_back({"bare blit (same size)", [&](int) { blit.draw(src, target.fbo, w, h); }, {}, {}});
        rows.push_back({"view, photo only", [&](int i) {
                            renderer.set_light(std::nullopt, &draw_error);
                            view(i);
                        }, {}, {}});
        // Where the view's time goes: the photo-only view with one part of its per-pixel work left
        // out (wrong pictures, timed only); a row's gap to "view, photo only" is that part. Before
        // the lit rows, so that the mesh line below still describes the full frame's last view.
        auto probe = [&](ViewProbe p) {
            return [&, p](int i) {
                renderer.set_light(std::nullopt, &draw_error);
                renderer.set_view_probe(p);
                view(i);
                renderer.set_view_probe(ViewProbe::none);
            };
        };
        if (a.probes) {
            rows.push_back({"probe: view, bilinear everywhere", probe(ViewProbe::bilinear_everywhere), {}, {}});
            rows.push_back({"probe: view, no row correction", probe(ViewProbe::no_row_correction), {}, {}});
            rows.push_back({"probe: view, no texture fetch", probe(ViewProbe::no_texture), {}, {}});
            rows.push_back({"probe: view, row terms interpolated", probe(ViewProbe::interpolated_terms), {}, {}});
            rows.push_back({"probe: view, trilinear per row span", probe(ViewProbe::span_trilinear), {}, {}});
            rows.push_back({"probe: view as in the fourth round", probe(ViewProbe::round4), {}, {}});
            rows.push_back({"probe: view, off-screen cells kept", probe(ViewProbe::no_cull), {}, {}});
            rows.push_back({"probe: view, row term kept", probe(ViewProbe::rows_kept), {}, {}});
            rows.push_back({"probe: view, 64 columns a turn", probe(ViewProbe::columns_64), {}, {}});
        }
        if (lit) {
            rows.push_back({"view + sun patch (still sun)", [&](int i) {
                                sun(last_sun);
                                view(i);
                            }, {}, {}});
            rows.push_back({"light map only (sun moving)", [&](int i) {
                                last_sun = i + 1;
                                sun(last_sun);
                            }, {}, {}});
            if (a.probes)
                rows.push_back({"probe: light map, no quads drawn", [&](int i) {
                                    renderer.set_lightmap_probe_no_quads(true);
                                    sun(i + 2001); // a light of its own: the other rows' maps stay right
                                    renderer.set_lightmap_probe_no_quads(false);
                                }, {}, {}});
            rows.push_back({"full frame: view turning, sun moving", [&](int i) {
                                last_sun = i + 1001;
                                sun(last_sun);
                                view(i);
                            }, {}, {}});
        }
        time_rows(a.frames, &rows);
        for (const Row& r : rows)
            std::printf("%4dx%-5d %-34s %10.2f %10.2f %8.2f\n", w, h, r.name, median(r.ms), median(rows.front().ms),
                        median(r.ratio));
        std::printf("%4dx%-5d mesh: %d vertices, %d triangles, %s (%d triangles trilinear)\n", w, h,
                    renderer.view().mesh_vertices(), renderer.view().mesh_triangles(),
                    renderer.view().bilinear_only() ? "bilinear" : "trilinear", renderer.view().trilinear_triangles());
        glDeleteFramebuffers(1, &target.fbo);
        glDeleteTextures(1, &target.texture);
        glDeleteTextures(1, &src);
        if (!ok) {
            std::fprintf(stderr, "bench: %s\n", draw_error.c_str());
            return exit_failure;
        }
    }
    // Where the resident memory goes (MB; the texture figures are computed from their sizes).
    const PanoramaTexture& pt = renderer.panorama();
    double texture = 0;
    for (const TextureTile& t : pt.tiles) texture += double(t.tex_width) * t.tex_height * 4 / 1048576.0;
    std::printf("memory (MB): process with EGL display %.1f (%.1f of it file-backed: libraries, LLVM); + renderer (shaders) %.1f; + panorama %.1f (texture %.1f, "
                "mip chain %.1f; decoded pixels freed after upload); + light map texture %.2f; after the frames %.1f (anonymous %.1f)\n",
                rss_display, rss_display_file, rss_init - rss_display, rss_pano - rss_init, texture,
                pt.mipmapped ? texture / 3.0 : 0.0, double(renderer.lightmap().texture_bytes()) / 1048576.0, rss_mb(), rss_mb("RssAnon"));
    std::printf("loadavg at the end: %s\n", load_average().c_str());
    return exit_ok;
}

CommandRun setup_bench(CLI::App& sub) {
    auto a = std::make_shared<BenchArgs>();
    sub.add_option("what", a->what, "Which benchmark: render (view pass vs bare blit)");
    sub.add_option("--frames", a->frames, "Frames per measurement (default 40)");
    sub.add_option("--scene", a->scene, "Scene to view and light (default: the bundled room, from the source tree)");
    sub.add_option("--image", a->image, "A panorama to view instead (cylindrical, top pi/4; no sun rows)");
    sub.add_option("--view", a->view,
                   "YAW,PITCH,FOV: the view rows turn 1 degree a frame from YAW at this pitch and fov (default -30,-12,70; "
                   "clamped as the player clamps it)");
    sub.add_flag("--synthetic", a->synthetic, "View a synthetic 8192x2048 instead (minified: trilinear; no sun rows)");
    sub.add_flag("--bgra", a->bgra,
                 "Blit and view into a BGRA8 framebuffer (the kiosk's XRGB8888 scanout) from a BGRA8 blit source");
    sub.add_flag("--probes", a->probes,
                 "Add probe rows: the view without trilinear bands, row correction or texture fetch (wrong pictures, timed only), "
                 "and drawn as in issue 12's fourth round (row terms interpolated, trilinear per row span: same-run baselines)");
    return [a]() { return run_bench(*a); };
}

} // namespace
PL_COMMAND("bench", "Benchmarks: `bench render` times the view and the full frame against a bare blit", setup_bench);
} // namespace pl
