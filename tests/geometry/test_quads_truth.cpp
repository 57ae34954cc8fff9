// test_quads_truth.cpp: the `quads` and `paper` methods, rasterized on the CPU, against the nine
// POV-Ray truth masks. Quads must reach IoU 0.995 everywhere; the paper's figures are printed
// (it cannot follow curved edges or reach the floor) with only loose checks.
#include <gtest/gtest.h>
#include <cstdio>
#include "geometry/highlight.h"
#include "geometry/paper.h"
#include "geometry/raster.h"
#include "truth.h"

namespace pl {
namespace {

class QuadsTruth : public ::testing::TestWithParam<const char*> {};

TEST_P(QuadsTruth, DefaultTessellationMatchesTruth) {
    Scene scene;
    test::GrayImage truth;
    std::string err;
    ASSERT_TRUE(test::load_truth_case(GetParam(), &scene, &truth, &err)) << err;
    const Highlight h = compute_highlight(scene, scene.light, Method::quads, truth.width, truth.height);
    const test::MaskCompare c = test::compare_masks(rasterize_highlight(h, truth.width, truth.height), truth.pixels);
    std::printf("[ quads    ] %-12s IoU %.6f  differ %lld  quads %d\n", GetParam(), c.iou(),
                static_cast<long long>(c.differ()), h.quad_count());
    EXPECT_GE(c.iou(), 0.995) << GetParam();
    for (const HighlightPiece& p : h.pieces)
        for (const PanoQuad& q : p.quads)
            for (const QuadVertex& v : q.v) {
                EXPECT_TRUE(v.px.x >= 0 && v.px.x <= truth.width && v.px.y >= 0 && v.px.y <= truth.height);
                EXPECT_TRUE(std::isfinite(v.irradiance) && v.irradiance >= 0);
                EXPECT_TRUE(v.window_uv.x > -1e-6 && v.window_uv.x < 1 + 1e-6) << v.window_uv.x;
                EXPECT_TRUE(v.window_uv.y > -1e-6 && v.window_uv.y < 1 + 1e-6) << v.window_uv.y;
            }
}

TEST_P(QuadsTruth, PaperMethodFigures) {
    Scene scene;
    test::GrayImage truth;
    std::string err;
    ASSERT_TRUE(test::load_truth_case(GetParam(), &scene, &truth, &err)) << err;
    const Highlight h = compute_highlight(scene, scene.light, Method::paper, truth.width, truth.height);
    const test::MaskCompare c = test::compare_masks(rasterize_highlight(h, truth.width, truth.height), truth.pixels);
    std::printf("[ paper    ] %-12s IoU %.6f  differ %lld  quads %d\n", GetParam(), c.iou(),
                static_cast<long long>(c.differ()), h.quad_count());
    // The window is a wall rectangle in every case, so the paper draws something, inside the image.
    EXPECT_GT(h.quad_count(), 0);
    for (const HighlightPiece& p : h.pieces)
        for (const PanoQuad& q : p.quads)
            for (const QuadVertex& v : q.v)
                EXPECT_TRUE(v.px.x >= 0 && v.px.x <= truth.width && v.px.y >= 0 && v.px.y <= truth.height);
}

INSTANTIATE_TEST_SUITE_P(AllCases, QuadsTruth, ::testing::ValuesIn(test::kTruthCases));

} // namespace
} // namespace pl
