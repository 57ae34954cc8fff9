// lightmap_pass.cpp: the light map pass (see lightmap_pass.h and docs/rendering.md).
#include "render/lightmap_pass.h"
#include <GLES3/gl3.h>
#include <algorithm>
#include <cmath>
#include "base/log.h"
#include "base/units.h"

namespace pl {
namespace {

constexpr int kLightBorder = 1; // bilinear across the seam needs one wrapped column per side
constexpr double kSunHalfAngleDeg = 0.265;
// The lit cells' side in light-map texels (LightLayer::cells): a quarter of a 64-texel mesh column.
constexpr int kLitCell = 16;

// The lit rectangle's cells from the quads, with highlight_bounds' 2-texel margin.
void lit_cells(const Highlight& h, int cell_size, LightLayer* layer) {
    std::vector<TexelQuad> quads;
    for (const HighlightPiece& piece : h.pieces)
        for (const PanoQuad& q : piece.quads) quads.push_back({q.v[0].px, q.v[1].px, q.v[2].px, q.v[3].px});
    layer->cell_size = cell_size;
    mark_lit_cells(quads, 2.0, layer);
}

// The state every light-map draw has: windows add up; mask values clamp at 1 (a union).
void set_draw_state() {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
}

void set_frame_uniform(int loc, const PanoramaFrame& f) {
    glUniform4f(loc, f.projection == Projection::cylindrical ? 1.f : 0.f, float(f.top), float(f.bottom),
                float(f.yaw_deg * kPi / 180.0));
}
} // namespace

unsigned make_light_texture(const GlCaps& caps, int width, int height, unsigned texture) {
    GLuint tex = texture;
    if (!tex) glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    // One channel where it can be rendered to (GLES 3's R8): the composite reads only red.
    if (caps.gles_major >= 3) glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    else glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return tex;
}

LightTextureShapes::LightTextureShapes(const GlCaps& caps) {
    // Each side a power of two (64) or not (192), both multiples of 64 as ensure_capacity's.
    for (const int w : {64, 192})
        for (const int h : {64, 192}) {
            LightLayer l;
            l.texture = make_light_texture(caps, w, h);
            l.width = l.tex_width = l.lit_x1 = w;
            l.height = l.tex_height = l.lit_y1 = h;
            layers_.push_back(l);
        }
}

LightTextureShapes::~LightTextureShapes() {
    for (const LightLayer& l : layers_) glDeleteTextures(1, &l.texture);
}

bool parse_window_alpha(const std::string& s, WindowAlpha* out) {
    if (s == "none") *out = WindowAlpha::none;
    else if (s == "mullions") *out = WindowAlpha::mullions;
    else if (s == "soft") *out = WindowAlpha::soft_edge;
    else return false;
    return true;
}

LightmapPass::~LightmapPass() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (layer_.texture) glDeleteTextures(1, &layer_.texture);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (quad_vbo_) glDeleteBuffers(1, &quad_vbo_);
    if (diffuse_) glDeleteTextures(1, &diffuse_);
    if (alpha_) glDeleteTextures(1, &alpha_);
}

bool LightmapPass::init(const GlCaps& caps, std::string* error) {
    caps_ = caps;
    // One window per pass keeps the uniforms inside GLES 2's guaranteed 16 vectors.
    max_planes_ = std::clamp(caps.max_fragment_uniform_vectors - 10, 5, 16);
    const std::string planes = "#define PL_MAX_PLANES " + std::to_string(max_planes_) + "\n";
    const std::vector<std::string> qa = {"a_px", "a_window_uv", "a_irradiance"};
    if (!quads_.build(caps, {"lightmap_quads.vert.glsl"}, {"lightmap_quads.frag.glsl"}, "", qa, error)) return false;
    if (!quads_plain_.build(caps, {"lightmap_quads.vert.glsl"}, {"lightmap_quads.frag.glsl"}, "#define PL_PLAIN 1\n",
                            qa, error))
        return false;
    if (!quads_mask_.build(caps, {"lightmap_quads.vert.glsl"}, {"lightmap_quads.frag.glsl"}, "#define PL_MASK 1\n", qa,
                           error))
        return false;
    const std::vector<std::string> vs = {"fullscreen.vert.glsl"}, fs = {"projection.glsl", "lightmap_exact.frag.glsl"};
    if (!exact_.build(caps, vs, fs, planes, {"a_ndc"}, error)) return false;
    if (!exact_mask_.build(caps, vs, fs, planes + "#define PL_MASK 1\n", {"a_ndc"}, error)) return false;
    vbo_ = make_fullscreen_triangle();
    glGenBuffers(1, &quad_vbo_);
    make_window_textures(WindowAlpha::none);
    return true;
}

