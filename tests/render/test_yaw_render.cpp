// test_yaw_render.cpp: panorama.yaw_deg through the real GLES path. A panorama rolled by s columns
// with yaw = s * 360 / W shows the same view as the unrolled one with yaw 0 (the camera stays in the
// scene frame), and the light map of a turned scene (exact and quads) matches the CPU oracle,
// which turns its texel rays by the same yaw.
#include <gtest/gtest.h>
#include <cstdio>
#include "../geometry/random_scene.h"
#include "gl_fixture.h"
#include "render/lightmap_pass.h"

namespace pl::test {
namespace {

TEST(YawRender, RolledPanoramaWithItsYawShowsTheSameView) {
    gl_display();
    const Image pano = test_panorama(512, 256);
    for (Projection p : {Projection::equirectangular, Projection::cylindrical}) {
        PanoramaFrame f0;
        f0.projection = p;
        for (int s : {64, -100, 37}) {
            PanoramaFrame f = f0;
            f.yaw_deg = 360.0 * s / 512;
            const Image rolled = roll_columns(pano, (s + 512) % 512);
            for (const Camera cam : {Camera{0, 0, 60}, Camera{170, -10, 50}, Camera{-95, 20, 40}}) {
                const Image a = gl_view(pano, f0, cam, 160, 120);
                const Image b = gl_view(rolled, f, cam, 160, 120);
                EXPECT_LE(max_difference(a, b), 3) << "shift " << s << " yaw " << cam.yaw_deg;
                // Tiled (the tiles a view needs are chosen through the turned projection too).
                const Image t = gl_view(rolled, f, cam, 160, 120, 128);
                EXPECT_LE(max_difference(a, t), 3) << "tiled, shift " << s << " yaw " << cam.yaw_deg;
            }
        }
    }
}

TEST(YawRender, TurnedLightMapsMatchTheOracle) {
    gl_display(); // a context of its own: CTest runs each test alone
    static LightmapPass pass;
    std::string error;
    ASSERT_TRUE(pass.init(query_gl_caps(), &error)) << error;
    long long inter_e = 0, uni_e = 0, inter_q = 0, uni_q = 0;
    for (uint32_t seed = 1; seed <= 30; ++seed) {
        RandomCase c = random_case(seed);
        c.scene.panorama.frame.yaw_deg = -170.0 + 11.3 * seed; // not a whole number of columns
        const std::vector<unsigned char> oracle = oracle_mask(c.scene, c.light, c.width, c.height);
        for (Method m : {Method::exact, Method::quads}) {
            LightmapOptions o;
            o.method = m;
            o.mask = true;
            bool redrawn = false;
            ASSERT_TRUE(pass.update(c.scene, c.light, o, c.width, c.height, &redrawn, &error)) << error;
            std::vector<unsigned char> mask;
            int channels = 0;
            ASSERT_TRUE(pass.read_back(&mask, &channels, &error)) << error;
            ASSERT_EQ(mask.size(), oracle.size());
            long long inter = 0, uni = 0;
            for (size_t i = 0; i < mask.size(); ++i) {
                inter += mask[i] > 127 && oracle[i] > 127;
                uni += mask[i] > 127 || oracle[i] > 127;
            }
            (m == Method::exact ? inter_e : inter_q) += inter;
            (m == Method::exact ? uni_e : uni_q) += uni;
        }
    }
    const double iou_e = uni_e ? double(inter_e) / double(uni_e) : 1.0, iou_q = uni_q ? double(inter_q) / double(uni_q) : 1.0;
    std::printf("turned scenes (30): exact IoU %.6f, quads IoU %.6f\n", iou_e, iou_q);
    EXPECT_GT(uni_e, 10000);
    EXPECT_GE(iou_e, 0.999);
    EXPECT_GE(iou_q, 0.995);
}

} // namespace
} // namespace pl::test
