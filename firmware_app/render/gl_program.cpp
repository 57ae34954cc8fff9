// gl_program.cpp: GL capability query and shader program building (see gl_program.h).
#include "render/gl_program.h"
#include <GLES3/gl32.h>
#include <GLES2/gl2ext.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include "base/log.h"
#include "render/embedded_shaders.h"

namespace pl {
namespace {

bool has_gl_extension(const char* name) {
    const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

bool disabled(const char* feature) {
    const char* env = std::getenv("PANOLIGHT_GL_DISABLE");
    if (!env) return false;
    std::string list = std::string(",") + env + ",";
    return list.find(std::string(",") + feature + ",") != std::string::npos;
}

std::string preamble(const GlCaps& caps, bool fragment) {
    std::string s;
    if (caps.gles_major >= 3) {
        s = "#version 300 es\n#define PL_GLES3 1\n";
        s += fragment ? "#define PL_VARYING in\n#define PL_FRAG_COLOUR pl_frag_colour\n"
                      : "#define PL_VARYING out\n#define PL_ATTRIBUTE in\n";
        s += "#define PL_TEX(s, c) texture(s, c)\n#define PL_TEXGRAD(s, c, dx, dy) textureGrad(s, c, dx, dy)\n";
    } else {
        s = "#version 100\n";
        if (fragment && caps.explicit_gradients) s += "#extension GL_EXT_shader_texture_lod : require\n";
        if (fragment && caps.derivatives) s += "#extension GL_OES_standard_derivatives : require\n";
        s += fragment ? "#define PL_VARYING varying\n#define PL_FRAG_COLOUR gl_FragColor\n"
                      : "#define PL_VARYING varying\n#define PL_ATTRIBUTE attribute\n";
        s += "#define PL_TEX(s, c) texture2D(s, c)\n";
        // Without explicit gradients the photo has no mipmaps (see docs/rendering.md), so the
        // implicit-LOD lookup is only ever a bilinear fetch.
        s += caps.explicit_gradients ? "#define PL_TEXGRAD(s, c, dx, dy) texture2DGradEXT(s, c, dx, dy)\n"
                                     : "#define PL_TEXGRAD(s, c, dx, dy) texture2D(s, c)\n";
    }
    if (caps.explicit_gradients) s += "#define PL_HAVE_GRAD 1\n";
    s += "#ifdef GL_FRAGMENT_PRECISION_HIGH\nprecision highp float;\n#else\nprecision mediump float;\n#endif\n";
    if (!fragment) s += "precision highp float;\n";
    if (fragment && caps.gles_major >= 3) s += "out vec4 pl_frag_colour;\n";
    return s;
}

bool compile(GLenum type, const std::string& source, const std::string& label, GLuint* out, std::string* error) {
    GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        for (char* c = log; *c; ++c)
            if (*c == '\n') *c = ' ';
        *error = "shader " + label + ": " + log;
        glDeleteShader(shader);
        return false;
    }
    *out = shader;
    return true;
}

} // namespace

GlCaps query_gl_caps() {
    GlCaps caps;
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    caps.version = version ? version : "";
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    caps.renderer = renderer ? renderer : "";
    int major = 2, minor = 0;
    if (version && std::sscanf(version, "OpenGL ES %d.%d", &major, &minor) == 2) {
        caps.gles_major = major;
        caps.gles_minor = minor;
    }
    if (disabled("gles3")) caps.gles_major = 2;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &caps.max_texture_size);
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &caps.max_fragment_uniform_vectors);
    caps.npot_full = (caps.gles_major >= 3 || has_gl_extension("GL_OES_texture_npot")) && !disabled("npot");
    caps.explicit_gradients =
        (caps.gles_major >= 3 || has_gl_extension("GL_EXT_shader_texture_lod")) && !disabled("grad");
    caps.derivatives =
        (caps.gles_major >= 3 || has_gl_extension("GL_OES_standard_derivatives")) && !disabled("derivatives");
    if (const char* en = std::getenv("PANOLIGHT_GL_ENABLE"); en && std::string(en).find("implicit-mipmaps") != std::string::npos)
        caps.implicit_mipmaps = caps.derivatives && !caps.explicit_gradients;
    if (const char* en = std::getenv("PANOLIGHT_GL_ENABLE"); en && std::string(en).find("mip-nearest") != std::string::npos)
        caps.mip_nearest = true;
    PL_DEBUG("GL caps: %s (%s), max texture %d, npot %d, explicit gradients %d, derivatives %d", caps.version.c_str(),
             caps.renderer.c_str(), caps.max_texture_size, int(caps.npot_full), int(caps.explicit_gradients),
             int(caps.derivatives));
    return caps;
}

