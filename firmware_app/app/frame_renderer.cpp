// frame_renderer.cpp: the run loop's four renderer calls over pl_render's PanoramaRenderer.
#include "app/frame_renderer.h"
#include <GLES2/gl2.h>
#include <chrono>
#include "base/log.h"
#include "render/renderer.h"

namespace pl {

struct FrameRenderer {
    PanoramaRenderer renderer;
    std::string light_error;      // the last failure, logged once until it changes or clears
    int64_t light_errors = 0;     // failed light-map updates so far (the trace's lightmap_errors)
};

void FrameRendererDeleter::operator()(FrameRenderer* r) const { delete r; }

FrameRendererPtr frame_renderer_create(const Scene& scene, Method method, std::string* error,
                                       PanoramaPrefetch* prefetch) {
    FrameRendererPtr r(new FrameRenderer);
    RendererOptions opts;
    opts.lightmap.method = method;
    if (!r->renderer.init(opts, error)) return nullptr;
    if (!prefetch) return r->renderer.load_scene(scene, error) ? std::move(r) : nullptr;
    // The texture's storage while the worker decodes (its size from the file's header).
    const auto ms_since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    };
    const auto t_reserve = std::chrono::steady_clock::now();
    if (int w = 0, h = 0; read_image_size(scene.panorama.image, ImageLoadOptions{}, &w, &h)) {
        prefetch->set_mips_wanted(r->renderer.uses_cpu_mips(w, h)); // GLES 2: the worker skips the chain
        r->renderer.reserve_panorama(w, h);
    }
    const double reserve_ms = ms_since(t_reserve);
    DecodedPanorama pixels;
    if (!prefetch->take(&pixels, error)) return nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    if (!r->renderer.load_scene(scene, std::move(pixels), error)) return nullptr;
    PL_DEBUG("start-up: panorama decoded in %.1f ms and its mips built in %.1f ms on a worker; meanwhile its "
             "texture storage made in %.1f ms; then waited %.1f ms for it, uploaded in %.1f ms",
             prefetch->decode_ms(), prefetch->mips_ms(), reserve_ms, prefetch->waited_ms(), ms_since(t0));
    return r;
}

double frame_renderer_set_light(FrameRenderer* r, const Light& light) {
    const auto t0 = std::chrono::steady_clock::now();
    std::string error;
    if (r->renderer.set_light(light, &error)) {
        r->light_error.clear();
    } else {
        // The last good light map stays on screen; the error is logged once per change of it
        // (not every frame of a moving sun) and counted for the trace.
        ++r->light_errors;
        if (error != r->light_error) PL_ERROR("light map: %s (the last good light map stays)", error.c_str());
        r->light_error = error;
    }
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

int64_t frame_renderer_lightmap_errors(const FrameRenderer* r) { return r->light_errors; }

bool frame_renderer_draw(FrameRenderer* r, unsigned fbo, int w, int h, double yaw_deg, double pitch_deg,
                         double fov_deg, std::string* error) {
    Camera cam;
    cam.yaw_deg = yaw_deg;
    cam.pitch_deg = pitch_deg;
    cam.vfov_deg = fov_deg;
    return r->renderer.draw(fbo, w, h, cam, error);
}

int frame_renderer_warm_up(FrameRenderer* r, unsigned fbo, int w, int h, std::string* error) {
    return r->renderer.warm_up(fbo, w, h, error);
}

bool frame_renderer_screenshot(const Display& display, const std::string& path, std::string* error) {
    std::vector<unsigned char> rgba;
    if (!read_framebuffer_rgba(display, &rgba, error)) return false;
    return save_png(path, display.width(), display.height(), 4, rgba.data(), error);
}

int frame_renderer_gl_live_objects() {
    int live = 0;
    for (GLuint name = 1; name <= 4096; ++name) {
        live += glIsTexture(name) + glIsBuffer(name) + glIsFramebuffer(name) + glIsRenderbuffer(name) +
                glIsProgram(name) + glIsShader(name);
    }
    return live;
}

} // namespace pl
