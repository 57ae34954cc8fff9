// kms_gbm_egl.h: a GBM scanout surface on the DRM device and EGL on top of it
// (EGL_PLATFORM_GBM_KHR, a config whose native visual is the GBM format), plus the
// framebuffer id of each GBM buffer, made once and cached on the buffer's user data.
#pragma once
#include <EGL/egl.h>
#include <gbm.h>

#include <cstdint>
#include <string>

namespace pl {

struct GbmEgl {
    gbm_device* device = nullptr;
    gbm_surface* surface = nullptr;
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface egl_surface = EGL_NO_SURFACE;
    int width = 0, height = 0;
    uint32_t format = GBM_FORMAT_XRGB8888;
};

// Creates everything and makes the context current.
bool gbm_egl_open(int drm_fd, int width, int height, GbmEgl* out, std::string* error);
void gbm_egl_close(GbmEgl* g);
// eglSwapBuffers, then locks the new front buffer for scanout (nullptr + error on failure).
gbm_bo* gbm_egl_swap(GbmEgl* g, std::string* error);
void gbm_egl_release(GbmEgl* g, gbm_bo* bo);
// The DRM framebuffer of `bo` (drmModeAddFB2[WithModifiers]), 0 + error on failure. Removed
// with drmModeRmFB when GBM destroys the buffer.
uint32_t gbm_bo_framebuffer(int drm_fd, gbm_bo* bo, std::string* error);

} // namespace pl
