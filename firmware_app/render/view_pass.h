// view_pass.h: the panorama view, one draw per visible tile (one draw when untiled): per-pixel
// camera ray -> panorama texel, explicit-gradient mip sampling (no seam at the azimuth wrap),
// and the light map composited over the photo.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <glm/glm.hpp>
#include "geometry/projection.h"
#include "render/camera.h"
#include "render/gl_program.h"
#include "render/texture_tiles.h"

namespace pl {

// A light map texture in the panorama's own projection and extent, `border` wrapped columns on
// each side (lightmap_pass.h makes them).
struct LightLayer {
    unsigned texture = 0;
    int width = 0;  // panorama-space columns (without the border)
    int height = 0;
    int border = 0;
};

enum class Composite { multiply, alpha };
struct CompositeOptions {
    Composite mode = Composite::multiply;
    // multiply: photo * (1 + gain * light) in linear light. 2.5: a wall facing the sun gets 3.5x
    // the room's own light (x1.77 in encoded value): a clear sun patch that clips only pale paint.
    double gain = 2.5;
    glm::dvec3 colour{1.0, 0.96, 0.88}; // alpha: the sunlight colour blended in at alpha = gain * light
};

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

private:
    // The program for these #defines, built on first use (null and build_error_ on failure).
    const GlProgram* program(const std::string& defines);
    GlCaps caps_;
    std::map<std::string, std::unique_ptr<GlProgram>> programs_;
    std::string build_error_;
    unsigned vbo_ = 0;
    int tiles_drawn_ = 0;
};

// Indices of the tiles a view can touch (conservative: a grid of rays with margins, every tile
// when a pole is in view). Exposed for the tests.
std::vector<int> visible_tiles(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays);

// The fullscreen triangle both passes draw (attribute 0, vec2 NDC).
unsigned make_fullscreen_triangle();

} // namespace pl
