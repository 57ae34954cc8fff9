// frame_renderer.h: what the run loop needs from the renderer, in four calls. It wraps pl_render
// (panorama textures, light-map pass, view pass) and the geometry's compute_highlight, so the
// loop knows neither GL nor geometry details.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include "scene/scene.h"
#include "display/display.h"
#include "geometry/highlight.h"

namespace pl {

struct FrameRenderer;
class PanoramaPrefetch; // render/image_mips.h
struct FrameRendererDeleter { void operator()(FrameRenderer* r) const; };
using FrameRendererPtr = std::unique_ptr<FrameRenderer, FrameRendererDeleter>;

// Needs a current GLES context. Loads the scene's panorama (tiles it if needed): decoded here, or,
// with `prefetch`, taken from the worker that decoded it while the display and shaders started.
FrameRendererPtr frame_renderer_create(const Scene& scene, Method method, std::string* error,
                                       PanoramaPrefetch* prefetch = nullptr);
// Recomputes the highlight and redraws the light map. Returns the CPU microseconds spent. On a
// failure the last good light map stays; the error is logged once per change of it and counted.
double frame_renderer_set_light(FrameRenderer* r, const Light& light);
// Failed light-map updates since creation (the trace's lightmap_errors).
int64_t frame_renderer_lightmap_errors(const FrameRenderer* r);
// Draws the view into framebuffer `fbo` of size w x h.
bool frame_renderer_draw(FrameRenderer* r, unsigned fbo, int w, int h, double yaw_deg,
                         double pitch_deg, double fov_deg, std::string* error);
// Draws every shader combination the renderer can use later once, into pixel (0, 0) of
// framebuffer `fbo` (PanoramaRenderer::warm_up), so that no later frame compiles a shader
// variant. Returns the draws made, or -1 and `error`.
int frame_renderer_warm_up(FrameRenderer* r, unsigned fbo, int w, int h, std::string* error);
// Reads the display's framebuffer back and writes a PNG (row 0 at the top).
bool frame_renderer_screenshot(const Display& display, const std::string& path, std::string* error);

// Live GL objects (textures, buffers, framebuffers, renderbuffers, programs, shaders) among
// the first 4096 names of each kind: flat over a soak run unless GL objects leak. (Mesa does
// not reuse deleted names, so counting live ones is the honest test.)
int frame_renderer_gl_live_objects();

} // namespace pl
