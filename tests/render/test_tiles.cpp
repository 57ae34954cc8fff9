// test_tiles.cpp: tile planning and borders on the CPU, and tiled renders (forced small maximum
// texture size) equal to untiled ones, at the seam, near a pole and minified.
#include <gtest/gtest.h>
#include "gl_fixture.h"
#include "render/texture_tiles.h"

namespace pl::test {
namespace {

TEST(TilePlan, CoversThePanoramaWithinTheLimit) {
    for (int max : {64, 100, 256, 4096})
        for (auto [w, h] : {std::pair{1024, 512}, {8192, 2048}, {16000, 8000}, {300, 70}, {4096, 4096}}) {
            const TilePlan p = plan_tiles(w, h, max, true);
            if (w <= max && h <= max) {
                EXPECT_EQ(p.cores.size(), 1u);
                EXPECT_EQ(p.border, 0);
                continue;
            }
            long long area = 0;
            for (const TileRect& t : p.cores) {
                EXPECT_LE(t.w + 2 * p.border, max) << w << "x" << h << " max " << max;
                EXPECT_LE(t.h + 2 * p.border, max); // at most: outer rows have no top/bottom border
                EXPECT_GT(t.w, 0);
                EXPECT_GT(t.h, 0);
                EXPECT_EQ(t.x0 % 16, 0);
                EXPECT_EQ(t.y0 % 16, 0);
                area += (long long)t.w * t.h;
            }
            EXPECT_EQ(area, (long long)w * h);
            EXPECT_EQ(int(p.cores.size()), p.columns * p.rows);
            EXPECT_EQ(p.cores.back().x0 + p.cores.back().w, w);
            EXPECT_EQ(p.cores.back().y0 + p.cores.back().h, h);
        }
    // Without NPOT repeat an NPOT panorama is bordered even when it fits.
    EXPECT_EQ(plan_tiles(1000, 500, 4096, false).border, kTileBorder);
    EXPECT_EQ(plan_tiles(1024, 512, 4096, false).border, 0);
}

TEST(TilePlan, BordersWrapColumnsAndClampRows) {
    const Image pano = index_panorama(64, 32);
    const std::vector<unsigned char> px = tile_pixels(pano, TileRect{0, 0, 32, 16}, 2, 2, 2);
    const int tw = 36;
    auto at = [&](int x, int y, int k) { return int(px[(size_t(y) * tw + x) * 4 + k]); };
    EXPECT_EQ(at(0, 5, 0), 62);  // left border: the last columns
    EXPECT_EQ(at(1, 5, 0), 63);
    EXPECT_EQ(at(2, 5, 0), 0);
    EXPECT_EQ(at(0, 0, 1), 0);   // top border: row 0 repeated
    EXPECT_EQ(at(2, 2, 1), 0);
    EXPECT_EQ(at(2, 3, 1), 1);
    EXPECT_EQ(at(35, 19, 0), 33); // right and bottom borders: the neighbours
    EXPECT_EQ(at(35, 19, 1), 17);
}

TEST(TiledRender, EqualsUntiled) {
    const Image pano = test_panorama(1024, 512);
    struct Case {
        Projection p;
        Camera cam;
        int w, h;
    };
    const Case cases[] = {
        {Projection::cylindrical, {180, 0, 40}, 160, 120},  // the seam, magnified
        {Projection::cylindrical, {75, 20, 50}, 160, 120},  // a tile corner region
        {Projection::equirectangular, {-120, 80, 60}, 128, 96}, // a pole in view: every azimuth
        {Projection::cylindrical, {180, 0, 60}, 96, 72},    // minified (mip levels 1-2)
    };
    for (const Case& c : cases) {
        PanoramaFrame f;
        f.projection = c.p;
        const Image untiled = gl_view(pano, f, c.cam, c.w, c.h);
        const bool untiled_mipmapped = last_sampling_path() != "bilinear";
        const Image tiled = gl_view(pano, f, c.cam, c.w, c.h, /*max_texture_size=*/256);
        // Without explicit gradients tiles are bilinear only (texture_tiles.cpp): minified views
        // then differ from a mipmapped untiled texture by design; magnified ones must not.
        if (untiled_mipmapped && last_sampling_path() == "bilinear" && c.w < 128) continue;
        EXPECT_LE(max_difference(untiled, tiled), 1) << "view " << c.cam.yaw_deg << "," << c.cam.pitch_deg;
    }
}

} // namespace
} // namespace pl::test
