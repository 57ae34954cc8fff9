// kms_gbm_egl.cpp: GBM surface + EGL on GBM (see kms_gbm_egl.h). Follows kmscube's order:
// gbm device -> EGL display on it -> config by native visual -> gbm surface -> EGL surface.
#include "display/kms_gbm_egl.h"

#include <EGL/eglext.h>
#include <drm_fourcc.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstring>

#include "base/log.h"
#include "display/egl_context.h"

namespace pl {

namespace {

struct FramebufferTag {
    int drm_fd;
    uint32_t fb_id;
};

void destroy_framebuffer(gbm_bo*, void* data) {
    auto* tag = static_cast<FramebufferTag*>(data);
    if (tag->fb_id) drmModeRmFB(tag->drm_fd, tag->fb_id);
    delete tag;
}

EGLDisplay gbm_platform_display(gbm_device* device) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client && (has_extension(client, "EGL_KHR_platform_gbm") || has_extension(client, "EGL_MESA_platform_gbm"))) {
        auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display) return get_platform_display(EGL_PLATFORM_GBM_KHR, device, nullptr);
    }
    // Old EGL: the native display is the gbm device itself.
    return eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(device));
}

} // namespace

bool gbm_egl_open(int drm_fd, int width, int height, GbmEgl* g, std::string* error) {
    g->width = width;
    g->height = height;
    g->device = gbm_create_device(drm_fd);
    if (!g->device) {
        *error = "gbm_create_device failed";
        return false;
    }
    g->display = gbm_platform_display(g->device);
    if (g->display == EGL_NO_DISPLAY) {
        *error = egl_failure("eglGetPlatformDisplay(EGL_PLATFORM_GBM_KHR)");
        return false;
    }
    if (!egl_initialize(g->display, error)) return false;
    if (!egl_choose_config(g->display, EGL_WINDOW_BIT, static_cast<EGLint>(g->format), &g->config, error)) {
        *error += " (with native visual XRGB8888)";
        return false;
    }
    g->context = egl_create_gles_context(g->display, g->config, error);
    if (g->context == EGL_NO_CONTEXT) return false;
    g->surface = gbm_surface_create(g->device, static_cast<uint32_t>(width), static_cast<uint32_t>(height), g->format,
                                    GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
    if (!g->surface) {
        *error = "gbm_surface_create " + std::to_string(width) + "x" + std::to_string(height) + " XRGB8888: " +
                 std::strerror(errno);
        return false;
    }
    g->egl_surface = eglCreateWindowSurface(g->display, g->config, reinterpret_cast<EGLNativeWindowType>(g->surface), nullptr);
    if (g->egl_surface == EGL_NO_SURFACE) {
        *error = egl_failure("eglCreateWindowSurface on the GBM surface");
        return false;
    }
    if (!eglMakeCurrent(g->display, g->egl_surface, g->egl_surface, g->context)) {
        *error = egl_failure("eglMakeCurrent");
        return false;
    }
    log_gl_context("kms");
    return true;
}

void gbm_egl_close(GbmEgl* g) {
    if (g->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(g->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (g->egl_surface != EGL_NO_SURFACE) eglDestroySurface(g->display, g->egl_surface);
        if (g->context != EGL_NO_CONTEXT) eglDestroyContext(g->display, g->context);
        eglTerminate(g->display);
    }
    if (g->surface) gbm_surface_destroy(g->surface); // destroys the bos: their framebuffers go too
    if (g->device) gbm_device_destroy(g->device);
    *g = GbmEgl{};
}

gbm_bo* gbm_egl_swap(GbmEgl* g, std::string* error) {
    if (!eglSwapBuffers(g->display, g->egl_surface)) {
        *error = egl_failure("eglSwapBuffers");
        return nullptr;
    }
    gbm_bo* bo = gbm_surface_lock_front_buffer(g->surface);
    if (!bo) *error = "gbm_surface_lock_front_buffer failed (all buffers in use?)";
    return bo;
}

void gbm_egl_release(GbmEgl* g, gbm_bo* bo) {
    if (bo) gbm_surface_release_buffer(g->surface, bo);
}

uint32_t gbm_bo_framebuffer(int drm_fd, gbm_bo* bo, std::string* error) {
    if (auto* tag = static_cast<FramebufferTag*>(gbm_bo_get_user_data(bo))) return tag->fb_id;
    const uint32_t width = gbm_bo_get_width(bo), height = gbm_bo_get_height(bo), format = gbm_bo_get_format(bo);
    uint32_t handles[4] = {}, strides[4] = {}, offsets[4] = {};
    uint64_t modifiers[4] = {};
    const uint64_t modifier = gbm_bo_get_modifier(bo);
    const int planes = gbm_bo_get_plane_count(bo);
    for (int i = 0; i < planes && i < 4; ++i) {
        handles[i] = gbm_bo_get_handle_for_plane(bo, i).u32;
        strides[i] = gbm_bo_get_stride_for_plane(bo, i);
        offsets[i] = gbm_bo_get_offset(bo, i);
        modifiers[i] = modifier;
    }
    uint32_t fb_id = 0;
    int ret = -EINVAL;
    if (modifier != DRM_FORMAT_MOD_INVALID)
        ret = drmModeAddFB2WithModifiers(drm_fd, width, height, format, handles, strides, offsets, modifiers, &fb_id,
                                         DRM_MODE_FB_MODIFIERS);
    if (ret != 0) ret = drmModeAddFB2(drm_fd, width, height, format, handles, strides, offsets, &fb_id, 0);
    if (ret != 0) {
        *error = std::string("drmModeAddFB2: ") + std::strerror(-ret);
        return 0;
    }
    gbm_bo_set_user_data(bo, new FramebufferTag{drm_fd, fb_id}, destroy_framebuffer);
    return fb_id;
}

} // namespace pl
