// test_yaw.cpp: panorama.yaw_deg, the scene-frame azimuth of the image's centre column. A panorama
// turned by yaw shows the same room: its masks are the yaw-0 masks moved by yaw/360 * W columns,
// for the oracle, the quads method (whose quads are cut at the moved seam) and the paper method.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <random>
#include "geometry/highlight.h"
#include "scene/projection.h"
#include "geometry/raster.h"
#include "random_scene.h"
#include "truth.h"

namespace pl {
namespace {

// mask shifted so that out(i, j) = in((i + s) mod W, j).
// Each row is two copies: out[0, w - r) = in[r, w) and out[w - r, w) = in[0, r), r = s mod w.
std::vector<unsigned char> shifted(const std::vector<unsigned char>& in, int w, int h, int s) {
    std::vector<unsigned char> out(in.size());
    const size_t r = size_t((s % w + w) % w), W = size_t(w);
    for (size_t j = 0; j < size_t(h); ++j) {
        const unsigned char* src = in.data() + j * W;
        unsigned char* dst = out.data() + j * W;
        std::copy(src + r, src + W, dst);
        std::copy(src, src + r, dst + (W - r));
    }
    return out;
}

// The helpers work a row or eight texels at a time (for the sanitizer stages' time); they must
// give what the per-texel definitions give, on sparse and dense masks of odd widths.
TEST(Yaw, MaskHelpersMatchTheirPerTexelDefinitions) {
    std::mt19937 rng(5);
    for (int round = 0; round < 40; ++round) {
        const int w = 1 + int(rng() % 70), h = 1 + int(rng() % 9);
        const unsigned density = 1 + unsigned(rng() % 100); // percent lit
        std::vector<unsigned char> a(size_t(w * h)), b(size_t(w * h));
        for (size_t k = 0; k < a.size(); ++k) {
            a[k] = rng() % 100 < density ? 255 : 0;
            b[k] = rng() % 100 < density ? (rng() % 2 ? 255 : 1) : 0;
        }
        int64_t both = 0, only_a = 0, only_b = 0, edges = 0;
        for (size_t k = 0; k < a.size(); ++k) {
            both += a[k] && b[k];
            only_a += a[k] && !b[k];
            only_b += !a[k] && b[k];
        }
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                auto lit = [&](int x, int y) { return a[size_t(y * w + x)] != 0; };
                edges += lit(i, j) && (!lit((i + 1) % w, j) || !lit((i + w - 1) % w, j) || (j > 0 && !lit(i, j - 1)) ||
                                       (j + 1 < h && !lit(i, j + 1)));
            }
        const test::MaskCompare c = test::compare_masks(a, b);
        EXPECT_EQ(c.both, both);
        EXPECT_EQ(c.only_a, only_a);
        EXPECT_EQ(c.only_b, only_b);
        EXPECT_EQ(test::edge_texels(a, w, h), edges);
        for (int s : {0, 1, -1, w / 2, -w, w + 3, -2 * w - 5}) {
            const std::vector<unsigned char> out = shifted(a, w, h, s);
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i)
                    ASSERT_EQ(out[size_t(j * w + i)], a[size_t(j * w + ((i + s) % w + w) % w)]) << "shift " << s;
        }
    }
}

TEST(Yaw, ProjectionTurnsTheImageNotTheRoom) {
    for (Projection p : {Projection::cylindrical, Projection::equirectangular}) {
        PanoramaFrame f{p, 1.5, -1.5, 30.0};
        // The image's centre column looks at scene azimuth 30.
        const glm::dvec3 d = uv_to_direction(f, {0.5, 0.5});
        EXPECT_NEAR(azimuth_of(d) * 180.0 / std::numbers::pi, 30.0, 1e-12);
        const glm::dvec2 uv = direction_to_uv(f, {std::sin(0.5), 0.1, -std::cos(0.5)});
        EXPECT_NEAR(uv.x, 0.5 + (0.5 * 180.0 / std::numbers::pi - 30.0) / 360.0, 1e-12);
        for (double u : {0.01, 0.3, 0.77, 0.99}) {
            const glm::dvec2 back = direction_to_uv(f, uv_to_direction(f, {u, 0.4}));
            EXPECT_NEAR(back.x, u, 1e-12);
            EXPECT_NEAR(back.y, 0.4, 1e-12);
        }
    }
    EXPECT_EQ(rotate_azimuth({0.3, 0.2, -0.7}, 0.0), glm::dvec3(0.3, 0.2, -0.7)); // exactly the identity
}

