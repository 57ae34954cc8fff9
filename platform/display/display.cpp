// display.cpp: backend choice (open_display) and the framebuffer readback every backend shares.
#include "display/display.h"
#include <GLES2/gl2.h>
#include <cstdlib>
#include <cstring>
#include "base/log.h"

namespace pl {

std::unique_ptr<Display> open_headless_display(const DisplayOptions& options, std::string* error);
#if PANOLIGHT_HAVE_X11_BACKEND
std::unique_ptr<Display> open_x11_display(const DisplayOptions& options, std::string* error);
#endif
#if PANOLIGHT_HAVE_KMS_BACKEND
std::unique_ptr<Display> open_kms_display(const DisplayOptions& options, std::string* error);
#endif

namespace {
std::unique_ptr<Display> open_named(const std::string& backend, const DisplayOptions& options, std::string* error) {
    if (backend == "headless") return open_headless_display(options, error);
    if (backend == "x11") {
#if PANOLIGHT_HAVE_X11_BACKEND
        return open_x11_display(options, error);
#else
        *error = "display backend 'x11' is not compiled in (libX11 was not found at configure time)";
        return nullptr;
#endif
    }
    if (backend == "kms") {
#if PANOLIGHT_HAVE_KMS_BACKEND
        return open_kms_display(options, error);
#else
        *error = "display backend 'kms' is not compiled in (gbm/libdrm were not found at configure time)";
        return nullptr;
#endif
    }
    *error = "unknown display backend '" + backend + "' (auto, kms, x11, headless)";
    return nullptr;
}
} // namespace

std::unique_ptr<Display> open_display(const DisplayOptions& options, std::string* error) {
    if (options.backend != "auto") return open_named(options.backend, options, error);
    std::string why;
#if PANOLIGHT_HAVE_KMS_BACKEND
    if (auto d = open_named("kms", options, &why)) return d;
    PL_DEBUG("display auto: kms: %s", why.c_str());
#endif
#if PANOLIGHT_HAVE_X11_BACKEND
    const char* x_display = std::getenv("DISPLAY");
    if (x_display && *x_display) {
        if (auto d = open_named("x11", options, &why)) return d;
        PL_DEBUG("display auto: x11: %s", why.c_str());
    }
#endif
    return open_named("headless", options, error);
}

bool read_framebuffer_rgba(const Display& display, std::vector<unsigned char>* rgba, std::string* error) {
    const int w = display.width(), h = display.height();
    rgba->assign(size_t(w) * size_t(h) * 4, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, display.framebuffer());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba->data());
    const GLenum gl_error = glGetError();
    if (gl_error != GL_NO_ERROR) {
        *error = std::string(display.name()) + ": glReadPixels failed (GL error " + std::to_string(gl_error) + ")";
        return false;
    }
    // GL's row 0 is the bottom; callers want the top first.
    const size_t stride = size_t(w) * 4;
    std::vector<unsigned char> row(stride);
    for (int y = 0; y < h / 2; ++y) {
        unsigned char* a = rgba->data() + size_t(y) * stride;
        unsigned char* b = rgba->data() + size_t(h - 1 - y) * stride;
        std::memcpy(row.data(), a, stride);
        std::memcpy(a, b, stride);
        std::memcpy(b, row.data(), stride);
    }
    return true;
}

} // namespace pl
