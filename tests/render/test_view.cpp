// test_view.cpp: the view pass against the projection conventions and a CPU reference:
// single-texel sampling at the seam and the poles, golden views (max diff 2/255, seam
// included), no seam at minified (mipmapped) views, the view clamp.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include "gl_fixture.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/view_mesh.h"

namespace pl::test {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

PanoramaFrame cylindrical(double top = 1.5, double bottom = -1.5) {
    PanoramaFrame f;
    f.projection = Projection::cylindrical;
    f.top = top;
    f.bottom = bottom;
    return f;
}
PanoramaFrame equirect() {
    PanoramaFrame f;
    f.projection = Projection::equirectangular;
    return f;
}

// Aim a 33x33 view's centre pixel at texel (i, j)'s centre: it must show exactly that texel.
void expect_texel_at_centre(const Image& pano, const PanoramaFrame& frame, int i, int j) {
    const glm::dvec3 d = texel_direction(frame, i, j, pano.width, pano.height);
    Camera cam;
    cam.yaw_deg = std::atan2(d.x, -d.z) * kDeg;
    cam.pitch_deg = std::atan2(d.y, std::hypot(d.x, d.z)) * kDeg;
    cam.vfov_deg = 2.0;
    const Image view = gl_view(pano, frame, cam, 33, 33, 0, /*clamp_view=*/false);
    ASSERT_EQ(view.width, 33);
    const unsigned char* c = &view.rgba[(16 * 33 + 16) * 4];
    const unsigned char* t = &pano.rgba[(size_t(j) * pano.width + i) * 4];
    EXPECT_EQ(int(c[0]), int(t[0])) << "texel " << i << "," << j;
    EXPECT_EQ(int(c[1]), int(t[1])) << "texel " << i << "," << j;
    EXPECT_EQ(int(c[2]), int(t[2])) << "texel " << i << "," << j;
}

TEST(ViewSampling, TexelCentresBothProjectionsSeamAndPoles) {
    const Image pano = index_panorama(600, 300);
    for (int i : {0, 1, 299, 300, 598, 599})
        for (int j : {1, 150, 298}) expect_texel_at_centre(pano, cylindrical(), i, j);
    // Equirectangular rows up to 72 degrees of elevation (nearer the poles a pixel spans many
    // columns and is rightly mip-filtered, so it is no longer one texel).
    for (int i : {0, 300, 599})
        for (int j : {30, 150, 269}) expect_texel_at_centre(pano, equirect(), i, j);
}

struct GoldenCase {
    bool cyl;
    double yaw, pitch, fov;
};

TEST(ViewGolden, MatchesCpuReferenceWithinTwoLevels) {
    const Image pano = test_panorama(512, 256);
    const GoldenCase cases[] = {{true, 180, 0, 50},   {true, -37, 8, 40},   {true, 179.5, -10, 30},
                                {false, 180, -30, 50}, {false, 90, 45, 40}, {false, -180, 20, 45}};
    for (const GoldenCase& c : cases) {
        const PanoramaFrame frame = c.cyl ? cylindrical() : equirect();
        const Camera cam{c.yaw, c.pitch, c.fov};
        const Image gl = gl_view(pano, frame, cam, 256, 192);
        const Image ref = reference_view(pano, frame, clamp_camera(frame, cam, 256.0 / 192.0), 256, 192);
        // 2/255 with explicit gradients and with plain bilinear. The implicit-derivative mip path
        // (GLES 2 without EXT_shader_texture_lod) measures 6/255 on llvmpipe at the checker's
        // edges (its mip sampler's precision, not a position error): bounded at 8 there.
        const int tolerance = last_sampling_path() == "implicit" ? 8 : 2;
        const int diff = max_difference(gl, ref);
        std::printf("golden %s view %g,%g,%g (%s): max diff %d\n", c.cyl ? "cyl" : "equirect", c.yaw, c.pitch, c.fov,
                    last_sampling_path().c_str(), diff);
        EXPECT_LE(diff, tolerance) << (c.cyl ? "cylindrical" : "equirectangular") << " view " << c.yaw << ","
                                   << c.pitch << "," << c.fov;
    }
}

// The mesh keeps only the cells that meet the view's frustum (issue 12's sixth round): every
// frame equals the full (u, y) range's bit for bit, over the seam, the poles and their caps,
// wide fovs and both projections; and the culling does drop cells (counted on the CPU mesh).
TEST(ViewMesh, CulledMeshDrawsTheFullMeshsFrame) {
    const Image pano = test_panorama(1024, 512);
    PanoramaTexture tex;
    tex.width = pano.width;
    tex.height = pano.height;
    TextureTile tile;
    tile.core = TileRect{0, 0, pano.width, pano.height};
    tile.tex_width = pano.width;
    tile.tex_height = pano.height;
    tex.tiles.push_back(tile);
    int views = 0, differing = 0;
    long kept = 0, full = 0;
    for (const PanoramaFrame& frame : {cylindrical(), equirect()})
        // 90 views: the seam (179.7, -180), the poles and caps (-80, 90), narrow to very wide. Each
        // view uploads the panorama twice, so under TSan (llvmpipe on one thread) 224 took 98 s.
        for (double yaw : {179.7, -180.0, 63.0})
            for (double pitch : {0.0, -12.0, 45.0, -80.0, 90.0})
                for (double fov : {30.0, 70.0, 150.0}) {
                    const Camera cam{yaw, pitch, fov};
                    const Image culled = gl_view(pano, frame, cam, 192, 108);
                    const Image whole = gl_view(pano, frame, cam, 192, 108, 0, true, ViewProbe::no_cull);
                    ++views;
                    const int diff = max_difference(culled, whole);
                    if (diff != 0) ++differing;
                    EXPECT_EQ(diff, 0) << (frame.projection == Projection::cylindrical ? "cyl" : "equirect")
                                       << " view " << yaw << "," << pitch << "," << fov;
                    const CameraRays rays = camera_rays(clamp_camera(frame, cam, 192.0 / 108.0), 192.0 / 108.0);
                    auto cells = [&](bool cull) {
                        MeshOptions options;
                        options.cull = cull;
                        const ViewMesh m = build_view_mesh(tex, frame, rays, 192, 108, nullptr, options);
                        long n = 0;
                        for (const MeshPiece& piece : m.pieces) n += piece.index_count / 6;
                        return n;
                    };
                    kept += cells(true);
                    full += cells(false);
                }
    std::printf("%d views, %d differing; cells kept %ld of %ld\n", views, differing, kept, full);
    EXPECT_LT(kept, full * 9 / 10);
}

// Minified, mipmapped views across the seam equal the same views of the panorama rolled by
// half its width (which puts the seam behind the camera): no seam line, no wrong mip level.
TEST(ViewSeam, MinifiedSeamViewEqualsRolledPanorama) {
    const Image pano = test_panorama(2048, 1024);
    const Image rolled = roll_columns(pano, 1024);
    for (const PanoramaFrame& frame : {cylindrical(), equirect()}) {
        const Image across = gl_view(pano, frame, Camera{180, 0, 80}, 96, 72);
        const Image away = gl_view(rolled, frame, Camera{0, 0, 80}, 96, 72);
        EXPECT_LE(max_difference(across, away), 2);
    }
}

TEST(ViewClamp, CylindricalViewStaysInsideTheImage) {
    const PanoramaFrame f = cylindrical(1.0, -0.5);
    for (double pitch : {-80.0, -20.0, 0.0, 30.0, 85.0})
        for (double fov : {20.0, 60.0, 120.0}) {
            const Camera c = clamp_camera(f, Camera{10, pitch, fov}, 16.0 / 9.0);
            const CameraRays r = camera_rays(c, 16.0 / 9.0);
            for (int py = 0; py < 90; py += 89)
                for (int px = 0; px < 160; px += 7) {
                    const glm::dvec2 uv = direction_to_uv(f, pixel_ray(r, px, py, 160, 90));
                    EXPECT_GE(uv.y, -1e-6) << pitch << " " << fov;
                    EXPECT_LE(uv.y, 1.0 + 1e-6) << pitch << " " << fov;
                }
            EXPECT_LE(c.vfov_deg, fov);
        }
    // A view that fits is left alone.
    const Camera ok = clamp_camera(f, Camera{10, 5, 30}, 4.0 / 3.0);
    EXPECT_DOUBLE_EQ(ok.pitch_deg, 5);
    EXPECT_DOUBLE_EQ(ok.vfov_deg, 30);
    // Equirectangular: only the pitch range.
    EXPECT_DOUBLE_EQ(clamp_camera(equirect(), Camera{0, 95, 60}, 1.0).pitch_deg, 90);
}

} // namespace
} // namespace pl::test
