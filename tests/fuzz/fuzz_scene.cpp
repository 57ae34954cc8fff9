// fuzz_scene.cpp: libFuzzer target for the scene TOML loader and validator (parse_scene with
// check_image = false). Properties: never crashes; a rejection is one line naming the file; an
// accepted scene holds only finite numbers (NaN and inf must be rejected) and a sane room.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "scene/scene.h"

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::string path = "fuzz/scene.toml";
    pl::Scene scene;
    std::string error;
    if (!pl::parse_scene(text, path, &scene, &error, /*check_image=*/false)) {
        pl::fuzz::check_error_line(error, path);
        return 0;
    }
    if (!finite(scene.room.min) || !finite(scene.room.max)) pl::fuzz::fail("accepted a non-finite room", text);
    if (!(scene.room.min.x < scene.room.max.x && scene.room.min.y < scene.room.max.y &&
          scene.room.min.z < scene.room.max.z))
        pl::fuzz::fail("accepted an empty room", text);
    for (const pl::Window& w : scene.windows) {
        if (w.corners.size() < 3) pl::fuzz::fail("accepted a window with fewer than 3 corners", text);
        for (const glm::dvec3& c : w.corners)
            if (!finite(c)) pl::fuzz::fail("accepted a non-finite window corner", text);
    }
    if (!std::isfinite(scene.light.azimuth_deg) || !std::isfinite(scene.light.elevation_deg) ||
        !finite(scene.light.position))
        pl::fuzz::fail("accepted a non-finite light", text);
    return 0;
}