void LightmapPass::make_window_textures(WindowAlpha kind) {
    // Diffuse light texture: plain sunlight (white; a stained-glass image would go here).
    if (!diffuse_) {
        const unsigned char white[4] = {255, 255, 255, 255};
        glGenTextures(1, &diffuse_);
        glBindTexture(GL_TEXTURE_2D, diffuse_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    // Alpha texture over the window's [0,1]^2: mullions (a cross of bars) or a soft edge.
    constexpr int n = 64;
    std::vector<unsigned char> a(size_t(n) * n * 4, 255);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            double v = 1.0;
            const double u = (x + 0.5) / n, w = (y + 0.5) / n;
            if (kind == WindowAlpha::mullions) {
                const bool bar = std::abs(u - 0.5) < 0.03 || std::abs(w - 0.5) < 0.03 || u < 0.03 || u > 0.97 ||
                                 w < 0.03 || w > 0.97;
                v = bar ? 0.0 : 1.0;
            } else if (kind == WindowAlpha::soft_edge) {
                const double edge = std::min(std::min(u, 1.0 - u), std::min(w, 1.0 - w));
                v = std::clamp(edge / 0.08, 0.0, 1.0);
            }
            a[(size_t(y) * n + x) * 4 + 3] = static_cast<unsigned char>(std::lround(v * 255));
        }
    if (!alpha_) glGenTextures(1, &alpha_);
    glBindTexture(GL_TEXTURE_2D, alpha_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, a.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    alpha_kind_ = kind;
}

bool LightmapPass::ensure_capacity(int width, int height, std::string* error) {
    if (width > caps_.max_texture_size || height > caps_.max_texture_size) {
        *error = "light map " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside this GPU's texture limit of " + std::to_string(caps_.max_texture_size);
        return false;
    }
    // The size is the lit rectangle's, rounded up to 64: a function of this light alone, never of
    // the maps drawn before. The composite's light-map coordinates divide by it, so a frame of
    // `panolight run` and `panolight render` of the same view and sun round alike, to the bit
    // (docs/trace.md); a moving patch reallocates only when it crosses a multiple of 64.
    const int w = std::min((width + 63) / 64 * 64, caps_.max_texture_size);
    const int h = std::min((height + 63) / 64 * 64, caps_.max_texture_size);
    if (layer_.texture && w == layer_.tex_width && h == layer_.tex_height) return true;
    layer_.texture = make_light_texture(caps_, w, h, layer_.texture);
    if (!fbo_) glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, layer_.texture, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glClearColor(0.f, 0.f, 0.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT); // a new texture's contents are undefined
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        *error = "light map framebuffer incomplete";
        return false;
    }
    layer_.tex_width = w;
    layer_.tex_height = h;
    used_w_ = used_h_ = 0;
    return true;
}

void highlight_bounds(const Highlight& h, int width, int height, LightLayer* out) {
    std::vector<char> marked(size_t(width), 0);
    double ymin = 1e300, ymax = -1e300;
    bool any = false;
    for (const HighlightPiece& piece : h.pieces)
        for (const PanoQuad& q : piece.quads) {
            double a = 1e300, b = -1e300;
            for (const QuadVertex& v : q.v) {
                a = std::min(a, v.px.x);
                b = std::max(b, v.px.x);
                ymin = std::min(ymin, v.px.y);
                ymax = std::max(ymax, v.px.y);
            }
            any = true;
            const long long c0 = (long long)std::floor(a) - 2, c1 = (long long)std::ceil(b) + 2;
            for (long long c = c0; c <= c1 && c - c0 < width; ++c) marked[size_t(((c % width) + width) % width)] = 1;
        }
    out->width = width;
    out->height = height;
    out->lit_x0 = out->lit_x1 = out->lit_y0 = out->lit_y1 = 0;
    if (!any) return;
    // The longest unmarked run, round the circle.
    int best_len = 0, best_end = 0, run = 0;
    for (int i = 0; i < 2 * width; ++i) {
        if (marked[size_t(i % width)]) run = 0;
        else if (++run > best_len && run <= width) {
            best_len = run;
            best_end = i % width; // last unmarked column of the run
        }
    }
    if (best_len == 0) {
        out->lit_x0 = 0;
        out->lit_x1 = width;
    } else {
        out->lit_x0 = (best_end + 1) % width;
        out->lit_x1 = out->lit_x0 + width - best_len;
    }
    out->lit_y0 = std::max(0, int(std::floor(ymin)) - 2);
    out->lit_y1 = std::min(height, int(std::ceil(ymax)) + 2);
    if (out->lit_y1 <= out->lit_y0) out->lit_x1 = out->lit_x0; // nothing inside the image
}

bool LightmapPass::update(const Scene& scene, const Light& light, const LightmapOptions& options, int width,
                          int height, bool* redrawn, std::string* error) {
    if (redrawn) *redrawn = false;
    if (width <= 0 || height <= 0 || width + 2 * kLightBorder > caps_.max_texture_size ||
        height > caps_.max_texture_size) {
        *error = "light map " + std::to_string(width) + "x" + std::to_string(height) +
                 " is outside this GPU's texture limit of " + std::to_string(caps_.max_texture_size);
        return false;
    }
    Inputs in{scene.room, scene.windows, scene.panorama.frame, light, options, width, height};
    if (valid_ && in == drawn_) return true;
    if (options.window_alpha != alpha_kind_) make_window_textures(options.window_alpha);
    LightLayer next = layer_;
    next.width = width;
    next.height = height;
    Highlight h;
    if (options.method == Method::exact) {
        next.lit_x0 = 0;
        next.lit_x1 = width;
        next.lit_y0 = 0;
        next.lit_y1 = height;
    } else {
        h = compute_highlight(scene, light, options.method, width, height, options.tess);
        highlight_bounds(h, width, height, &next);
    }
    lit_cells(h, options.method == Method::exact ? 0 : kLitCell, &next);
    // A whole turn has one wrapped column on each side (bilinear across the seam); a part, one
    // zero texel on each side of its margin.
    next.x0 = next.full_width() ? -kLightBorder : next.lit_x0 - 1;
    next.y0 = std::max(next.lit_y0 - 1, 0);
    const int used_w = next.empty() ? 0 : next.lit_x1 - next.x0 + 1;
    const int used_h = next.empty() ? 0 : std::min(next.lit_y1 - next.y0 + 1, height);
    if (!ensure_capacity(std::max(used_w, 1), std::max(used_h, 1), error)) return false;
    next.texture = layer_.texture;
    next.tex_width = layer_.tex_width;
    next.tex_height = layer_.tex_height;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, layer_.tex_width, layer_.tex_height);
    glEnable(GL_SCISSOR_TEST);
    // Clear what the last map and this one use, nothing more.
    glScissor(0, 0, std::max(used_w, used_w_), std::max(used_h, used_h_));
    glClearColor(0.f, 0.f, 0.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 0, used_w, used_h);
    layer_ = next;
    set_draw_state();
    bool ok = true;
    if (options.method == Method::exact) ok = draw_exact(scene, light, options, layer_, error);
    else if (!next.empty() && !probe_no_quads_) ok = draw_quads(h, options, layer_);
    quads_drawn_ = h.quad_count();
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    used_w_ = used_w;
    used_h_ = used_h;
    if (!ok) {
        valid_ = false;
        return false;
    }
    if (std::string e = gl_error_message("light map pass"); !e.empty()) {
        *error = e;
        valid_ = false;
        return false;
    }
    valid_ = true;
    mask_ = options.mask;
    drawn_ = std::move(in);
    ++redraw_count_;
    if (redrawn) *redrawn = true;
    return true;
}

