// view_mesh.h: the view pass's geometry, planned on the CPU each frame. The part of the panorama a
// view can see is drawn as a mesh on the unit cylinder around the eye, with the panorama's texture
// coordinates per vertex: the rasteriser's perspective-correct interpolation then gives every
// pixel its texel, and the fragment shader is a plain texture fetch. Why a cylinder for both
// projections: on a flat facet of it the azimuth's error is the chord's, odd and third order (and
// corrected per pixel), and the height varies linearly, so the cylindrical projection needs no
// rows at all and the equirectangular one only rows spaced for atan's curvature (both bounded in
// texels, see mesh_column_count and row_grid in view_mesh.cpp). Near a pole (beyond kCapElevationDeg) no facet can carry the
// azimuth: caps there are drawn with the per-pixel shader (view.frag.glsl).
//
// The mesh is cut into pieces at every panorama seam, tile boundary and light-map boundary, so
// each piece samples one tile with one wrap of u, and the light-map fetch runs only on pieces
// inside the lit rectangle, and there only on the cells light can reach (LightLayer::cells).
#pragma once
#include <vector>
#include "scene/projection.h"
#include "render/camera.h"
#include "render/texture_tiles.h"

namespace pl {

struct LightLayer;

// Error allowed across a facet, in panorama texels (llvmpipe's bilinear weights have 8 bits, 1/256
// of a texel). With the azimuth's cubic and the sag's second-order term corrected per pixel (see
// MeshVertex) what is left is fifth order in the azimuth and third in the sag, so a 4096-wide
// panorama needs only 32 columns a turn (0.0001 texel of azimuth; mesh_column_count):
// wide facets, which llvmpipe rasterises with few partly covered 4x4 blocks (each of those is
// shaded once per triangle touching it; issue 12's eighth round: 64 to 32 columns took 5% off the
// 1080p view).
inline constexpr double kMeshMaxErrorTexels = 1.0 / 64.0;
inline constexpr double kCapElevationDeg = 80.0;

// Texture t at a pixel = interpolated ty + ks g + kq p (1 - p), and x = interpolated tx + ku (2 s - 1) k
// (view_mesh.frag.glsl), with k = s (1 - s) and g = k (1 + kc k): a few multiply-adds, no square
// root. s runs 0..1 across the cell's chord and p 0..1 across its row band (every cell has its own
// four vertices, so both restart at each cell; positions are the same bit for bit, so no crack).
// - ks undoes the chord's inward sag: the height seen through a facet is y / rho, and with
//   c = |chord|^2 = 2 - 2 cos dphi, rho^2 = 1 - c k, so 1 / rho - 1 = c k / 2 (1 + 3 c k / 4) up to
//   5 (c k)^3 / 16; ks = v'(y) y c / 2 and kc = 3 c / 4.
// - ku undoes the chord's azimuth error: a point at chord parameter s is seen at azimuth
//   atan((2 s - 1) tan h) from the chord's middle (h = dphi / 2), which linear interpolation
//   misses by (2 s - 1) k 4 (h^3 / 3 + 0.057 h^5) up to 0.0161 h^5 radians (least maximum fit).
// - kq undoes the curvature of v(y) between rows: y^2 minus its linear interpolation is
//   -dy^2 p (1 - p), so kq = -v''(y) dy^2 / 2 (0 for a cylindrical panorama).
// All are zero on a vertex.
//
// On GLES 3 the shader interpolates only tx, ty and s (perspective-correct interpolation costs
// llvmpipe a multiply-add pair and a multiply per component and pixel; issue 12's fifth round):
// across a cell ks, kq and p vary with the row alone, as ty does, so each is an affine function of
// the interpolated ty with per-cell constants (`flat`: ka + kb ty, qa + qb ty, pa + pb ty), and the
// light-map coordinates are affine in the photo's (la + lb x, lc + ld t, x and t the corrected
// coordinates: the light map's terms are the photo's scaled by the ratio of their texel sizes).
// ku and kc are the cell's alone (flat on GLES 3). GLES 2 has no `flat` and interpolates ks, p,
// kq, the light map's four and lku (the light map's ku) as before.
struct MeshVertex {
    float u, y, r;          // position: azimuth as panorama u (unwrapped), height and radius on the cylinder
    float tx, ty, s, ks;    // photo texture coordinates in this piece's tile, chord parameter, sag coefficient
    float lx, ly, lks, lkq; // light-map texture coordinates and coefficients (0 off the lit pieces)
    float p, kq;            // row-band parameter and the photo's row coefficient
    float ka, kb, qa, qb;   // the cell's ks = ka + kb ty and kq = qa + qb ty (GLES 3, flat)
    float pa, pb;           // the cell's p = pa + pb ty
    float la, lb, lc, ld;   // the cell's light-map coordinates: la + lb x, lc + ld t
    float ku, kc, lku;      // the cell's azimuth and second-order sag terms, and the light map's ku
};

struct MeshPiece {
    int tile = 0;
    bool lit = false;
    bool minifies = false; // some pixel of it may span more than one texel: sample trilinear
    int first_vertex = 0; // into ViewMesh::vertices
    int first_index = 0;  // into ViewMesh::indices
    int index_count = 0;
};

struct ViewMesh {
    std::vector<MeshVertex> vertices;
    std::vector<unsigned short> indices; // per piece, relative to its first vertex
    std::vector<MeshPiece> pieces;
    std::vector<MeshVertex> cap_vertices; // triangles (no indices), drawn with the per-pixel shader
    double max_footprint = 0;             // the view's largest texels-per-pixel (mip level 2^lod)
    int columns = 0, rows = 0;            // grid lines used (for the trace and tests)
};

// How build_view_mesh plans: the error bound, and the earlier ways kept as the bench's same-run
// baselines (ViewProbe).
struct MeshOptions {
    double max_error_texels = kMeshMaxErrorTexels;
    bool whole_rect = false;     // every cell inside the light map's lit rectangle is lit (before issue 12's fourth round)
    bool span_trilinear = false; // every cell of a row span that may minify is trilinear (before the fifth round)
    bool cull = true;            // only the cells whose facet meets the view's frustum (since the sixth round)
    int columns = 0;             // columns a turn; 0: the fewest under max_error_texels (64 before the eighth round)
};

// The mesh for `rays` on a width x height target. `light` (may be null) marks the lit pieces:
// the cells inside its lit rectangle that meet one of its lit cells (LightLayer::cells). A cell of
// a row span that may minify samples trilinear only where its own footprint passes a texel a
// pixel. Culled, the mesh holds only the cells whose facet meets the view's frustum (widened by
// eight pixels); else every cell of the view's (u, y) range, off-screen corners included.
ViewMesh build_view_mesh(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays, int width,
                         int height, const LightLayer* light, const MeshOptions& options = {});

// Columns a turn for a panorama: the fewest (a power of two, at least 16) that keep the facets'
// azimuth and sag remainders under `max_error_texels`.
int mesh_column_count(const PanoramaTexture& pano, const PanoramaFrame& frame, double max_error_texels);

// Panorama v of cylinder height y, and back (both projections).
double mesh_v_of_y(const PanoramaFrame& frame, double y);
double mesh_y_of_v(const PanoramaFrame& frame, double v);

} // namespace pl
