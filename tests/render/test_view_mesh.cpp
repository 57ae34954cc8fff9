// test_view_mesh.cpp: the view mesh's row correction on the CPU, without GL. Every cell has its
// own four vertices with s and p at 0 or 1; inside a cell the shader's t = ty + ks s (1 - s) +
// kq p (1 - p), interpolated as the rasteriser does on the planar facet, must match the panorama's
// own v at the height the facet's point is seen at (y / rho), both projections.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include "render/view_mesh.h"
#include "base/units.h"

namespace pl {
namespace {

PanoramaTexture untiled(int w, int h) {
    PanoramaTexture p;
    p.width = w;
    p.height = h;
    TextureTile t;
    t.core = TileRect{0, 0, w, h};
    t.tex_width = w;
    t.tex_height = h;
    p.tiles.push_back(t);
    return p;
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }

// The largest |t - v(y / rho)| in texels over interior points of every cell of the mesh.
double worst_row_error(const PanoramaTexture& pano, const PanoramaFrame& frame, const Camera& cam, int* cells) {
    const CameraRays rays = camera_rays(cam, 16.0 / 9.0);
    const ViewMesh mesh = build_view_mesh(pano, frame, rays, 1920, 1080, nullptr);
    double worst = 0;
    for (const MeshPiece& piece : mesh.pieces) {
        EXPECT_EQ(piece.index_count % 6, 0);
        for (int c = 0; c < piece.index_count / 6; ++c) {
            const MeshVertex* v = &mesh.vertices[size_t(piece.first_vertex + 4 * c)];
            for (int k = 0; k < 4; ++k) {
                EXPECT_EQ(v[k].s, float(k & 1));
                EXPECT_EQ(v[k].p, float(k >> 1));
            }
            ++*cells;
            const double phi0 = (v[0].u - std::floor(v[0].u) - 0.5) * 2 * kPi;
            const double phi1 = (v[1].u - std::floor(v[1].u) - 0.5) * 2 * kPi;
            for (double s : {0.1, 0.25, 0.5, 0.75, 0.9})
                for (double p : {0.1, 0.25, 0.5, 0.75, 0.9}) {
                    const double x = lerp(std::sin(phi0), std::sin(phi1), s);
                    const double z = lerp(-std::cos(phi0), -std::cos(phi1), s);
                    const double y = lerp(v[0].y, v[2].y, p);
                    const double truth = mesh_v_of_y(frame, y / std::hypot(x, z));
                    const double t = lerp(v[0].ty, v[2].ty, p) + lerp(v[0].ks, v[2].ks, p) * s * (1 - s) +
                                     lerp(v[0].kq, v[2].kq, p) * p * (1 - p);
                    worst = std::max(worst, std::abs(t - truth) * pano.height);
                }
        }
    }
    return worst;
}

TEST(ViewMesh, RowCorrectionMatchesTheSeenHeight) {
    PanoramaFrame cyl;
    PanoramaFrame equi;
    equi.projection = Projection::equirectangular;
    struct Case {
        PanoramaTexture pano;
        PanoramaFrame frame;
        Camera cam;
    };
    const Case cases[] = {
        {untiled(4096, 1956), cyl, Camera{-30, -12, 70}}, // the bench's view of the bundled room
        {untiled(4096, 1956), cyl, Camera{100, 5, 40}},
        {untiled(1024, 489), cyl, Camera{0, 0, 90}},      // 32 columns: the widest chords
        {untiled(4096, 2048), equi, Camera{175, -40, 80}},
        {untiled(4096, 2048), equi, Camera{0, 60, 70}},   // near the cap
        {untiled(1024, 512), equi, Camera{45, -20, 90}},
    };
    for (const Case& c : cases) {
        int cells = 0;
        const double worst = worst_row_error(c.pano, c.frame, c.cam, &cells);
        std::printf("%dx%d %s view %g,%g,%g: %d cells, worst row error %.5f texel\n", c.pano.width, c.pano.height,
                    c.frame.projection == Projection::cylindrical ? "cyl" : "equirect", c.cam.yaw_deg, c.cam.pitch_deg,
                    c.cam.vfov_deg, cells, worst);
        EXPECT_GT(cells, 0);
        // The float vertex data alone is good to about 1e-4 texel here; kMeshMaxErrorTexels is
        // the azimuth's budget (1/64), the row must do better (llvmpipe's weights have 8 bits).
        EXPECT_LT(worst, 1.0 / 256.0);
    }
}

} // namespace
} // namespace pl
