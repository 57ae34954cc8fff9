// cmd_overlay.cpp: `panolight overlay` writes the whole panorama with the scene's model drawn over
// it (room edges, window outlines, horizon: geometry/overlay.h), so a booth operator sees at once
// which wall of the model is off the photo, and by how much.
//   panolight overlay --scene FILE --out FILE.png [--size WxH]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include "app/command.h"
#include "config/config.h" // error_at_key
#include "base/log.h"
#include "geometry/overlay.h"
#include "render/image_load.h"
#include "render/renderer.h" // parse_size
#include "scene/scene.h"

namespace pl {
namespace {

struct OverlayArgs {
    std::string scene, out, size;
    double line_px = 0.0;
};

// Bilinear resample of RGBA8 (the panorama wraps in x, so the seam columns blend across it).
std::vector<unsigned char> resample(const Image& in, int w, int h) {
    std::vector<unsigned char> out(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    for (int y = 0; y < h; ++y) {
        const double sy = std::clamp((y + 0.5) * in.height / h - 0.5, 0.0, in.height - 1.0);
        const int y0 = static_cast<int>(sy), y1 = std::min(y0 + 1, in.height - 1);
        const double fy = sy - y0;
        for (int x = 0; x < w; ++x) {
            double sx = (x + 0.5) * in.width / w - 0.5;
            if (sx < 0) sx += in.width;
            const int x0 = static_cast<int>(sx) % in.width, x1 = (x0 + 1) % in.width;
            const double fx = sx - std::floor(sx);
            for (int c = 0; c < 4; ++c) {
                auto at = [&](int xx, int yy) {
                    return double(in.rgba[(static_cast<size_t>(yy) * static_cast<size_t>(in.width) +
                                           static_cast<size_t>(xx)) * 4 + static_cast<size_t>(c)]);
                };
                const double v = (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) +
                                 (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
                out[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4 +
                    static_cast<size_t>(c)] = static_cast<unsigned char>(std::lround(v));
            }
        }
    }
    return out;
}

int run_overlay(const OverlayArgs& a) {
    Scene scene;
    std::string error;
    if (!load_scene(a.scene, &scene, &error)) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    Image image;
    if (!load_image(scene.panorama.image, {}, &image, &error)) {
        PL_ERROR("%s", error_at_key(scene.path, "panorama.image", scene.panorama.image, error).c_str());
        return exit_failure;
    }
    int w = image.width, h = image.height;
    if (!a.size.empty() && !parse_size(a.size, &w, &h)) {
        PL_ERROR("--size '%s': expected WxH", a.size.c_str());
        return exit_usage;
    }
    std::vector<unsigned char> rgba = (w == image.width && h == image.height) ? image.rgba : resample(image, w, h);
    const double line_px = a.line_px > 0 ? a.line_px : std::max(1.5, w / 2048.0);
    const std::vector<OverlayLine> lines = overlay_panorama_lines(scene, w, h);
    draw_overlay(lines, w, h, line_px, &rgba);
    if (!save_png(a.out, w, h, 4, rgba.data(), &error)) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    PL_INFO("overlay: wrote %s (%dx%d, %zu lines: room edges magenta, windows cyan, horizon yellow)", a.out.c_str(),
            w, h, lines.size());
    return exit_ok;
}

CommandRun setup_overlay(CLI::App& sub) {
    auto a = std::make_shared<OverlayArgs>();
    sub.add_option("--scene", a->scene, "Scene file (TOML)")->required();
    sub.add_option("--out", a->out, "Output PNG")->required();
    sub.add_option("--size", a->size, "Output WxH (default: the panorama's own size)");
    sub.add_option("--line-px", a->line_px, "Line width in pixels (default: 1.5, or width/2048 if wider)");
    return [a]() { return run_overlay(*a); };
}

} // namespace
PL_COMMAND("overlay", "Write the panorama with the scene's room, windows and horizon drawn over it", setup_overlay);
} // namespace pl