int LightmapPass::warm_up(const Scene& scene, const Light& light, const LightmapOptions& options,
                          std::string* error) {
    if (options.window_alpha != alpha_kind_) make_window_textures(options.window_alpha);
    // A scratch target of the map's format: llvmpipe's variant key holds the colour buffer's
    // format and the blend state, not which texture it is nor the scissor (lp_state_fs.c).
    LightLayer scratch;
    scratch.width = scratch.tex_width = scratch.lit_x1 = 64;
    scratch.height = scratch.tex_height = scratch.lit_y1 = 64;
    scratch.texture = make_light_texture(caps_, 64, 64);
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scratch.texture, 0);
    glViewport(0, 0, scratch.tex_width, scratch.tex_height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    set_draw_state();
    bool ok = true;
    if (options.method == Method::exact) {
        ok = draw_exact(scene, light, options, scratch, error, true);
    } else {
        // One quad over texel (0, 0), through the pass's own quad drawing.
        HighlightPiece piece;
        PanoQuad q{};
        for (int k = 0; k < 4; ++k) {
            q.v[k].px = glm::dvec2((k == 1 || k == 2) ? 4.0 : 0.0, k >= 2 ? 4.0 : 0.0);
            q.v[k].window_uv = glm::dvec2(0.5);
            q.v[k].irradiance = 0.5;
        }
        piece.quads.push_back(q);
        Highlight h;
        h.pieces.push_back(piece);
        ok = draw_quads(h, options, scratch);
    }
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &scratch.texture);
    if (!ok) return -1;
    if (std::string e = gl_error_message("light map warm-up"); !e.empty()) {
        *error = e;
        return -1;
    }
    return 1;
}

