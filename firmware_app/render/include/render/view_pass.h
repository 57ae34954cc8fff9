// view_pass.h: the panorama view: the view mesh (view_mesh.h) with a plain texture fetch per pixel
// (bilinear where the whole view magnifies, trilinear only where it minifies), the light map
// composited only on the mesh cells inside its lit rectangle that light can reach, and near a pole the per-pixel
// shader (explicit-gradient mip sampling, view.frag.glsl).
#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <glm/glm.hpp>
#include "scene/projection.h"
#include "render/camera.h"
#include "render/gl_program.h"
#include "render/texture_tiles.h"
#include "render/view_mesh.h"

namespace pl {

// A light map in the panorama's own projection and extent (lightmap_pass.h makes it). Its texture
// holds only the part where light can fall: texture texel (0, 0) is light-map texel (x0, y0).
struct LightLayer {
    unsigned texture = 0;
    int width = 0;  // the whole light map's texels (the panorama's extent at this resolution)
    int height = 0;
    int x0 = 0, y0 = 0;
    int tex_width = 0, tex_height = 0;
    // Where light can be, in light-map texels, x unwrapped (lit_x1 may pass width); a zero margin
    // around it inside the texture. lit_x1 - lit_x0 == width: the whole turn (then the texture
    // has one wrapped column on each side). Empty: nothing is lit, nothing is composited.
    int lit_x0 = 0, lit_x1 = 0, lit_y0 = 0, lit_y1 = 0;
    bool empty() const { return lit_x1 <= lit_x0 || lit_y1 <= lit_y0; }
    bool full_width() const { return lit_x1 - lit_x0 >= width; }
    // Where inside the lit rectangle light can be: cells of cell_size x cell_size light-map
    // texels from (lit_x0, lit_y0), row-major, 1 where some quad's bounds (with a margin) reach.
    // The view composites only on the mesh cells that meet a marked one (issue 12's fourth
    // round: the rectangle around a floor parallelogram is mostly dark). No cells (cell_size 0,
    // `exact`): the whole rectangle may be lit.
    int cell_size = 0, cells_x = 0, cells_y = 0;
    std::vector<unsigned char> cells;
    // Whether light can fall in [ax, bx] x [ay, by], light-map texels relative to (lit_x0,
    // lit_y0) (x in the lit rectangle's own turn). Outside the rectangle: false.
    bool may_be_lit(double ax, double bx, double ay, double by) const;
};

// Marks `layer`'s cells (layer.cell_size, its lit rectangle set) that convex quads reach, each
// widened by `margin` texels: light-map texel coordinates (x anywhere round the circle), the
// corners in order round the quad.
using TexelQuad = std::array<glm::dvec2, 4>;
void mark_lit_cells(const std::vector<TexelQuad>& quads, double margin, LightLayer* layer);

enum class Composite { multiply, alpha };
struct CompositeOptions {
    Composite mode = Composite::multiply;
    // multiply: photo * (1 + gain * light) in linear light. 2.5: a wall facing the sun gets 3.5x
    // the room's own light (x1.77 in encoded value): a clear sun patch that clips only pale paint.
    double gain = 2.5;
    glm::dvec3 colour{1.0, 0.96, 0.88}; // alpha: the sunlight colour blended in at alpha = gain * light
};

// Benchmark probes (`panolight bench render` only): each leaves one part of the view pass's
// per-pixel work out, so that a row's cost against the full view says what that part costs.
// Anything but none draws a wrong picture.
enum class ViewProbe {
    none,
    bilinear_everywhere, // no trilinear bands: aliased where the view minifies
    no_row_correction,   // the interpolated texture coordinate as it comes: rows off by the sag
    no_texture,          // no photo fetch: the coordinate as a colour (raster and varyings alone)
    // The same picture drawn as before issue 12's fifth round (baselines in the same run):
    interpolated_terms,  // GLES 3 too interpolates ks, p, kq and the light map's four (GLES 2's form)
    span_trilinear,      // trilinear on every cell of a row span that may minify, not per cell
    round4,              // both
    rows_kept,           // a cylindrical panorama drawn with the row term too (before the seventh round)
    no_cull,             // every cell of the view's (u, y) range, off-screen ones too (before the sixth round)
    columns_64,          // 64 columns a turn, as before the eighth round (the same picture: the terms correct both)
};

// Which of the view's programs a draw uses: the mesh's plain fetch or, with `exact`, the
// per-pixel shader (the caps near a pole); with or without the light map composited in `mode`;
// `poles` for the per-pixel shader on an equirectangular panorama; the bench's probes and the
// row term left out (`no_rows`) on the mesh. draw() and warm_up() both name their programs through this key, so the warm-up's list
// is the draw's own.
struct ViewProgramKey {
    bool exact = false;
    bool light = false;
    Composite mode = Composite::multiply;
    bool poles = false;
    ViewProbe probe = ViewProbe::none;
    bool no_rows = false; // the mesh without the row term (a cylindrical panorama)
};
// The key's #defines (view_mesh.frag.glsl, view.frag.glsl).
std::string view_program_defines(const ViewProgramKey& key);

class ViewPass {
public:
    ViewPass() = default;
    ViewPass(const ViewPass&) = delete;
    ViewPass& operator=(const ViewPass&) = delete;
    ~ViewPass();
    bool init(const GlCaps& caps, std::string* error);
    // Draws `pano` through `camera` (used as given: clamp it first) into framebuffer `fb` of
    // width x height. `light` may be null (photo only).
    bool draw(const PanoramaTexture& pano, const PanoramaFrame& frame, const Camera& camera, unsigned fb, int width,
              int height, const LightLayer* light, const CompositeOptions& composite, std::string* error);
    int tiles_drawn() const { return tiles_drawn_; }
    // Draws every combination of program, tile texture and min filter that a later draw() of
    // `pano` in `frame` with `composite` can use, once each, into pixel (0, 0) of `fb` only
    // (scissored), each lit program once with each of `light_shapes` (a light map's texture in
    // each static state it can have, LightTextureShapes): GL drivers compile a shader variant
    // at the first draw with a new combination of program and state (llvmpipe's variant key
    // holds the framebuffer's format, the blend state and each sampler's filter, format and
    // power-of-two sides), and under TCG one such compile stalled a frame for a second
    // (docs/hwsim.md, Known issues). Returns the draws made, or -1 and `error`.
    int warm_up(const PanoramaTexture& pano, const PanoramaFrame& frame, unsigned fb, int width, int height,
                const CompositeOptions& composite, const std::vector<LightLayer>& light_shapes, std::string* error);
    // Of the last draw: mesh vertices and triangles, whether the photo was sampled bilinear only
    // (the whole view magnified) and whether per-pixel caps were drawn.
    int mesh_vertices() const { return mesh_vertices_; }
    int mesh_triangles() const { return mesh_triangles_; }
    int trilinear_triangles() const { return trilinear_triangles_; } // of the last draw's mesh (caps not counted)
    bool bilinear_only() const { return bilinear_only_; }
    bool caps_drawn() const { return caps_drawn_; }
    void set_probe(ViewProbe probe) { probe_ = probe; }
    // Composite on every mesh cell inside the lit rectangle, not only on those light can fall on
    // (the tests' reference; LightLayer::cells).
    void set_whole_rect_composite(bool on) { whole_rect_ = on; }
    // Of the last draw: the lit mesh cells (drawn with the composite) and all cells inside the lit rectangle.
    int lit_cells() const { return lit_cells_; }

private:
    // The program for these #defines, built on first use (null and build_error_ on failure):
    // the mesh's plain fetch, or with PL_EXACT the per-pixel shader.
    const GlProgram* program(const ViewProgramKey& key);
    // The framebuffer and the fixed state every view draw uses (no blend, no depth test).
    void bind_target(unsigned fb, int width, int height);
    // The min filters a mesh piece of `pano` may be drawn with (false: bilinear, true: trilinear).
    std::vector<bool> mesh_filters(const PanoramaTexture& pano) const;
    void upload_mesh(const std::vector<MeshVertex>& vertices, const std::vector<unsigned short>& indices);
    void draw_piece(const PanoramaTexture& pano, int tile, int first_vertex, int first_index, int index_count);
    int warm_up_program(const ViewProgramKey& key, const PanoramaTexture& pano, const PanoramaFrame& frame,
                        const CameraRays& rays, int width, int height, const CompositeOptions& composite,
                        const std::vector<const LightLayer*>& lights);
    void set_camera(const GlProgram& prog, const CameraRays& rays, int width, int height);
    bool draw_caps(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays, int width,
                   int height, const LightLayer* light, const CompositeOptions& composite, size_t cap_count,
                   std::string* error);
    void set_min_filter(const PanoramaTexture& pano, bool trilinear);
    GlCaps caps_;
    std::map<std::string, std::unique_ptr<GlProgram>> programs_;
    std::string build_error_;
    unsigned vbo_ = 0, ibo_ = 0, cap_vbo_ = 0;
    int tiles_drawn_ = 0;
    int mesh_vertices_ = 0, mesh_triangles_ = 0, trilinear_triangles_ = 0;
    bool bilinear_only_ = false, caps_drawn_ = false;
    ViewProbe probe_ = ViewProbe::none;
    bool whole_rect_ = false;
    int lit_cells_ = 0;
    // The min filter each tile texture has now (glTexParameteri only on a change).
    std::map<unsigned, bool> trilinear_now_;
};

// The fullscreen triangle both passes draw (attribute 0, vec2 NDC).
unsigned make_fullscreen_triangle();

} // namespace pl
