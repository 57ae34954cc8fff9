// test_view_mesh.cpp: the view mesh's per-pixel corrections on the CPU, without GL. Every cell has
// its own four vertices with s and p at 0 or 1; inside a cell the shader's t = ty + ks g +
// kq p (1 - p) and x = tx + ku (2 s - 1) k (k = s (1 - s), g = k (1 + kc k); view_mesh.h),
// interpolated as the rasteriser does on the planar facet, must match the panorama's own v at the
// height the facet's point is seen at (y / rho) and its own u at the point's azimuth, both
// projections.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include "render/view_mesh.h"
#include "scene/projection.h"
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

struct MeshError {
    double row = 0, azimuth = 0; // texels
};

// The largest |t - v(y / rho)| and |x - u(azimuth)| in texels over interior points of every cell
// of the mesh.
MeshError worst_mesh_error(const PanoramaTexture& pano, const PanoramaFrame& frame, const Camera& cam, int* cells,
                           const MeshOptions& options = {}) {
    const CameraRays rays = camera_rays(cam, 16.0 / 9.0);
    const ViewMesh mesh = build_view_mesh(pano, frame, rays, 1920, 1080, nullptr, options);
    MeshError worst;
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
                    const double k = s * (1 - s), g = k + v[0].kc * k * k;
                    const double t = lerp(v[0].ty, v[2].ty, p) + lerp(v[0].ks, v[2].ks, p) * g +
                                     lerp(v[0].kq, v[2].kq, p) * p * (1 - p);
                    worst.row = std::max(worst.row, std::abs(t - truth) * pano.height);
                    // Untiled: tx is u less the piece's whole turns, as at its vertices.
                    const double u = std::atan2(x, -z) / (2 * kPi) + 0.5;
                    const double tx = lerp(v[0].tx, v[1].tx, s) + v[0].ku * (2 * s - 1) * k;
                    const double du = u - tx - std::floor(u - tx + 0.5);
                    worst.azimuth = std::max(worst.azimuth, std::abs(du) * pano.width);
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
        const MeshError worst = worst_mesh_error(c.pano, c.frame, c.cam, &cells);
        std::printf("%dx%d %s view %g,%g,%g: %d cells, %d columns a turn, worst row error %.5f texel, azimuth %.5f\n",
                    c.pano.width, c.pano.height, c.frame.projection == Projection::cylindrical ? "cyl" : "equirect",
                    c.cam.yaw_deg, c.cam.pitch_deg, c.cam.vfov_deg, cells,
                    mesh_column_count(c.pano, c.frame, kMeshMaxErrorTexels), worst.row, worst.azimuth);
        EXPECT_GT(cells, 0);
        // The float vertex data alone is good to about 1e-4 texel here; the row must do better
        // than 1/256 (llvmpipe's weights have 8 bits), the azimuth better than kMeshMaxErrorTexels.
        EXPECT_LT(worst.row, 1.0 / 256.0);
        EXPECT_LT(worst.azimuth, kMeshMaxErrorTexels);
    }
}

// The per-pixel terms are what let the columns be few: 16 columns a turn (2 x 8 on screen) stay
// within the bound with them, and miss it without (the bench's view of the bundled room).
TEST(ViewMesh, ChordTermsCorrectWideFacets) {
    const PanoramaTexture pano = untiled(4096, 1956);
    MeshOptions options;
    options.columns = 16;
    int cells = 0;
    const MeshError wide = worst_mesh_error(pano, PanoramaFrame{}, Camera{-30, -12, 70}, &cells, options);
    std::printf("16 columns: worst row error %.5f texel, azimuth %.5f\n", wide.row, wide.azimuth);
    EXPECT_LT(wide.azimuth, kMeshMaxErrorTexels);
    EXPECT_LT(wide.row, 1.0 / 64.0);
    // Without the azimuth term, the chord's own error at 16 columns: 0.64 texel.
    const ViewMesh mesh = build_view_mesh(pano, PanoramaFrame{}, camera_rays(Camera{-30, -12, 70}, 16.0 / 9.0), 1920,
                                          1080, nullptr, options);
    const double h = kPi / 16, x = 1.0 / std::sqrt(3.0);
    const double chord = (std::atan(std::tan(h) * x) - h * x) / (2 * kPi) * pano.width;
    EXPECT_GT(chord, 0.3);
    int whole = 0; // cells a whole column wide (the view's ends and the cuts make narrower ones)
    for (size_t i = 0; i + 3 < mesh.vertices.size(); i += 4) {
        const MeshVertex& v = mesh.vertices[i];
        if (std::abs(mesh.vertices[i + 1].u - v.u - 1.0 / 16) > 1e-6) continue;
        ++whole;
        EXPECT_NEAR(v.ku * x * (1 - x * x) / 4 * pano.width, chord, 0.005);
    }
    EXPECT_GT(whole, 0);
    EXPECT_EQ(mesh_column_count(pano, PanoramaFrame{}, kMeshMaxErrorTexels), 32);
}