bool LightmapPass::draw_quads(const Highlight& h, const LightmapOptions& options, const LightLayer& map) {
    std::vector<float> v; // per vertex: px.x, px.y, window u, window v, irradiance
    for (const HighlightPiece& piece : h.pieces)
        for (const PanoQuad& q : piece.quads)
            for (int k : {0, 1, 2, 0, 2, 3}) {
                const QuadVertex& c = q.v[k];
                v.insert(v.end(), {float(c.px.x), float(c.px.y), float(c.window_uv.x), float(c.window_uv.y),
                                   float(c.irradiance)});
            }
    if (v.empty()) return true;
    // The diffuse light texture is white (make_window_textures): without window alpha neither
    // texture changes a texel, so the plain program skips both fetches.
    const GlProgram& prog = options.mask                                  ? quads_mask_
                            : options.window_alpha == WindowAlpha::none ? quads_plain_
                                                                          : quads_;
    glUseProgram(prog.id());
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
    const GLsizei stride = 5 * sizeof(float);
    for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(2 * sizeof(float)));
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, diffuse_);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, alpha_);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(prog.uniform("u_diffuse"), 0);
    glUniform1i(prog.uniform("u_alpha"), 1);
    glUniform4f(prog.uniform("u_map"), float(map.x0), float(map.y0), float(map.tex_width),
                float(map.tex_height));
    // Quads near the seam are drawn again one width left and right: the lit rectangle may run
    // past the seam, and a whole turn has wrapped border columns.
    for (float shift : {-float(map.width), 0.f, float(map.width)}) {
        glUniform1f(prog.uniform("u_shift"), shift);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 5));
    }
    for (GLuint a = 0; a < 3; ++a) glDisableVertexAttribArray(a);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

