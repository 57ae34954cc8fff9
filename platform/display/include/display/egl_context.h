// egl_context.h: the EGL steps every backend shares (config choice, GLES 3 -> 2 context,
// extension checks, error names). Internal to platform/display.
#pragma once
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <string>

namespace pl {

bool has_extension(const char* extension_list, const char* name);
const char* egl_error_name(EGLint code);
// "what: EGL_BAD_ALLOC" from eglGetError().
std::string egl_failure(const char* what);

// eglInitialize + eglBindAPI(EGL_OPENGL_ES_API).
bool egl_initialize(EGLDisplay display, std::string* error);

// A config with 8/8/8/8 colour bits (exactly 8, so readbacks match between backends), else
// 5/6/5. `surface_type` is EGL_WINDOW_BIT, EGL_PBUFFER_BIT or 0 (surfaceless).
// `native_visual` >= 0 asks for that X visual / GBM format.
bool egl_choose_config(EGLDisplay display, EGLint surface_type, EGLint native_visual, EGLConfig* out,
                       std::string* error);

// A GLES 3 context, else GLES 2. `config` may be EGL_NO_CONFIG_KHR where supported.
EGLContext egl_create_gles_context(EGLDisplay display, EGLConfig config, std::string* error);

// Logs GL_VERSION / GL_RENDERER once the context is current.
void log_gl_context(const char* backend);

} // namespace pl

namespace pl {
// "0x0506" for GL / EGL codes in messages.
std::string hex_code(unsigned code);
} // namespace pl
