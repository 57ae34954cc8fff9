// lightmap_pass.h: the light map (the paper's light texture map), drawn into a panorama-space
// FBO (the panorama's own projection and vertical extent) whenever the light, the scene or the
// options change, and never otherwise. Methods: paper / quads draw compute_highlight()'s quads
// (irradiance per vertex x diffuse light texture x window alpha); exact tests every texel
// against light_beams() in the fragment shader. Mask mode: 1 where a texel centre is lit.
// The texture holds only the lit rectangle (quads' bounds and a zero margin; exact: the whole map)
// in one channel where the GPU renders to R8 (GLES 3), and each redraw clears only the rectangle
// the last and the new map used.
#pragma once
#include <string>
#include <vector>
#include "geometry/highlight.h"
#include "render/gl_program.h"
#include "render/view_pass.h"

namespace pl {

enum class WindowAlpha { none, mullions, soft_edge };
bool parse_window_alpha(const std::string& s, WindowAlpha* out);

struct LightmapOptions {
    Method method = Method::quads;
    bool mask = false;       // 255/0 where the texel centre is lit, no penumbra
    bool sun_disc = false;   // exact + sun: soften edges by the sun's 0.53 degree disc
    WindowAlpha window_alpha = WindowAlpha::none;
    TessOptions tess;
    bool operator==(const LightmapOptions&) const = default;
};

// A light map's texture of width x height: one channel where the GPU renders to R8 (GLES 3),
// else RGBA; bilinear, clamped to its edges. The one place that makes them (the pass, the warm-up).
// A nonzero `texture` gets the new storage (its name kept), else a new one is made.
unsigned make_light_texture(const GlCaps& caps, int width, int height, unsigned texture = 0);

// Light-map textures in each static state a light map's texture can take, for the view's warm-up
// (ViewPass::warm_up): llvmpipe's shader-variant key holds whether each side of a sampled texture
// is a power of two (gallivm's lp_sampler_static_texture_state: pot_width, pot_height), and a
// light map's texture follows its lit rectangle in steps of 64 (64, 128, 256 are powers of two,
// 192, 320 are not), so a turn of the knob can bring a shape the view has not sampled yet.
class LightTextureShapes {
public:
    explicit LightTextureShapes(const GlCaps& caps);
    ~LightTextureShapes();
    LightTextureShapes(const LightTextureShapes&) = delete;
    LightTextureShapes& operator=(const LightTextureShapes&) = delete;
    const std::vector<LightLayer>& layers() const { return layers_; }

private:
    std::vector<LightLayer> layers_;
};

class LightmapPass {
public:
    LightmapPass() = default;
    LightmapPass(const LightmapPass&) = delete;
    LightmapPass& operator=(const LightmapPass&) = delete;
    ~LightmapPass();
    bool init(const GlCaps& caps, std::string* error);
    // Redraws the width x height light map when anything it depends on changed. `redrawn` (may
    // be null) says whether it did. Leaves framebuffer 0 bound.
    bool update(const Scene& scene, const Light& light, const LightmapOptions& options, int width, int height,
                bool* redrawn, std::string* error);
    const LightLayer& layer() const { return layer_; }
    // Draws the program `options` select once, into a scratch texel of a target of the light
    // map's own format with the pass's blend state, so that its shader variant is compiled
    // before a redraw needs it (a first light that lights nothing draws no quad). The map
    // itself is left as it is. Returns the draws made, or -1 and `error`.
    int warm_up(const Scene& scene, const Light& light, const LightmapOptions& options, std::string* error);
    int redraw_count() const { return redraw_count_; }
    int quads_drawn() const { return quads_drawn_; }
    // The whole map (the lit rectangle put in place, zero elsewhere), row 0 at the top: mask
    // mode 1 byte per texel (0/255), else RGB (grey).
    bool read_back(std::vector<unsigned char>* out, int* channels, std::string* error) const;
    // Bytes of the light-map texture (its allocation).
    size_t texture_bytes() const;
    // `bench render --probes` only: redraws clear and bind as usual but draw no quad (a dark,
    // wrong map), so that the light-map row's gap to this one is the quads' fill.
    void set_probe_no_quads(bool on) { probe_no_quads_ = on; }

    // What a map is drawn from: a redraw happens when any of it differs.
    struct Inputs {
        Room room;
        std::vector<Window> windows;
        PanoramaFrame frame;
        Light light;
        LightmapOptions options;
        int width = 0, height = 0;
        bool operator==(const Inputs&) const = default;
    };

private:
    bool ensure_capacity(int width, int height, std::string* error);
    // Both draw into the bound framebuffer for the map `map` (its extent and texture's size);
    // `once`: at least one draw, even when no beam comes through a window (the warm-up).
    bool draw_quads(const Highlight& h, const LightmapOptions& options, const LightLayer& map);
    bool draw_exact(const Scene& scene, const Light& light, const LightmapOptions& options, const LightLayer& map,
                    std::string* error, bool once = false);
    void make_window_textures(WindowAlpha alpha);

    GlCaps caps_;
    GlProgram quads_, quads_plain_, quads_mask_, exact_, exact_mask_;
    int max_planes_ = 0;
    unsigned fbo_ = 0, vbo_ = 0, quad_vbo_ = 0, diffuse_ = 0, alpha_ = 0;
    WindowAlpha alpha_kind_ = WindowAlpha::none;
    LightLayer layer_;
    int used_w_ = 0, used_h_ = 0; // texels of the texture the current map uses, from (0, 0)
    bool mask_ = false;
    int redraw_count_ = 0;
    int quads_drawn_ = 0;
    bool valid_ = false;
    bool probe_no_quads_ = false;
    Inputs drawn_;
};

// The lit rectangle of a highlight on a width x height light map (LightLayer's lit_* and origin):
// the quads' columns marked round the circle with a 2-texel margin, the longest unmarked run left
// out. Nothing lit: an empty rectangle. Exposed for the tests.
void highlight_bounds(const Highlight& h, int width, int height, LightLayer* out);

} // namespace pl