bool LightmapPass::draw_exact(const Scene& scene, const Light& light, const LightmapOptions& options,
                              const LightLayer& map, std::string* error, bool once) {
    std::vector<Beam> beams = light_beams(scene, light);
    // A beam of no planes through window 0: lights nothing, compiles the same.
    if (beams.empty() && once && !scene.windows.empty()) beams.emplace_back();
    const GlProgram& prog = options.mask ? exact_mask_ : exact_;
    glUseProgram(prog.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    set_frame_uniform(prog.uniform("u_frame"), scene.panorama.frame);
    glUniform3f(prog.uniform("u_target"), float(map.width), float(kLightBorder), float(map.height));
    glViewport(0, 0, map.width + 2 * kLightBorder, map.height);
    const glm::vec3 rmin(scene.room.min), rmax(scene.room.max);
    glUniform3f(prog.uniform("u_room_min"), rmin.x, rmin.y, rmin.z);
    glUniform3f(prog.uniform("u_room_max"), rmax.x, rmax.y, rmax.z);
    const bool point = light.type == LightType::point;
    const glm::vec3 to_sun(sun_direction(light.azimuth_deg, light.elevation_deg));
    const glm::vec3 lp = point ? glm::vec3(light.position) : to_sun;
    glUniform3f(prog.uniform("u_light"), lp.x, lp.y, lp.z);
    const double soft = options.sun_disc && !point ? std::tan(kSunHalfAngleDeg * kPi / 180.0) : 0.0;
    glUniform1f(prog.uniform("u_soft"), float(soft));
    for (const Beam& beam : beams) {
        if (int(beam.planes.size()) > max_planes_) {
            *error = "exact method: window " + std::to_string(beam.window) + " has " +
                     std::to_string(beam.planes.size() - 1) + " edges, this GPU's shader takes at most " +
                     std::to_string(max_planes_ - 1);
            glDisableVertexAttribArray(0);
            return false;
        }
        std::vector<float> planes(size_t(max_planes_) * 4, 0.f);
        for (size_t i = 0; i < beam.planes.size(); ++i) {
            planes[i * 4 + 0] = float(beam.planes[i].n.x);
            planes[i * 4 + 1] = float(beam.planes[i].n.y);
            planes[i * 4 + 2] = float(beam.planes[i].n.z);
            planes[i * 4 + 3] = float(beam.planes[i].d);
        }
        glUniform4fv(prog.uniform("u_planes"), max_planes_, planes.data());
        glUniform1f(prog.uniform("u_plane_count"), float(beam.planes.size()));
        glUniform1f(prog.uniform("u_window_face"), float(static_cast<int>(beam.face)));
        // Point light: irradiance relative to the window centre's distance.
        glm::dvec3 centre(0.0);
        const Window& w = scene.windows[size_t(beam.window)];
        for (const glm::dvec3& c : w.corners) centre += c;
        centre /= double(w.corners.size());
        const double d2 = point ? glm::dot(light.position - centre, light.position - centre) : 1.0;
        glUniform2f(prog.uniform("u_light_info"), point ? 1.f : 0.f, float(d2));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

bool LightmapPass::read_back(std::vector<unsigned char>* out, int* channels, std::string* error) const {
    if (!valid_) {
        *error = "light map not drawn yet";
        return false;
    }
    *channels = mask_ ? 1 : 3;
    out->assign(size_t(layer_.width) * size_t(layer_.height) * size_t(*channels), 0);
    if (layer_.empty()) return true;
    const int tw = used_w_, th = used_h_;
    std::vector<unsigned char> rgba(size_t(tw) * size_t(th) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, tw, th, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (std::string e = gl_error_message("light map readback"); !e.empty()) {
        *error = e;
        return false;
    }
    // FBO row r is light-map row y0 + r (see lightmap_quads.vert.glsl): no flip. Columns of the
    // lit range, unwrapped, go back to their place round the circle.
    const int lit_w = std::min(layer_.lit_x1 - layer_.lit_x0, layer_.width);
    for (int y = layer_.lit_y0; y < layer_.lit_y1; ++y)
        for (int i = 0; i < lit_w; ++i) {
            const int lx = layer_.lit_x0 + i;
            const int tx = lx - layer_.x0, ty = y - layer_.y0;
            if (tx < 0 || tx >= tw || ty < 0 || ty >= th) continue;
            const unsigned char r = rgba[(size_t(ty) * tw + size_t(tx)) * 4];
            unsigned char* o = &(*out)[(size_t(y) * layer_.width + size_t(lx % layer_.width)) * size_t(*channels)];
            if (mask_) o[0] = r >= 128 ? 255 : 0;
            else o[0] = o[1] = o[2] = r;
        }
    return true;
}

size_t LightmapPass::texture_bytes() const {
    return size_t(layer_.tex_width) * size_t(layer_.tex_height) * (caps_.gles_major >= 3 ? 1 : 4);
}

} // namespace pl
