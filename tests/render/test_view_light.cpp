// test_view_light.cpp: the light map's lit rectangle and the view's composite limited to it.
// highlight_bounds on the circle (a patch across the seam, nothing lit, a whole ring), and the
// bundled room's sunlit view: brighter inside the patch, the photo (within 1/255) everywhere else.
#include <gtest/gtest.h>
#include <GLES2/gl2.h>
#include <string>
#include "gl_fixture.h"
#include "render/lightmap_pass.h"
#include "render/renderer.h"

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
    GLuint tex = 0, fbo = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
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
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
}

} // namespace
} // namespace pl::test
