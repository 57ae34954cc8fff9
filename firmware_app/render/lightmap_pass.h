// lightmap_pass.h: the light map (the paper's light texture map), drawn into a panorama-space
// FBO (the panorama's own projection and vertical extent) whenever the light, the scene or the
// options change, and never otherwise. Methods: paper / quads draw compute_highlight()'s quads
// (irradiance per vertex x diffuse light texture x window alpha); exact tests every texel
// against light_beams() in the fragment shader. Mask mode: 1 where a texel centre is lit.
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
    int redraw_count() const { return redraw_count_; }
    int quads_drawn() const { return quads_drawn_; }
    // The map without its border, row 0 at the top: mask mode 1 byte per texel (0/255), else RGB.
    bool read_back(std::vector<unsigned char>* out, int* channels, std::string* error) const;

private:
    bool ensure_target(int width, int height, std::string* error);
    bool draw_quads(const Scene& scene, const Light& light, const LightmapOptions& options, std::string* error);
    bool draw_exact(const Scene& scene, const Light& light, const LightmapOptions& options, std::string* error);
    void make_window_textures(WindowAlpha alpha);

    GlCaps caps_;
    GlProgram quads_, quads_mask_, exact_, exact_mask_;
    int max_planes_ = 0;
    unsigned fbo_ = 0, vbo_ = 0, quad_vbo_ = 0, diffuse_ = 0, alpha_ = 0;
    WindowAlpha alpha_kind_ = WindowAlpha::none;
    LightLayer layer_;
    bool mask_ = false;
    int redraw_count_ = 0;
    int quads_drawn_ = 0;
    // What the current map was drawn from.
    bool valid_ = false;
    Scene drawn_scene_;
    Light drawn_light_;
    LightmapOptions drawn_options_;
};

} // namespace pl
