// test_lightmap.cpp: the light map through the real GLES path. Masks (exact and quads) against
// geometry's CPU oracle_mask() and the POV-Ray truth masks, on the truth scenes and on random
// scenes of both projections; the irradiance the exact map holds; nothing redrawn while the
// light stands still.
#include <gtest/gtest.h>
#include <GLES2/gl2.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include "../geometry/random_scene.h"
#include "gl_fixture.h"
#include "render/lightmap_pass.h"

namespace pl::test {
namespace {

struct Overlap {
    long long inter = 0, uni = 0;
    double iou() const { return uni == 0 ? 1.0 : double(inter) / double(uni); }
    void add(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
        for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
            const bool x = a[i] > 127, y = b[i] > 127;
            inter += x && y;
            uni += x || y;
        }
    }
};

std::vector<unsigned char> gl_mask(LightmapPass& pass, const Scene& scene, const Light& light, Method method,
                                   int width, int height) {
    LightmapOptions o;
    o.method = method;
    o.mask = true;
    std::string error;
    bool redrawn = false;
    EXPECT_TRUE(pass.update(scene, light, o, width, height, &redrawn, &error)) << error;
    std::vector<unsigned char> out;
    int channels = 0;
    EXPECT_TRUE(pass.read_back(&out, &channels, &error)) << error;
    EXPECT_EQ(channels, 1);
    return out;
}

LightmapPass& pass() {
    static LightmapPass p;
    static bool ready = false;
    if (!ready) {
        gl_display();
        std::string error;
        EXPECT_TRUE(p.init(query_gl_caps(), &error)) << error;
        ready = true;
    }
    return p;
}

TEST(LightmapMask, TruthScenesMatchOracleAndPovRay) {
    const std::filesystem::path dir = PANOLIGHT_TRUTH_DIR;
    ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
    Overlap exact_all, quads_all, truth_all;
    int cases = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::filesystem::path scene_file = entry.path() / "scene.toml";
        if (!std::filesystem::exists(scene_file)) continue;
        Scene scene;
        std::string error;
        ASSERT_TRUE(load_scene(scene_file.string(), &scene, &error)) << error;
        Image truth;
        ASSERT_TRUE(load_image((entry.path() / "mask.png").string(), {}, &truth, &error)) << error;
        std::vector<unsigned char> truth_mask(size_t(truth.width) * truth.height);
        for (size_t i = 0; i < truth_mask.size(); ++i) truth_mask[i] = truth.rgba[i * 4];
        const std::vector<unsigned char> oracle = oracle_mask(scene, scene.light, truth.width, truth.height);
        const auto exact = gl_mask(pass(), scene, scene.light, Method::exact, truth.width, truth.height);
        const auto quads = gl_mask(pass(), scene, scene.light, Method::quads, truth.width, truth.height);
        Overlap e, q, t;
        e.add(exact, oracle);
        q.add(quads, oracle);
        t.add(exact, truth_mask);
        std::printf("truth %-12s exact/oracle IoU %.6f  quads/oracle %.6f  exact/POV-Ray %.6f\n",
                    entry.path().filename().c_str(), e.iou(), q.iou(), t.iou());
        EXPECT_GE(e.iou(), 0.999) << entry.path();
        EXPECT_GE(q.iou(), 0.995) << entry.path();
        EXPECT_GE(t.iou(), 0.999) << entry.path();
        exact_all.add(exact, oracle);
        quads_all.add(quads, oracle);
        truth_all.add(exact, truth_mask);
        ++cases;
    }
    EXPECT_EQ(cases, 9);
    std::printf("truth all: exact %.6f quads %.6f exact/POV-Ray %.6f\n", exact_all.iou(), quads_all.iou(),
                truth_all.iou());
}

TEST(LightmapMask, RandomScenesMatchOracle) {
    Overlap exact_all, quads_all;
    double worst_exact = 1, worst_quads = 1;
    for (uint32_t seed = 1; seed <= 60; ++seed) {
        const RandomCase c = random_case(seed);
        const auto oracle = oracle_mask(c.scene, c.light, c.width, c.height);
        const auto exact = gl_mask(pass(), c.scene, c.light, Method::exact, c.width, c.height);
        const auto quads = gl_mask(pass(), c.scene, c.light, Method::quads, c.width, c.height);
        Overlap e, q;
        e.add(exact, oracle);
        q.add(quads, oracle);
        exact_all.add(exact, oracle);
        quads_all.add(quads, oracle);
        if (e.uni >= 2000) worst_exact = std::min(worst_exact, e.iou());
        if (q.uni >= 2000) worst_quads = std::min(worst_quads, q.iou());
    }
    std::printf("random (60 scenes): exact IoU %.6f (worst %.6f), quads IoU %.6f (worst %.6f)\n", exact_all.iou(),
                worst_exact, quads_all.iou(), worst_quads);
    EXPECT_GE(exact_all.iou(), 0.999);
    EXPECT_GE(quads_all.iou(), 0.995);
    EXPECT_GE(worst_exact, 0.995);
}

TEST(LightmapPass, RedrawsOnlyWhenTheLightMoves) {
    const RandomCase c = random_case(7);
    LightmapOptions o;
    o.method = Method::quads;
    std::string error;
    bool redrawn = false;
    const int before = pass().redraw_count();
    ASSERT_TRUE(pass().update(c.scene, c.light, o, 256, 64, &redrawn, &error)) << error;
    EXPECT_TRUE(redrawn);
    ASSERT_TRUE(pass().update(c.scene, c.light, o, 256, 64, &redrawn, &error)) << error;
    EXPECT_FALSE(redrawn);
    Light moved = c.light;
    moved.azimuth_deg += 0.5;
    moved.position.x += 0.01;
    ASSERT_TRUE(pass().update(c.scene, moved, o, 256, 64, &redrawn, &error)) << error;
    EXPECT_TRUE(redrawn);
    EXPECT_EQ(pass().redraw_count(), before + 2);
}

// The exact map holds the cosine of incidence: the straight truth case's patch is on the wall
// z = +2, whose inward normal is -z.
TEST(LightmapPass, ExactIrradianceIsTheCosineOfIncidence) {
    Scene scene;
    std::string error;
    ASSERT_TRUE(load_scene(std::string(PANOLIGHT_TRUTH_DIR) + "/straight/scene.toml", &scene, &error)) << error;
    LightmapOptions o;
    o.method = Method::exact;
    ASSERT_TRUE(pass().update(scene, scene.light, o, 512, 128, nullptr, &error)) << error;
    std::vector<unsigned char> rgb;
    int channels = 0;
    ASSERT_TRUE(pass().read_back(&rgb, &channels, &error)) << error;
    ASSERT_EQ(channels, 3);
    const auto mask = oracle_mask(scene, scene.light, 512, 128);
    const glm::dvec3 to_sun = sun_direction(scene.light.azimuth_deg, scene.light.elevation_deg);
    const double expected = std::max(0.0, -to_sun.z) * 255.0;
    int lit = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (mask[i]) {
            ++lit;
            EXPECT_NEAR(double(rgb[i * 3]), expected, 2.0);
        } else {
            EXPECT_EQ(int(rgb[i * 3]), 0);
        }
    }
    EXPECT_GT(lit, 100);
}

} // namespace
} // namespace pl::test
