// fuzz_fit.cpp: libFuzzer target for `panolight fit`'s points files and solver: parse_fit_points,
// then (for a 4096 x 2048 image) fit_room. Properties: never crashes or hangs; a rejection is one
// line naming the file; an accepted fit has finite numbers, residuals within the bound, and the
// scene text it writes loads through the scene loader.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "geometry/fit.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::string path = "fuzz/points.toml";
    pl::FitInput in;
    std::string error;
    if (!pl::parse_fit_points(text, path, &in, &error)) {
        pl::fuzz::check_error_line(error, path);
        return 0;
    }
    in.width = 4096;
    in.height = in.frame.projection == pl::Projection::cylindrical ? 1956 : 2048;
    pl::FitResult r;
    if (!pl::fit_room(in, {}, &r, &error)) {
        pl::fuzz::check_error_line(error, path);
        return 0;
    }
    if (!std::isfinite(r.scene.panorama.frame.yaw_deg) || !std::isfinite(r.rms_px)) pl::fuzz::fail("non-finite fit", text);
    for (const pl::FitResidual& p : r.residuals)
        if (!(p.px <= 3.0)) pl::fuzz::fail("accepted a residual over the bound", text);
    pl::Scene check;
    if (!pl::parse_scene(pl::fit_scene_toml(r, "room.jpg", "fuzz"), "fuzz/fitted.toml", &check, &error, false))
        pl::fuzz::fail(("the fitted scene does not load: " + error).c_str(), text);
    return 0;
}
