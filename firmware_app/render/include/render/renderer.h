// renderer.h: the renderer in one object, for the run loop and the commands: a panorama
// (loaded and tiled once), an optional scene light (light map redrawn only when it changes),
// and a frame drawn through a camera into any framebuffer. Needs a current GLES context
// (a pl::Display) for its whole life.
#pragma once
#include <optional>
#include <string>
#include "render/camera.h"
#include "render/gl_program.h"
#include "render/image_load.h"
#include "render/image_mips.h"
#include "render/lightmap_pass.h"
#include "render/texture_tiles.h"
#include "render/view_pass.h"
#include "scene/scene.h"

namespace pl {

struct RendererOptions {
    int max_texture_size = 0;   // > 0: tile at this size or less (debug); else GL's maximum
    bool clamp_view = true;     // false: draw the camera as given (tests that aim at single texels)
    int lightmap_width = 0;     // 0: the panorama's width, at most 4096 (and the GPU's limit)
    int lightmap_height = 0;    // 0: keeps the panorama's aspect
    LightmapOptions lightmap;
    CompositeOptions composite;
    ImageLoadOptions image;
};

class PanoramaRenderer {
public:
    bool init(const RendererOptions& options, std::string* error);
    // `mips`: levels 1-4 built beforehand (image_mips.h); without them upload_panorama builds them.
    bool load_panorama(const Image& image, const PanoramaFrame& frame, std::string* error,
                       const std::vector<Image>* mips = nullptr);
    bool load_panorama_file(const std::string& path, const PanoramaFrame& frame, std::string* error);
    // Loads scene.panorama and keeps the scene for the light map.
    bool load_scene(const Scene& scene, std::string* error);
    // The texture storage for a width x height panorama, made before its pixels are there
    // (reserve_panorama in texture_tiles.h); the next load_panorama uses it.
    void reserve_panorama(int width, int height);
    // Whether a width x height panorama's upload takes its mip levels from the CPU chain here.
    bool uses_cpu_mips(int width, int height) const;
    // The same with the panorama already decoded (PanoramaPrefetch); its pixels are freed here.
    bool load_scene(const Scene& scene, DecodedPanorama&& pixels, std::string* error);
    // Sets (or, with nullopt, removes) the light. The light map is redrawn only when the light,
    // scene or light-map options differ from the last drawn ones.
    bool set_light(const std::optional<Light>& light, std::string* error);
    void set_composite(const CompositeOptions& c) { options_.composite = c; }
    // The camera as it will be drawn: clamped to the panorama (camera.h).
    Camera clamp(const Camera& camera, int width, int height) const;
    // Draws the clamped camera's view into framebuffer `fb` (display->framebuffer()).
    bool draw(unsigned fb, int width, int height, const Camera& camera, std::string* error);
    // Compiles every shader variant a later draw() or set_light() can need, by drawing each
    // combination once (ViewPass::warm_up, LightmapPass::warm_up): into pixel (0, 0) of `fb`, the
    // target draw() will be given, so that the next draw() covers it; the light map is left as
    // it is. Call it with the panorama (and scene) loaded. Returns the draws made, or -1 and `error`.
    int warm_up(unsigned fb, int width, int height, std::string* error);

    const GlCaps& caps() const { return caps_; }
    const PanoramaTexture& panorama() const { return pano_; }
    const PanoramaFrame& frame() const { return frame_; }
    const LightmapPass& lightmap() const { return lightmap_; }
    int tiles_drawn() const { return view_.tiles_drawn(); }
    const ViewPass& view() const { return view_; }
    void set_view_probe(ViewProbe probe) { view_.set_probe(probe); } // bench render's probe rows
    void set_whole_rect_composite(bool on) { view_.set_whole_rect_composite(on); } // tests' reference
    void set_lightmap_probe_no_quads(bool on) { lightmap_.set_probe_no_quads(on); } // bench render's probe row
    // Which sampling path the view uses: "gradients" (textureGrad), "implicit" (derivatives, the
    // seam-free u choice) or "bilinear" (no mipmaps).
    const char* sampling_path() const;
    ~PanoramaRenderer();

private:
    RendererOptions options_;
    GlCaps caps_;
    ViewPass view_;
    LightmapPass lightmap_;
    PanoramaTexture pano_;
    PanoramaFrame frame_;
    std::optional<Scene> scene_;
    bool light_on_ = false;
};

// "W", "WxH" -> ints; "a,b,c" -> doubles (command-line helpers shared by the commands).
bool parse_size(const std::string& s, int* w, int* h);
bool parse_doubles(const std::string& s, int count, double* out);

} // namespace pl
