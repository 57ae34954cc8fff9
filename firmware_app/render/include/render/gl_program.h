// gl_program.h: what the current GLES context can do (GlCaps) and shader programs built from
// the embedded shaders/*.glsl (or from $PANOLIGHT_SHADER_DIR when set, for shader work without a
// rebuild). One source is written for GLSL ES 1.00 and 3.00; a preamble maps the differences.
#pragma once
#include <string>
#include <vector>

namespace pl {

struct GlCaps {
    int gles_major = 2;
    int gles_minor = 0;
    int max_texture_size = 2048;
    int max_fragment_uniform_vectors = 16;
    bool npot_full = false;          // NPOT textures may repeat and mipmap (GLES 3 or OES_texture_npot)
    bool explicit_gradients = false; // textureGrad (GLES 3) or texture2DGradEXT (EXT_shader_texture_lod)
    bool derivatives = false;        // dFdx/fwidth (GLES 3 or OES_standard_derivatives)
    // Mipmaps without explicit gradients through implicit derivatives (view.frag.glsl's
    // PL_IMPLICIT_SEAM). Off unless $PANOLIGHT_GL_ENABLE=implicit-mipmaps: on llvmpipe its
    // magnified samples are 6/255 off the reference where the gradient path is 1/255.
    bool implicit_mipmaps = false;
    // The view's minifying pieces (and caps) sampled GL_LINEAR_MIPMAP_NEAREST (one bilinear fetch
    // from the nearest level) instead of trilinear. Off unless $PANOLIGHT_GL_ENABLE=mip-nearest: on
    // llvmpipe it takes a 1280x720 view of the bundled room from 2.3 to 1.7 blits, but differs
    // from trilinear by up to 28/255 at mortar lines, with a sharpness step where the LOD passes
    // 0.5 (docs/performance.md, issue 12's third round).
    bool mip_nearest = false;
    std::string version;
    std::string renderer;
};

// Reads the caps of the current context. $PANOLIGHT_GL_DISABLE (comma list of "gles3", "grad",
// "npot") switches features off to test the fallbacks on a capable GPU.
GlCaps query_gl_caps();

// Source of one shader file ("view.frag.glsl"); false and `error` if there is none.
bool shader_source(const std::string& name, std::string* out, std::string* error);

class GlProgram {
public:
    GlProgram() = default;
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;
    ~GlProgram();
    // Vertex shader = `vertex_files` joined, fragment = `fragment_files` joined, each after the
    // version preamble and `defines` ("#define PL_LIGHT 1\n" ...). Attribute 0 is a_ndc / a_pos.
    bool build(const GlCaps& caps, const std::vector<std::string>& vertex_files,
               const std::vector<std::string>& fragment_files, const std::string& defines,
               const std::vector<std::string>& attributes, std::string* error);
    unsigned id() const { return program_; }
    int uniform(const char* name) const;

private:
    unsigned program_ = 0;
};

// A GL error since the last call, as "what: GL error 0x0502", or empty.
std::string gl_error_message(const char* what);
// The message for GL error `error` (GL_NO_ERROR: ""); GL_CONTEXT_LOST names the reset's cause
// from `reset_status` (glGetGraphicsResetStatus). Separate so that tests can feed it a reset.
std::string gl_error_text(const char* what, unsigned error, unsigned reset_status);

} // namespace pl
