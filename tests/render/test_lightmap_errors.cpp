// test_lightmap_errors.cpp: a light map that cannot be drawn keeps the last good one on screen,
// is counted for the trace (lightmap_errors) and logged once per change of error, not per frame.
#include <gtest/gtest.h>
#include <cmath>
#include <string>
#include "app/frame_renderer.h"
#include "app/trace.h"
#include "gl_fixture.h"

namespace pl::test {
namespace {

int count_of(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

TEST(LightmapErrors, CountedAndLoggedOncePerChange) {
    ASSERT_TRUE(gl_display());
    Scene scene;
    std::string error;
    ASSERT_TRUE(load_scene(std::string(PANOLIGHT_SOURCE_DIR) + "/content/brick_room/scene.toml", &scene, &error))
        << error;
    // A round window of 40 corners in the wall z = 2: more edges than the exact shader's planes.
    const Scene good = scene;
    Window round;
    for (int i = 0; i < 40; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / 40;
        round.corners.push_back({0.5 * std::cos(a), 0.5 * std::sin(a), 2.0});
    }
    round.face = Face::z_max;
    scene.windows = {round};
    FrameRendererPtr r = frame_renderer_create(scene, Method::exact, &error);
    ASSERT_TRUE(r) << error;
    testing::internal::CaptureStderr();
    Light light = scene.light;
    for (int i = 0; i < 5; ++i) {
        light.azimuth_deg += 1.0;
        frame_renderer_set_light(r.get(), light);
    }
    const std::string log = testing::internal::GetCapturedStderr();
    EXPECT_EQ(frame_renderer_lightmap_errors(r.get()), 5);
    EXPECT_EQ(count_of(log, "light map: exact method: window 0 has 40 edges"), 1) << log;
    // The trace carries the count.
    TraceRecord rec;
    rec.lightmap_errors = frame_renderer_lightmap_errors(r.get());
    EXPECT_NE(trace_line(rec).find("\"lightmap_errors\":5"), std::string::npos) << trace_line(rec);

    // The bundled window draws: no new errors.
    FrameRendererPtr ok = frame_renderer_create(good, Method::exact, &error);
    ASSERT_TRUE(ok) << error;
    frame_renderer_set_light(ok.get(), good.light);
    EXPECT_EQ(frame_renderer_lightmap_errors(ok.get()), 0);
}

} // namespace
} // namespace pl::test
