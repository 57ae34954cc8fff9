// display_headless.cpp: the headless backend. EGL on the Mesa surfaceless platform (or, failing
// that, the EGL device platform), a context with no surface, and an FBO the frame is drawn into.
// Used by CI, `panolight render` and the benchmarks; present() finishes the frame and stamps it.
#include <GLES2/gl2.h>
#include <time.h>
#include <cstdlib>
#include <vector>
#include "base/log.h"
#include "display/display.h"
#include "display/egl_context.h"

namespace pl {
namespace {

int64_t monotonic_ns() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return int64_t(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

EGLDisplay surfaceless_display() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
    return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

// The first EGL device whose display initialises (EGL_EXT_device_enumeration).
EGLDisplay device_display(std::string* error) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_platform_device")) {
        *error = "EGL has neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device";
        return EGL_NO_DISPLAY;
    }
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!query_devices) {
        *error = "eglQueryDevicesEXT is missing";
        return EGL_NO_DISPLAY;
    }
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count) || count == 0) {
        *error = "eglQueryDevicesEXT: no EGL device";
        return EGL_NO_DISPLAY;
    }
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) {
            std::string init_error;
            if (egl_initialize(d, &init_error)) return d;
            PL_DEBUG("headless: EGL device %d: %s", int(i), init_error.c_str());
        }
    }
    *error = "no EGL device display initialises";
    return EGL_NO_DISPLAY;
}

class HeadlessDisplay final : public Display {
public:
    ~HeadlessDisplay() override {
        if (display_ != EGL_NO_DISPLAY) {
            if (context_ != EGL_NO_CONTEXT) {
                eglMakeCurrent(display_, surface_, surface_, context_);
                if (fbo_) glDeleteFramebuffers(1, &fbo_);
                if (colour_) glDeleteTextures(1, &colour_);
                eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
                eglDestroyContext(display_, context_);
            }
            if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
            eglTerminate(display_);
        }
    }

    bool open(const DisplayOptions& options, std::string* error) {
        if (options.width <= 0 || options.height <= 0 || options.width > 16384 || options.height > 16384) {
            *error = "headless: bad framebuffer size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height);
            return false;
        }
        width_ = options.width;
        height_ = options.height;
        display_ = surfaceless_display();
        const char* platform = "surfaceless";
        if (display_ != EGL_NO_DISPLAY) {
            std::string init_error;
            if (!egl_initialize(display_, &init_error)) {
                PL_DEBUG("headless: surfaceless platform: %s", init_error.c_str());
                display_ = EGL_NO_DISPLAY;
            }
        }
        if (display_ == EGL_NO_DISPLAY) {
            platform = "device";
            display_ = device_display(error);
            if (display_ == EGL_NO_DISPLAY) return false;
        }
        // PANOLIGHT_HEADLESS_PBUFFER=1: the frame goes into a pbuffer of the frame's size (the
        // default framebuffer) instead of an FBO. Mesa rasterizes a pbuffer, like a window or a
        // scanout buffer, y-inverted against an FBO, and interpolated values round differently
        // there (up to 2/255 on a pixel); the screen checks' reference (tests/hwsim/kms_host.sh,
        // tests/display/x11_screenshot.sh) renders this way to compare like with like.
        const char* pbuffer_env = std::getenv("PANOLIGHT_HEADLESS_PBUFFER");
        const bool window_like = pbuffer_env && std::string(pbuffer_env) == "1";
        const bool surfaceless =
            !window_like && has_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
        EGLConfig config = nullptr;
        if (!egl_choose_config(display_, surfaceless ? 0 : EGL_PBUFFER_BIT, -1, &config, error)) return false;
        context_ = egl_create_gles_context(display_, config, error);
        if (context_ == EGL_NO_CONTEXT) return false;
        if (!surfaceless) {
            const EGLint pbuffer_attribs[] = {EGL_WIDTH, window_like ? width_ : 1, EGL_HEIGHT,
                                              window_like ? height_ : 1, EGL_NONE};
            surface_ = eglCreatePbufferSurface(display_, config, pbuffer_attribs);
            if (surface_ == EGL_NO_SURFACE) {
                *error = egl_failure("headless: eglCreatePbufferSurface");
                return false;
            }
        }
        if (!eglMakeCurrent(display_, surface_, surface_, context_)) {
            *error = egl_failure("headless: eglMakeCurrent");
            return false;
        }
        if (window_like) {
            glViewport(0, 0, width_, height_);
            PL_INFO("headless: EGL %s platform, %dx%d pbuffer (PANOLIGHT_HEADLESS_PBUFFER=1)", platform, width_,
                    height_);
            log_gl_context("headless");
            return true;
        }
        // The frame goes into a texture-backed FBO: RGBA/UNSIGNED_BYTE textures are colour-
        // renderable on every GLES 2 implementation, an RGBA8 renderbuffer is not (OES_rgb8_rgba8).
        glGenTextures(1, &colour_);
        glBindTexture(GL_TEXTURE_2D, colour_);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            *error = "headless: framebuffer incomplete (status " + hex_code(status) + ")";
            return false;
        }
        glViewport(0, 0, width_, height_);
        PL_DEBUG("headless: EGL %s platform, %dx%d FBO", platform, width_, height_);
        log_gl_context("headless");
        return true;
    }

    const char* name() const override { return "headless"; }
    int width() const override { return width_; }
    int height() const override { return height_; }
    unsigned framebuffer() const override { return fbo_; }
    bool present(std::string* error) override {
        glFinish();
        const GLenum gl_error = glGetError();
        last_present_ns_ = monotonic_ns();
        if (gl_error != GL_NO_ERROR) {
            *error = "headless: GL error " + hex_code(gl_error) + " in the frame";
            return false;
        }
        return true;
    }
    int64_t last_present_ns() const override { return last_present_ns_; }

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
    GLuint fbo_ = 0;
    GLuint colour_ = 0;
    int width_ = 0;
    int height_ = 0;
    int64_t last_present_ns_ = 0;
};

} // namespace

std::unique_ptr<Display> open_headless_display(const DisplayOptions& options, std::string* error) {
    auto d = std::make_unique<HeadlessDisplay>();
    if (!d->open(options, error)) return nullptr;
    return d;
}

} // namespace pl
