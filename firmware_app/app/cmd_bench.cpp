// cmd_bench.cpp: `panolight bench render` times, in one run, the panorama view pass at
// 1280x720 and 1920x1080 (headless FBO) against a bare fullscreen textured blit of the same size
// and prints the median frame times and their ratio (the aim is view <= 1.3 x blit). Every
// frame ends in glFinish, so the time is the GPU's, not the command queue's.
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

namespace pl {
namespace {

struct BenchArgs {
    std::string what = "render", image;
    int frames = 40;
};

struct Target {
    GLuint texture = 0, fbo = 0;
};
Target make_target(int w, int h) {
    Target t;
    glGenTextures(1, &t.texture);
    glBindTexture(GL_TEXTURE_2D, t.texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
    return t;
}

GLuint make_blit_source(int w, int h) {
    std::vector<unsigned char> px(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<unsigned char>((i * 2654435761u) >> 24);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
}

// Median milliseconds of `frames` draws, each finished with glFinish.
double median_ms(int frames, const std::function<void(int)>& draw) {
    for (int i = 0; i < 5; ++i) draw(i);
    glFinish();
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        draw(i);
        glFinish();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    return ms[ms.size() / 2];
}

int run_bench(const BenchArgs& a) {
    if (a.what != "render") {
        std::fprintf(stderr, "bench: unknown benchmark '%s' (render)\n", a.what.c_str());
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
    PanoramaRenderer renderer;
    if (!renderer.init(RendererOptions{}, &error)) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    // An 8192 x 2048 cylindrical panorama (square pixels at the horizon), or the given image.
    PanoramaFrame frame;
    frame.projection = Projection::cylindrical;
    frame.top = 3.14159265358979323846 / 4;
    frame.bottom = -frame.top;
    bool ok = true;
    std::string source = a.image;
    if (!a.image.empty()) {
        ok = renderer.load_panorama_file(a.image, frame, &error);
    } else {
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
        source = "synthetic 8192x2048 cylindrical";
        ok = renderer.load_panorama(pano, frame, &error);
    }
    if (!ok) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    BlitPass blit;
    if (!blit.init(renderer.caps(), &error)) {
        std::fprintf(stderr, "bench: %s\n", error.c_str());
        return exit_failure;
    }
    std::printf("bench render: %s, %s; panorama %s; median of %d frames, glFinish each\n",
                renderer.caps().version.c_str(), renderer.caps().renderer.c_str(), source.c_str(), a.frames);
    std::printf("%-10s %12s %12s %8s\n", "size", "view ms", "blit ms", "ratio");
    for (const std::pair<int, int>& size : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
        // Plain ints, not structured bindings: the lambdas below capture them, which clang
        // before 16 (Debian 12 has 14) rejects for bindings.
        const int w = size.first, h = size.second;
        const Target target = make_target(w, h);
        const GLuint src = make_blit_source(w, h);
        std::string draw_error;
        const double view = median_ms(a.frames, [&](int i) {
            // A slow pan, so every frame samples a new part of the panorama.
            const Camera cam{double(i) * 1.5, 5.0, 60.0};
            if (!renderer.draw(target.fbo, w, h, cam, &draw_error)) ok = false;
        });
        const double bare = median_ms(a.frames, [&](int) { blit.draw(src, target.fbo, w, h); });
        std::printf("%4dx%-5d %12.2f %12.2f %8.2f\n", w, h, view, bare, view / bare);
        glDeleteFramebuffers(1, &target.fbo);
        glDeleteTextures(1, &target.texture);
        glDeleteTextures(1, &src);
        if (!ok) {
            std::fprintf(stderr, "bench: %s\n", draw_error.c_str());
            return exit_failure;
        }
    }
    return exit_ok;
}

CommandRun setup_bench(CLI::App& sub) {
    auto a = std::make_shared<BenchArgs>();
    sub.add_option("what", a->what, "Which benchmark: render (view pass vs bare blit)");
    sub.add_option("--frames", a->frames, "Frames per measurement (default 40)");
    sub.add_option("--image", a->image, "Panorama to view (default: a synthetic 8192x2048)");
    return [a]() { return run_bench(*a); };
}

} // namespace
PL_COMMAND("bench", "Benchmarks: `bench render` times the view pass against a bare blit", setup_bench);
} // namespace pl
