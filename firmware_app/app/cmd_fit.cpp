// cmd_fit.cpp: `panolight fit` turns pixels marked on a panorama (a points file, the contract in
// docs/scene-format.md) into a scene file: the box, its yaw, the ceiling and the windows by least
// squares (geometry/fit.h). Prints every point's residual in pixels; points that no room fits
// are an error naming the worst one.
//   panolight fit POINTS.toml --out scene.toml [--max-residual-px 3]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include "app/command.h"
#include "base/log.h"
#include "geometry/fit.h"
#include "render/image_load.h"

namespace pl {
namespace {

struct FitArgs {
    std::string points, out;
    double max_residual_px = 3.0;
};

bool read_text(const std::string& path, std::string* text, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = path + ": cannot open points file";
        return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    *text = ss.str();
    return true;
}

void print_residuals(const FitResult& r) {
    std::printf("%-28s %22s %22s %9s\n", "point", "marked (px)", "fitted (px)", "residual");
    for (size_t i = 0; i < r.residuals.size(); ++i) {
        const FitResidual& p = r.residuals[i];
        std::printf("%-28s %10.2f, %10.2f %10.2f, %10.2f %7.2f px%s\n", p.key.c_str(), p.marked.x, p.marked.y,
                    p.fitted.x, p.fitted.y, p.px, int(i) == r.worst ? "  (worst)" : "");
    }
}

// The image path as the scene file will name it: relative to the scene's folder when possible.
std::string image_for(const std::string& image, const std::string& out) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::absolute(std::filesystem::path(out), ec).parent_path();
    const std::filesystem::path img = std::filesystem::absolute(image, ec);
    const std::filesystem::path rel = std::filesystem::relative(img, dir, ec);
    return ec || rel.empty() ? img.string() : rel.generic_string();
}

int run_fit(const FitArgs& a) {
    if (!(a.max_residual_px > 0)) {
        PL_ERROR("--max-residual-px must be > 0");
        return exit_usage;
    }
    std::string text, error;
    FitInput in;
    if (!read_text(a.points, &text, &error) || !parse_fit_points(text, a.points, &in, &error)) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    Image image;
    if (!load_image(in.image, {}, &image, &error)) {
        PL_ERROR("%s:%u: key 'fit.image': %s", a.points.c_str(), in.image_line, error.c_str());
        return exit_failure;
    }
    in.width = image.width;
    in.height = image.height;
    FitOptions opt;
    opt.max_residual_px = a.max_residual_px;
    FitResult r;
    const bool ok = fit_room(in, opt, &r, &error);
    if (!r.residuals.empty()) print_residuals(r);
    if (!ok) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    const Room& room = r.scene.room;
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "fitted by panolight fit from %s: yaw %.3f deg, %.3f x %.3f x %.3f m, max residual %.2f px, "
                  "rms %.2f px",
                  std::filesystem::path(a.points).filename().c_str(), r.scene.panorama.frame.yaw_deg,
                  room.max.x - room.min.x, room.max.y - room.min.y, room.max.z - room.min.z,
                  r.residuals[static_cast<size_t>(r.worst)].px, r.rms_px);
    const std::string toml = fit_scene_toml(r, image_for(in.image, a.out), summary);
    Scene check; // the scene must load as written
    if (!parse_scene(toml, a.out, &check, &error, false)) {
        PL_ERROR("fit: the fitted scene does not load: %s", error.c_str());
        return exit_failure;
    }
    std::ofstream out(a.out, std::ios::binary | std::ios::trunc);
    out << toml;
    out.close();
    if (!out) {
        PL_ERROR("%s: cannot write the scene file", a.out.c_str());
        return exit_failure;
    }
    std::printf("%s\n", summary);
    PL_INFO("fit: wrote %s", a.out.c_str());
    return exit_ok;
}

CommandRun setup_fit(CLI::App& sub) {
    auto a = std::make_shared<FitArgs>();
    sub.add_option("points", a->points, "Points file (TOML, [fit]; see docs/scene-format.md)")->required();
    sub.add_option("--out", a->out, "Scene file to write")->required();
    sub.add_option("--max-residual-px", a->max_residual_px, "Refuse a fit with a point further off (default 3)");
    return [a]() { return run_fit(*a); };
}

} // namespace
PL_COMMAND("fit", "Fit the room box, its yaw, the ceiling and the windows to points marked on a panorama", setup_fit);
} // namespace pl
