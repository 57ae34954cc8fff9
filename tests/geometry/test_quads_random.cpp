// test_quads_random.cpp: `quads` at its default tessellation against the CPU oracle on hundreds
// of random rooms, windows and lights (both projections, sun and point lights, 1-4 windows).
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include "geometry/highlight.h"
#include "geometry/raster.h"
#include "random_scene.h"
#include "truth.h"

namespace pl {
namespace {

// Chunks of random cases, so CTest can run them in parallel.
constexpr int kChunks = 12, kPerChunk = 40;

// IoU only measures a method on patches whose interior outweighs their edge. A chord within
// max_error_px of its curve flips at most a fraction of the edge texels (measured: at most
// 0.25 of them at the default 0.2 px over 800 random cases), so IoU >= 1 - 0.25 * edge / lit.
// The 0.995 bound is asserted where lit >= 2000 texels and edge <= lit / 20 (a patch at least
// ~40 texels across on average); thinner or smaller patches must keep every wrong texel on the
// edge: at most half the edge texels plus 8 differ.
constexpr int64_t kMinLitTexels = 2000;
constexpr int64_t kLitPerEdge = 20;

// The largest distance (Chebyshev, texels) from a texel that the oracle lights and `quads` misses
// to the patch's edge (an unlit oracle texel) or the image's top or bottom row. Chords within
// max_error_px of their curves keep every missed texel next to the edge (<= 2); a crack inside
// the patch, where two faces' pieces meet, is far from it. (Extra texels are not measured: a
// sliver of light thinner than a texel lights no oracle centre but may light one quad centre.)
int worst_missed_texel_depth(const std::vector<unsigned char>& quads, const std::vector<unsigned char>& oracle,
                               int width, int height) {
    constexpr int kSearch = 64;
    int worst = 0;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const size_t k = size_t(j) * size_t(width) + size_t(i);
            if (oracle[k] == 0 || quads[k] != 0) continue;
            int d = std::min(j + 1, height - j);
            for (int r = 1; r < std::min(d, kSearch + 1); ++r) {
                bool found = false;
                for (int dj = -r; dj <= r && !found; ++dj)
                    for (int di = -r; di <= r && !found; ++di) {
                        if (std::max(std::abs(di), std::abs(dj)) != r) continue;
                        const int y = j + dj, x = ((i + di) % width + width) % width; // wraps at the seam
                        if (y < 0 || y >= height) continue;
                        found = oracle[size_t(y) * size_t(width) + size_t(x)] == 0;
                    }
                if (found) d = r;
            }
            worst = std::max(worst, std::min(d, kSearch));
        }
    return worst;
}

// A point light 2 m outside a window lights the ceiling and the back wall, which meet at a room
// edge that is a curve in the panorama. Each face's piece used to cut that curve at its own
// azimuths; texel centres in the sliver between the two chords stayed dark, a crack 135 texels
// inside the patch at 2048x512 (561 at 8192x2048).
TEST(QuadsCrack, PiecesMeetWithoutACrackAtARoomEdge) {
    Scene scene;
    scene.room.min = {-2.0, -1.5, -2.0};
    scene.room.max = {2.0, 1.0, 2.0};
    Window w;
    w.corners = {{-0.6, -0.5, -2.0}, {0.6, -0.5, -2.0}, {0.6, 0.6, -2.0}, {-0.6, 0.6, -2.0}};
    w.face = Face::z_min;
    scene.windows.push_back(w);
    Light light;
    light.type = LightType::point;
    light.position = {0.2, 0.3, -4.0};
    for (const auto& [width, height] : {std::pair{2048, 512}, std::pair{4096, 1024}}) {
        const Highlight h = compute_highlight(scene, light, Method::quads, width, height);
        ASSERT_GE(h.pieces.size(), 2u);
        const std::vector<unsigned char> oracle = oracle_mask(scene, light, width, height);
        const std::vector<unsigned char> quads = rasterize_highlight(h, width, height);
        EXPECT_LE(worst_missed_texel_depth(quads, oracle, width, height), 2) << width << "x" << height;
    }
}

class QuadsRandom : public ::testing::TestWithParam<int> {};

TEST_P(QuadsRandom, MatchesOracle) {
    int compared = 0;
    double worst = 1.0;
    for (int k = 0; k < kPerChunk; ++k) {
        const uint32_t seed = static_cast<uint32_t>(GetParam() * kPerChunk + k + 1);
        const test::RandomCase c = test::random_case(seed);
        const std::vector<unsigned char> oracle = oracle_mask(c.scene, c.light, c.width, c.height);
        const Highlight h = compute_highlight(c.scene, c.light, Method::quads, c.width, c.height);
        for (const HighlightPiece& p : h.pieces)
            for (const PanoQuad& q : p.quads)
                for (const QuadVertex& v : q.v)
                    ASSERT_TRUE(v.px.x >= 0 && v.px.x <= c.width && v.px.y >= 0 && v.px.y <= c.height &&
                                std::isfinite(v.irradiance) && std::isfinite(v.window_uv.x) &&
                                std::isfinite(v.window_uv.y))
                        << "seed " << seed;
        const std::vector<unsigned char> mask = rasterize_highlight(h, c.width, c.height);
        EXPECT_LE(worst_missed_texel_depth(mask, oracle, c.width, c.height), 2) << "seed " << seed;
        const test::MaskCompare m = test::compare_masks(mask, oracle);
        const int64_t lit = m.both + m.only_b;
        const int64_t edge = test::edge_texels(oracle, c.width, c.height);
        if (lit < kMinLitTexels || edge * kLitPerEdge > lit) {
            EXPECT_LE(m.differ(), edge / 2 + 8) << "seed " << seed << " lit " << lit << " edge " << edge;
            continue;
        }
        ++compared;
        worst = std::min(worst, m.iou());
        EXPECT_GE(m.iou(), 0.995) << "seed " << seed << " lit " << lit << " differ " << m.differ() << " quads "
                                  << h.quad_count();
    }
    std::printf("[ random   ] chunk %d: %d of %d cases compact enough for IoU, min IoU %.6f\n", GetParam(), compared,
                kPerChunk, worst);
    EXPECT_GE(compared, kPerChunk / 10);
}

INSTANTIATE_TEST_SUITE_P(Chunks, QuadsRandom, ::testing::Range(0, kChunks));

} // namespace
} // namespace pl
