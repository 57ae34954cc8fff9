// egl_context.cpp: shared EGL helpers for the display backends (see egl_context.h).
#include "display/egl_context.h"
#include <GLES2/gl2.h>
#include <cstring>
#include <iterator>
#include <vector>
#include "base/log.h"

namespace pl {

bool has_extension(const char* list, const char* name) {
    if (!list || !name) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool starts = p == list || p[-1] == ' ';
        const bool ends = p[n] == ' ' || p[n] == '\0';
        if (starts && ends) return true;
    }
    return false;
}

const char* egl_error_name(EGLint code) {
    switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error";
    }
}

std::string egl_failure(const char* what) {
    return std::string(what) + ": " + egl_error_name(eglGetError());
}

bool egl_initialize(EGLDisplay display, std::string* error) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY) {
        *error = "no EGL display";
        return false;
    }
    if (!eglInitialize(display, &major, &minor)) {
        *error = egl_failure("eglInitialize");
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API)) {
        *error = egl_failure("eglBindAPI(EGL_OPENGL_ES_API)");
        return false;
    }
    PL_DEBUG("EGL %d.%d, vendor %s", major, minor, eglQueryString(display, EGL_VENDOR));
    return true;
}

namespace {
bool choose_with_bits(EGLDisplay display, EGLint surface_type, EGLint native_visual, EGLint r, EGLint g,
                      EGLint b, EGLint a, EGLConfig* out) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE, surface_type, EGL_RED_SIZE, r, EGL_GREEN_SIZE, g,
                              EGL_BLUE_SIZE, b, EGL_ALPHA_SIZE, a, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT,
                              EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, attribs, nullptr, 0, &count) || count <= 0) return false;
    EGLConfig configs[64];
    if (count > 64) count = 64;
    if (!eglChooseConfig(display, attribs, configs, count, &count)) return false;
    // eglChooseConfig sorts deeper colour first; take the first with exactly the asked bits.
    for (EGLint i = 0; i < count; ++i) {
        EGLint cr = 0, cg = 0, cb = 0, ca = 0, visual = 0;
        eglGetConfigAttrib(display, configs[i], EGL_RED_SIZE, &cr);
        eglGetConfigAttrib(display, configs[i], EGL_GREEN_SIZE, &cg);
        eglGetConfigAttrib(display, configs[i], EGL_BLUE_SIZE, &cb);
        eglGetConfigAttrib(display, configs[i], EGL_ALPHA_SIZE, &ca);
        eglGetConfigAttrib(display, configs[i], EGL_NATIVE_VISUAL_ID, &visual);
        if (cr != r || cg != g || cb != b || (a > 0 && ca != a)) continue;
        if (native_visual >= 0 && visual != native_visual) continue;
        *out = configs[i];
        return true;
    }
    return false;
}
} // namespace

bool egl_choose_config(EGLDisplay display, EGLint surface_type, EGLint native_visual, EGLConfig* out,
                       std::string* error) {
    if (choose_with_bits(display, surface_type, native_visual, 8, 8, 8, 8, out)) return true;
    if (choose_with_bits(display, surface_type, native_visual, 8, 8, 8, 0, out)) return true;
    if (choose_with_bits(display, surface_type, native_visual, 5, 6, 5, 0, out)) {
        PL_WARN("EGL: no 8/8/8/8 config, using RGB565");
        return true;
    }
    *error = "eglChooseConfig: no GLES 2 config with 8/8/8/8 or 5/6/5 colour bits";
    return false;
}

EGLContext egl_create_gles_context(EGLDisplay display, EGLConfig config, std::string* error) {
    const char* exts = eglQueryString(display, EGL_EXTENSIONS);
    const bool create_context = has_extension(exts, "EGL_KHR_create_context");
    // Robustness where the driver has it: after a GPU reset every GL call fails with
    // GL_CONTEXT_LOST instead of doing something undefined, so the renderer's error checks see
    // it and the player exits for systemd to restart it (docs/reliability.md).
    const bool robust = has_extension(exts, "EGL_EXT_create_context_robustness");
    for (const bool with_reset : {robust, false}) {
        const EGLint reset[] = {EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_EXT, EGL_LOSE_CONTEXT_ON_RESET_EXT};
        auto attribs = [&](EGLint key, EGLint version) {
            std::vector<EGLint> a = {key, version};
            if (with_reset) a.insert(a.end(), std::begin(reset), std::end(reset));
            a.push_back(EGL_NONE);
            return a;
        };
        EGLContext ctx = EGL_NO_CONTEXT;
        if (create_context) ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs(EGL_CONTEXT_MAJOR_VERSION_KHR, 3).data());
        if (ctx == EGL_NO_CONTEXT) ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs(EGL_CONTEXT_CLIENT_VERSION, 2).data());
        if (ctx != EGL_NO_CONTEXT) {
            PL_DEBUG("EGL context: %s", with_reset ? "robust (lose context on reset)" : "no reset notification");
            return ctx;
        }
        if (!with_reset) break;
    }
    *error = egl_failure("eglCreateContext (GLES 3 and GLES 2)");
    return EGL_NO_CONTEXT;
}

void log_gl_context(const char* backend) {
    PL_DEBUG("%s: %s, %s", backend, reinterpret_cast<const char*>(glGetString(GL_VERSION)),
             reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
}

} // namespace pl

#include <cstdio>
namespace pl {
std::string hex_code(unsigned code) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", code);
    return buf;
}
} // namespace pl