TEST(Yaw, SceneKey) {
    const std::string base = "[panorama]\nimage = \"r.jpg\"\nprojection = \"equirectangular\"\n";
    const std::string rest = "[room]\nmin = [-2.0, -1.5, -2.0]\nmax = [2.0, 1.0, 2.0]\n[[window]]\n"
                             "corners = [[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]\n";
    Scene s;
    std::string err;
    ASSERT_TRUE(parse_scene(base + rest, "s.toml", &s, &err, false)) << err;
    EXPECT_EQ(s.panorama.frame.yaw_deg, 0.0);
    ASSERT_TRUE(parse_scene(base + "yaw_deg = -12.5\n" + rest, "s.toml", &s, &err, false)) << err;
    EXPECT_EQ(s.panorama.frame.yaw_deg, -12.5);
    EXPECT_FALSE(parse_scene(base + "yaw_deg = \"left\"\n" + rest, "s.toml", &s, &err, false));
    EXPECT_EQ(err, "s.toml:4: key 'panorama.yaw_deg': must be a number, not a string");
    EXPECT_FALSE(parse_scene(base + "yaw_deg = 400\n" + rest, "s.toml", &s, &err, false));
    EXPECT_EQ(err, "s.toml:4: key 'panorama.yaw_deg': must be within [-360, 360] degrees (got 400)");
    EXPECT_FALSE(parse_scene(base + "yaw_deg = nan\n" + rest, "s.toml", &s, &err, false));
}

// Yaw a whole number of columns: every method's mask is the yaw-0 mask moved.
TEST(Yaw, MasksMoveByTheYaw) {
    int checked = 0;
    for (uint32_t seed = 1; seed <= 120; ++seed) {
        test::RandomCase c = test::random_case(seed);
        const int W = c.width, H = c.height;
        const std::vector<unsigned char> oracle0 = oracle_mask(c.scene, c.light, W, H);
        const std::vector<unsigned char> quads0 = rasterize_highlight(compute_highlight(c.scene, c.light, Method::quads, W, H), W, H);
        const std::vector<unsigned char> paper0 = rasterize_highlight(compute_highlight(c.scene, c.light, Method::paper, W, H), W, H);
        const int s = int(seed * 37 % unsigned(W)) - W / 2; // columns; negative too
        Scene turned = c.scene;
        turned.panorama.frame.yaw_deg = 360.0 * s / W;
        const std::vector<unsigned char> oracle = oracle_mask(turned, c.light, W, H);
        const Highlight hq = compute_highlight(turned, c.light, Method::quads, W, H);
        for (const HighlightPiece& p : hq.pieces)
            for (const PanoQuad& q : p.quads)
                for (const QuadVertex& v : q.v)
                    ASSERT_TRUE(v.px.x >= 0 && v.px.x <= W && v.px.y >= 0 && v.px.y <= H) << "seed " << seed;
        const std::vector<unsigned char> quads = rasterize_highlight(hq, W, H);
        const std::vector<unsigned char> paper = rasterize_highlight(compute_highlight(turned, c.light, Method::paper, W, H), W, H);
        // The oracle: the same texel rays up to rounding in the azimuth's last bits.
        const test::MaskCompare mo = test::compare_masks(oracle, shifted(oracle0, W, H, s));
        EXPECT_LE(mo.differ(), 2) << "seed " << seed;
        // quads: against the turned oracle as the quads test does, and against itself moved.
        const test::MaskCompare mqo = test::compare_masks(quads, oracle);
        EXPECT_LE(mqo.differ(), test::edge_texels(oracle, W, H) / 2 + 8) << "seed " << seed;
        const test::MaskCompare mq = test::compare_masks(quads, shifted(quads0, W, H, s));
        EXPECT_LE(mq.differ(), test::edge_texels(quads0, W, H) / 20 + 4) << "seed " << seed;
        const test::MaskCompare mp = test::compare_masks(paper, shifted(paper0, W, H, s));
        EXPECT_LE(mp.differ(), test::edge_texels(paper0, W, H) / 10 + 4) << "seed " << seed;
        checked += mo.both > 0;
    }
    EXPECT_GT(checked, 40); // most cases have a patch
}

} // namespace
} // namespace pl
