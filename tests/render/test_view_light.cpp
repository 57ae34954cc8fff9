// test_view_light.cpp: the light map's lit rectangle and the view's composite limited to it.
// highlight_bounds on the circle (a patch across the seam, nothing lit, a whole ring), and the
// bundled room's sunlit view: brighter inside the patch, the photo (within 1/255) everywhere else.
// The lit cells (issue 12's fourth round): the composite only on the mesh cells the quads can
// reach gives the same frame as on every cell of the lit rectangle, and no cell with a lit
// light-map texel in it is drawn with the plain program.
#include <gtest/gtest.h>
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include "gl_fixture.h"
#include "render/lightmap_pass.h"
#include "render/renderer.h"
#include "render/view_mesh.h"

namespace pl::test {
namespace {

Highlight one_quad(double x0, double x1, double y0, double y1) {
    Highlight h;
    HighlightPiece p;
    PanoQuad q;
    const double xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    for (int k = 0; k < 4; ++k) q.v[k] = QuadVertex{{xs[k], ys[k]}, {0, 0}, 1.0};
    p.quads.push_back(q);
    h.pieces.push_back(p);
    return h;
}

TEST(LightBounds, RectangleRoundTheCircle) {
    LightLayer l;
    highlight_bounds(one_quad(100, 200, 50, 80), 1000, 400, &l);
    EXPECT_EQ(l.lit_x0, 98);
    EXPECT_EQ(l.lit_x1, 203);
    EXPECT_EQ(l.lit_y0, 48);
    EXPECT_EQ(l.lit_y1, 82);
    // Across the seam: two quads either side of x = W; the rectangle runs past W.
    Highlight h = one_quad(960, 1000, 10, 20);
    h.pieces.push_back(one_quad(0, 30, 10, 20).pieces[0]);
    highlight_bounds(h, 1000, 400, &l);
    EXPECT_EQ(l.lit_x0, 958);
    EXPECT_EQ(l.lit_x1, 1033);
    EXPECT_FALSE(l.full_width());
    // Nothing lit, and a ring all round.
    highlight_bounds(Highlight{}, 1000, 400, &l);
    EXPECT_TRUE(l.empty());
    highlight_bounds(one_quad(0, 1000, 300, 310), 1000, 400, &l);
    EXPECT_TRUE(l.full_width());
}

std::vector<unsigned char> draw(PanoramaRenderer& r, unsigned fbo, int w, int h, const Camera& cam) {
    std::string error;
    EXPECT_TRUE(r.draw(fbo, w, h, cam, &error)) << error;
    std::vector<unsigned char> px(size_t(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
}

TEST(ViewLight, CompositeOnlyInsideThePatch) {
    ASSERT_TRUE(gl_display());
    Scene scene;
    std::string error;
    ASSERT_TRUE(load_scene(std::string(PANOLIGHT_SOURCE_DIR) + "/content/brick_room/scene.toml", &scene, &error))
        << error;
    PanoramaRenderer r;
    ASSERT_TRUE(r.init(RendererOptions{}, &error)) << error;
    ASSERT_TRUE(r.load_scene(scene, &error)) << error;
    const int w = 320, h = 180;
    const ColorTarget target(w, h);
    const GLuint fbo = target.fbo;
    const Camera cam{-10, -12, 70}; // the wall ahead and the floor: the default sun's patch
    ASSERT_TRUE(r.set_light(std::nullopt, &error)) << error;
    const auto photo = draw(r, fbo, w, h, cam);
    ASSERT_TRUE(r.set_light(scene.light, &error)) << error;
    const LightLayer& layer = r.lightmap().layer();
    EXPECT_FALSE(layer.empty());
    EXPECT_LT(layer.lit_x1 - layer.lit_x0, layer.width / 2); // a patch, not the whole turn
    // Under an eighth of the whole map as RGBA8 (what it was): R8 on GLES 3, RGBA8 on GLES 2.
    EXPECT_LT(r.lightmap().texture_bytes(), size_t(layer.width) * layer.height * 4 / 8);
    const auto lit = draw(r, fbo, w, h, cam);
    int brighter = 0, changed_outside = 0;
    for (size_t i = 0; i < lit.size(); i += 4) {
        const int d = int(lit[i]) - int(photo[i]);
        if (d > 10) ++brighter;
        // The sun only brightens; where nothing is lit the pixel is the photo's (within 1/255:
        // the lit rectangle's edges cut the mesh, which moves samples by under 1/64 texel).
        if (d < -1) ++changed_outside;
    }
    EXPECT_GT(brighter, w * h / 50) << "no sun patch in view";
    EXPECT_EQ(changed_outside, 0);
}

struct LitFixture {
    Scene scene;
    PanoramaRenderer r;
    std::unique_ptr<ColorTarget> target;
    GLuint fbo = 0;
    int w = 0, h = 0;
    bool open(int width, int height, const char* scene_file = "scene.toml") {
        w = width;
        h = height;
        std::string error;
        if (!load_scene(std::string(PANOLIGHT_SOURCE_DIR) + "/content/brick_room/" + scene_file, &scene, &error) ||
            !r.init(RendererOptions{}, &error) || !r.load_scene(scene, &error)) {
            ADD_FAILURE() << error;
            return false;
        }
        target = std::make_unique<ColorTarget>(w, h);
        fbo = target->fbo;
        return true;
    }
};

// Views over the patch (the wall ahead, the floor, across it at an angle) and a seam view, and suns
// moved round: the frame with the composite on the lit cells only equals the one with it on every
// cell of the lit rectangle (the plain program on a cell with light would lose the patch there).
// Both bundled rooms: the cylindrical one (one row band inside the lit rectangle, so whole mesh
// columns) and the equirectangular one (rows about every 64 texels: cells as fine as the columns).
class LitCells : public testing::TestWithParam<const char*> {};

TEST_P(LitCells, GiveTheWholeRectanglesFrame) {
    ASSERT_TRUE(gl_display());
    LitFixture f;
    ASSERT_TRUE(f.open(480, 270, GetParam()));
    std::string error;
    int fewer = 0;
    for (const double daz : {0.0, 6.0, -9.0})
        for (const Camera cam : {Camera{0, -12, 70}, Camera{-30, -12, 70}, Camera{25, -40, 60}, Camera{10, -60, 90},
                                 Camera{180, -20, 70}}) {
            Light l = f.scene.light;
            l.azimuth_deg += daz;
            ASSERT_TRUE(f.r.set_light(l, &error)) << error;
            f.r.set_whole_rect_composite(true);
            const auto whole = draw(f.r, f.fbo, f.w, f.h, cam);
            const int whole_cells = f.r.view().lit_cells();
            f.r.set_whole_rect_composite(false);
            const auto cells = draw(f.r, f.fbo, f.w, f.h, cam);
            const int lit_cells = f.r.view().lit_cells();
            int worst = 0;
            for (size_t i = 0; i < cells.size(); ++i) worst = std::max(worst, std::abs(int(cells[i]) - int(whole[i])));
            EXPECT_LE(worst, 1) << "view " << cam.yaw_deg << "," << cam.pitch_deg << " sun +" << daz;
            EXPECT_LE(lit_cells, whole_cells);
            if (lit_cells < whole_cells) ++fewer;
            std::printf("%s view %g,%g sun %+g: %d of %d cells lit\n", GetParam(), cam.yaw_deg, cam.pitch_deg, daz,
                        lit_cells, whole_cells);
        }
    // Cylindrical: 1 of the 15 leaves cells out (2 with 64 columns a turn; since issue 12's eighth
    // round a cell is 11.25 degrees wide); equirectangular: most.
    EXPECT_GE(fewer, 1) << "the lit cells never left a cell of the rectangle out";
}

INSTANTIATE_TEST_SUITE_P(ViewLight, LitCells, testing::Values("scene.toml", "scene_equirect.toml"));

// On the CPU, from the light map as drawn: no mesh cell of a plain piece reads a lit texel: none in
// the bilinear footprint of its corners' u and v range, widened in v by a texel for the row
// correction's shift (under a texel on these rooms), so light never falls on a plain cell. Cells
// past the panorama's top or bottom (the mesh's padding; the clamped views never show them) are skipped.
TEST_P(LitCells, NoLitTexelInAPlainCell) {
    ASSERT_TRUE(gl_display());
    LitFixture f;
    ASSERT_TRUE(f.open(64, 36, GetParam()));
    std::string error;
    ASSERT_TRUE(f.r.set_light(f.scene.light, &error)) << error;
    std::vector<unsigned char> map;
    int channels = 0;
    ASSERT_TRUE(f.r.lightmap().read_back(&map, &channels, &error)) << error;
    const LightLayer& layer = f.r.lightmap().layer();
    const int lw = layer.width, lh = layer.height;
    auto lit_near = [&](double u0, double u1, double v0, double v1) {
        // A bilinear sample at texel coordinate t reads texels floor(t - 0.5) and the next; in v
        // the samples may lie a texel outside the corners' range (the row correction).
        const int x0 = int(std::floor(u0 * lw - 0.5)), x1 = int(std::floor(u1 * lw - 0.5)) + 1;
        const int y0 = std::max(0, int(std::floor(v0 * lh - 1.5)));
        const int y1 = std::min(lh - 1, int(std::floor(v1 * lh + 0.5)) + 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (map[(size_t(y) * lw + size_t(((x % lw) + lw) % lw)) * size_t(channels)] != 0) return true;
        return false;
    };
    const PanoramaFrame frame = f.scene.panorama.frame;
    int plain_cells = 0, lit_cells = 0, lit_with_light = 0;
    for (const Camera cam : {Camera{0, -12, 70}, Camera{-30, -12, 70}, Camera{25, -40, 60}, Camera{10, -60, 90}}) {
        CameraRays rays = camera_rays(clamp_camera(frame, cam, 16.0 / 9.0), 16.0 / 9.0);
        rays.forward = rotate_azimuth(rays.forward, -frame.yaw_deg);
        rays.right = rotate_azimuth(rays.right, -frame.yaw_deg);
        rays.up = rotate_azimuth(rays.up, -frame.yaw_deg);
        PanoramaFrame f0 = frame;
        f0.yaw_deg = 0;
        const ViewMesh mesh = build_view_mesh(f.r.panorama(), f0, rays, 1920, 1080, &layer);
        for (const MeshPiece& piece : mesh.pieces)
            for (int c = 0; c < piece.index_count / 6; ++c) {
                const MeshVertex* v = &mesh.vertices[size_t(piece.first_vertex + 4 * c)];
                double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
                for (int k = 0; k < 4; ++k) {
                    u0 = std::min(u0, double(v[k].u));
                    u1 = std::max(u1, double(v[k].u));
                    const double pv = mesh_v_of_y(f0, double(v[k].y));
                    v0 = std::min(v0, pv);
                    v1 = std::max(v1, pv);
                }
                if (v0 >= 1.0 || v1 <= 0.0) continue;
                const bool light_here = lit_near(u0, u1, v0, v1);
                if (piece.lit) {
                    ++lit_cells;
                    lit_with_light += light_here ? 1 : 0;
                } else {
                    ++plain_cells;
                    EXPECT_FALSE(light_here) << "a plain cell with light: u " << u0 << ".." << u1 << " v " << v0
                                             << ".." << v1 << ", view " << cam.yaw_deg << "," << cam.pitch_deg;
                }
            }
    }
    EXPECT_GT(lit_with_light, 0) << "no cell of the views meets the patch";
    EXPECT_GT(plain_cells, lit_cells);
}

} // namespace
} // namespace pl::test