bool shader_source(const std::string& name, std::string* out, std::string* error) {
    if (const char* dir = std::getenv("PANOLIGHT_SHADER_DIR"); dir && *dir) {
        const std::string path = std::string(dir) + "/" + name;
        std::ifstream f(path);
        if (!f) {
            *error = path + ": cannot read shader ($PANOLIGHT_SHADER_DIR is set)";
            return false;
        }
        std::ostringstream ss;
        ss << f.rdbuf();
        *out = ss.str();
        return true;
    }
    for (const EmbeddedShader& s : kEmbeddedShaders) {
        if (name == s.name) {
            *out = s.source;
            return true;
        }
    }
    *error = "no embedded shader '" + name + "'";
    return false;
}

GlProgram::~GlProgram() {
    if (program_) glDeleteProgram(program_);
}

bool GlProgram::build(const GlCaps& caps, const std::vector<std::string>& vertex_files,
                      const std::vector<std::string>& fragment_files, const std::string& defines,
                      const std::vector<std::string>& attributes, std::string* error) {
    std::string vs = preamble(caps, false) + defines, fs = preamble(caps, true) + defines;
    for (const std::string& f : vertex_files) {
        std::string src;
        if (!shader_source(f, &src, error)) return false;
        vs += "#line 1\n" + src;
    }
    for (const std::string& f : fragment_files) {
        std::string src;
        if (!shader_source(f, &src, error)) return false;
        fs += "#line 1\n" + src;
    }
    GLuint v = 0, fr = 0;
    if (!compile(GL_VERTEX_SHADER, vs, vertex_files.empty() ? "?" : vertex_files.back(), &v, error)) return false;
    if (!compile(GL_FRAGMENT_SHADER, fs, fragment_files.empty() ? "?" : fragment_files.back(), &fr, error)) {
        glDeleteShader(v);
        return false;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, fr);
    for (size_t i = 0; i < attributes.size(); ++i) glBindAttribLocation(p, GLuint(i), attributes[i].c_str());
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(fr);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        for (char* c = log; *c; ++c)
            if (*c == '\n') *c = ' ';
        *error = "shader program " + fragment_files.back() + ": link: " + log;
        glDeleteProgram(p);
        return false;
    }
    if (program_) glDeleteProgram(program_);
    program_ = p;
    return true;
}

int GlProgram::uniform(const char* name) const { return glGetUniformLocation(program_, name); }

std::string gl_error_text(const char* what, unsigned error, unsigned reset_status) {
    if (error == GL_NO_ERROR) return {};
    if (error == GL_CONTEXT_LOST) {
        const char* cause = reset_status == GL_GUILTY_CONTEXT_RESET     ? "caused by this context"
                            : reset_status == GL_INNOCENT_CONTEXT_RESET ? "caused elsewhere"
                                                                        : "cause unknown";
        return std::string(what) + ": GL context lost: the GPU was reset (" + cause + ")";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04x", error);
    return std::string(what) + ": GL error " + buf;
}

std::string gl_error_message(const char* what) {
    const GLenum e = glGetError();
    // Only a robust context (egl_context.cpp) reports GL_CONTEXT_LOST, and then the reset status
    // query is there too (GLES 3.2 core, or EXT/KHR_robustness through the same entry point).
    return gl_error_text(what, e, e == GL_CONTEXT_LOST ? glGetGraphicsResetStatus() : GL_NO_ERROR);
}

} // namespace pl
