// test_quads_random.cpp: `quads` at its default tessellation against the CPU oracle on hundreds
// of random rooms, windows and lights (both projections, sun and point lights, 1-4 windows).
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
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
        const test::MaskCompare m = test::compare_masks(rasterize_highlight(h, c.width, c.height), oracle);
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