// GLES 3's flat constants (MeshVertex ka..pb) give, from the interpolated ty, what interpolating
// ks, kq and p gives: across a cell all four vary with the row alone.
TEST(ViewMesh, FlatConstantsGiveTheInterpolatedRowTerms) {
    PanoramaFrame equi;
    equi.projection = Projection::equirectangular;
    for (const PanoramaFrame& frame : {PanoramaFrame{}, equi}) {
        const PanoramaTexture pano = untiled(4096, frame.projection == Projection::cylindrical ? 1956 : 2048);
        const ViewMesh mesh = build_view_mesh(pano, frame, camera_rays(Camera{20, -25, 70}, 16.0 / 9.0), 1920, 1080, nullptr);
        double worst_k = 0, worst_p = 0;
        for (const MeshPiece& piece : mesh.pieces)
            for (int c = 0; c < piece.index_count / 6; ++c) {
                const MeshVertex* v = &mesh.vertices[size_t(piece.first_vertex + 4 * c)];
                for (int k = 1; k < 4; ++k) EXPECT_EQ(v[k].kb, v[0].kb);
                for (double p : {0.0, 0.3, 0.7, 1.0}) {
                    const double ty = lerp(v[0].ty, v[2].ty, p);
                    worst_k = std::max(worst_k, std::abs(v[0].ka + v[0].kb * ty - lerp(v[0].ks, v[2].ks, p)) * pano.height);
                    worst_k = std::max(worst_k, std::abs(v[0].qa + v[0].qb * ty - lerp(v[0].kq, v[2].kq, p)) * pano.height);
                    worst_p = std::max(worst_p, std::abs(v[0].pa + v[0].pb * ty - p));
                }
            }
        // The coefficients' own size is a few texels; the row term takes them times s (1 - s) <= 1/4.
        EXPECT_LT(worst_k, 1e-3);
        EXPECT_LT(worst_p, 1e-3);
    }
}

// Every pixel whose footprint passes a texel (GL's LOD: the longer screen-axis difference to the
// next pixel, in texels) lies in a trilinear piece: the per-cell bound is an upper bound. Prints
// the share of pixels drawn trilinear and the share that truly minify.
TEST(ViewMesh, EveryMinifyingPixelIsInATrilinearCell) {
    PanoramaFrame equi;
    equi.projection = Projection::equirectangular;
    struct Case {
        PanoramaFrame frame;
        int w, h;
        Camera cam;
        int width, height;
    };
    const Case cases[] = {
        {PanoramaFrame{}, 4096, 1956, Camera{-30, -12, 70}, 1920, 1080}, // the bench's view
        {PanoramaFrame{}, 4096, 1956, Camera{80, -26, 70}, 1920, 1080},
        {PanoramaFrame{}, 4096, 1956, Camera{0, 10, 50}, 1280, 720},
        {equi, 4096, 2048, Camera{175, -40, 80}, 1920, 1080},
        {equi, 4096, 2048, Camera{0, 30, 70}, 1920, 1080},
    };
    for (const Case& k : cases) {
        const PanoramaTexture pano = untiled(k.w, k.h);
        const CameraRays rays = camera_rays(k.cam, double(k.width) / k.height);
        const ViewMesh mesh = build_view_mesh(pano, k.frame, rays, k.width, k.height, nullptr);
        int samples = 0, minifying = 0, trilinear = 0, missed = 0;
        for (int py = 0; py < k.height; py += 6)
            for (int px = 0; px < k.width; px += 6) {
                auto uv = [&](double x, double y) { return direction_to_uv(k.frame, pixel_ray(rays, int(x), int(y), k.width, k.height)); };
                const glm::dvec2 c = uv(px, py), a = uv(px + 1, py), b = uv(px, py + 1);
                auto texels = [&](glm::dvec2 d) {
                    d.x -= std::round(d.x);
                    return glm::length(glm::dvec2(d.x * pano.width, d.y * pano.height));
                };
                const double rho = std::max(texels(a - c), texels(b - c));
                const glm::dvec3 d = pixel_ray(rays, px, py, k.width, k.height);
                const double h = d.y / std::hypot(d.x, d.z), phi = std::atan2(d.x, -d.z);
                int found = 0, found_tri = 0;
                for (const MeshPiece& piece : mesh.pieces)
                    for (int cell = 0; cell < piece.index_count / 6; ++cell) {
                        const MeshVertex* v = &mesh.vertices[size_t(piece.first_vertex + 4 * cell)];
                        const double u0 = v[0].u, u1 = v[1].u, u = phi / (2 * kPi) + 0.5;
                        const double uw = u + std::floor(u0) - (u + std::floor(u0) > u1 ? 1.0 : 0.0);
                        if (uw < u0 || uw > u1) continue;
                        // The facet's height along the ray: y = h rho, rho = cos(half) / cos(phi - mid).
                        const double half = kPi * (u1 - u0), mid = 2 * kPi * (0.5 * (u0 + u1) - 0.5);
                        const double y = h * std::cos(half) / std::cos(phi - mid);
                        if (y < std::min(v[0].y, v[2].y) || y > std::max(v[0].y, v[2].y)) continue;
                        ++found;
                        found_tri += piece.minifies ? 1 : 0;
                    }
                if (!found) continue;
                ++samples;
                minifying += rho > 1.0 ? 1 : 0;
                trilinear += found_tri == found ? 1 : 0;
                if (rho > 1.0 && found_tri != found) ++missed;
            }
        std::printf("%s %dx%d view %g,%g,%g at %dx%d: %d samples, %.1f%% trilinear, %.1f%% minify\n",
                    k.frame.projection == Projection::cylindrical ? "cyl" : "equirect", k.w, k.h, k.cam.yaw_deg,
                    k.cam.pitch_deg, k.cam.vfov_deg, k.width, k.height, samples, 100.0 * trilinear / samples,
                    100.0 * minifying / samples);
        EXPECT_GT(samples, k.width * k.height / 40);
        EXPECT_EQ(missed, 0);
    }
}

} // namespace
} // namespace pl
