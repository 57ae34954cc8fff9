// view_pass.cpp: the view pass (see view_pass.h and docs/rendering.md).
#include "render/view_pass.h"
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include "render/view_mesh.h"
#include "base/units.h"

namespace pl {

bool LightLayer::may_be_lit(double ax, double bx, double ay, double by) const {
    const int w = lit_x1 - lit_x0, h = lit_y1 - lit_y0;
    if (empty() || bx <= 0 || by <= 0 || ax >= w || ay >= h) return false;
    if (cell_size <= 0 || cells.empty()) return true;
    const int cx0 = std::max(0, int(std::floor(ax / cell_size))), cx1 = std::min(cells_x - 1, int(std::floor(bx / cell_size)));
    const int cy0 = std::max(0, int(std::floor(ay / cell_size))), cy1 = std::min(cells_y - 1, int(std::floor(by / cell_size)));
    for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx)
            if (cells[size_t(cy) * size_t(cells_x) + size_t(cx)]) return true;
    return false;
}

namespace {
// Whether convex quad q (corners in order) comes within `margin` of the box [x0, x1] x [y0, y1]:
// no separating axis among the box's two and the quad's four edge normals.
bool quad_meets_box(const TexelQuad& q, double margin, double x0, double x1, double y0, double y1) {
    const glm::dvec2 c(0.5 * (x0 + x1), 0.5 * (y0 + y1)), e(0.5 * (x1 - x0), 0.5 * (y1 - y0));
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 d = q[size_t((i + 1) % 4)] - q[size_t(i)];
        const double len = glm::length(d);
        if (len < 1e-12) continue;
        const glm::dvec2 n(-d.y / len, d.x / len);
        double lo = 1e300, hi = -1e300;
        for (const glm::dvec2& p : q) {
            lo = std::min(lo, glm::dot(n, p - c));
            hi = std::max(hi, glm::dot(n, p - c));
        }
        const double r = std::abs(n.x) * e.x + std::abs(n.y) * e.y + margin;
        if (lo > r || hi < -r) return false;
    }
    return true;
}
} // namespace

void mark_lit_cells(const std::vector<TexelQuad>& quads, double margin, LightLayer* layer) {
    LightLayer& l = *layer;
    l.cells.clear();
    l.cells_x = l.cells_y = 0;
    if (l.empty() || l.cell_size <= 0) return;
    const int w = l.lit_x1 - l.lit_x0, h = l.lit_y1 - l.lit_y0, cs = l.cell_size;
    l.cells_x = (w + cs - 1) / cs;
    l.cells_y = (h + cs - 1) / cs;
    l.cells.assign(size_t(l.cells_x) * size_t(l.cells_y), 0);
    for (const TexelQuad& q0 : quads) {
        double bx0 = 1e300, bx1 = -1e300, by0 = 1e300, by1 = -1e300;
        for (const glm::dvec2& p : q0) {
            bx0 = std::min(bx0, p.x);
            bx1 = std::max(bx1, p.x);
            by0 = std::min(by0, p.y);
            by1 = std::max(by1, p.y);
        }
        const int cy0 = std::max(0, int(std::floor((by0 - margin - l.lit_y0) / cs)));
        const int cy1 = std::min(l.cells_y - 1, int(std::floor((by1 + margin - l.lit_y0) / cs)));
        // The quad at every whole turn that meets the rectangle (the rectangle may run past the seam).
        const int k0 = int(std::floor((l.lit_x0 - bx1 - margin) / l.width));
        const int k1 = int(std::ceil((l.lit_x1 - bx0 + margin) / l.width));
        for (int k = k0; k <= k1; ++k) {
            const double shift = double(k) * l.width - l.lit_x0;
            if (bx1 + margin + shift < 0 || bx0 - margin + shift >= w) continue;
            TexelQuad q = q0;
            for (glm::dvec2& p : q) p += glm::dvec2(shift, -double(l.lit_y0));
            const int cx0 = std::max(0, int(std::floor((bx0 - margin + shift) / cs)));
            const int cx1 = std::min(l.cells_x - 1, int(std::floor((bx1 + margin + shift) / cs)));
            for (int cy = cy0; cy <= cy1; ++cy)
                for (int cx = cx0; cx <= cx1; ++cx) {
                    unsigned char& cell = l.cells[size_t(cy) * size_t(l.cells_x) + size_t(cx)];
                    if (!cell && quad_meets_box(q, margin, double(cx * cs), double((cx + 1) * cs), double(cy * cs), double((cy + 1) * cs)))
                        cell = 1;
                }
        }
    }
}

unsigned make_fullscreen_triangle() {
    const float tri[] = {-1.f, -1.f, 3.f, -1.f, -1.f, 3.f};
    GLuint vbo = 0;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return vbo;
}

ViewPass::~ViewPass() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (ibo_) glDeleteBuffers(1, &ibo_);
    if (cap_vbo_) glDeleteBuffers(1, &cap_vbo_);
}

bool ViewPass::init(const GlCaps& caps, std::string* error) {
    caps_ = caps;
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ibo_);
    glGenBuffers(1, &cap_vbo_);
    // The programs nearly every frame uses are built now, so a shader error shows at start-up.
    if (!program({}) || !program({.light = true}) || !program({.exact = true, .light = true})) {
        *error = build_error_;
        return false;
    }
    return true;
}

std::string view_program_defines(const ViewProgramKey& key) {
    std::string d;
    if (key.exact) d += "#define PL_EXACT 1\n";
    if (key.light) d += key.mode == Composite::alpha ? "#define PL_LIGHT 1\n#define PL_LIGHT_ALPHA 1\n" : "#define PL_LIGHT 1\n";
    if (key.exact && key.poles) d += "#define PL_POLES 1\n";
    if (!key.exact) {
        switch (key.probe) {
        case ViewProbe::no_row_correction: d = "#define PL_PROBE_NO_CORRECTION 1\n" + d; break;
        case ViewProbe::no_texture: d = "#define PL_PROBE_NO_TEXTURE 1\n" + d; break;
        case ViewProbe::interpolated_terms:
        case ViewProbe::round4: d = "#define PL_PROBE_INTERPOLATED 1\n" + d; break;
        default: break;
        }
        if (key.no_rows) d = "#define PL_NO_ROWS 1\n" + d;
    }
    return d;
}

const GlProgram* ViewPass::program(const ViewProgramKey& key) {
    const std::string defines = view_program_defines(key);
    auto it = programs_.find(defines);
    if (it == programs_.end()) {
        auto p = std::make_unique<GlProgram>();
        std::string error;
        const std::vector<std::string> fs = key.exact ? std::vector<std::string>{"projection.glsl", "view.frag.glsl"}
                                                      : std::vector<std::string>{"view_mesh.frag.glsl"};
        if (!p->build(caps_, {"view_mesh.vert.glsl"}, fs, defines, {"a_pos", "a_tc", "a_ltc", "a_row", "a_kf", "a_pf", "a_lf", "a_ck"}, &error)) {
            build_error_ = error;
            p.reset();
        }
        it = programs_.emplace(defines, std::move(p)).first;
    }
    return it->second.get();
}

void ViewPass::set_camera(const GlProgram& prog, const CameraRays& rays, int width, int height) {
    const glm::vec3 f(rays.forward);
    const glm::vec3 cx(rays.right / glm::dot(rays.right, rays.right)), cy(rays.up / glm::dot(rays.up, rays.up));
    glUniform3f(prog.uniform("u_forward"), f.x, f.y, f.z);
    glUniform3f(prog.uniform("u_clip_x"), cx.x, cx.y, cx.z);
    glUniform3f(prog.uniform("u_clip_y"), cy.x, cy.y, cy.z);
    glUniform1i(prog.uniform("u_photo"), 0);
    const glm::vec3 rdx(rays.right * (2.0 / width)), rdy(rays.up * (2.0 / height));
    glUniform3f(prog.uniform("u_ray_dx"), rdx.x, rdx.y, rdx.z);
    glUniform3f(prog.uniform("u_ray_dy"), rdy.x, rdy.y, rdy.z);
    glUniform3f(prog.uniform("u_view_dir"), f.x, f.y, f.z);
}

namespace {
void set_light_uniforms(const GlProgram& prog, const LightLayer& light, const CompositeOptions& composite) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, light.texture);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(prog.uniform("u_light"), 1);
    glUniform1f(prog.uniform("u_light_gain"), float(composite.gain));
    glUniform4f(prog.uniform("u_light_map"), float(light.width), float(light.height), float(light.x0), float(light.y0));
    glUniform4f(prog.uniform("u_light_tex"), float(light.tex_width), float(light.tex_height),
                float(0.5 * (light.lit_x0 + light.lit_x1) - light.x0), float(composite.gain));
    glUniform3f(prog.uniform("u_light_colour"), float(composite.colour.x), float(composite.colour.y),
                float(composite.colour.z));
}

constexpr GLuint kMeshAttributes = 8; // a_pos .. a_ck (view_mesh.vert.glsl; GLES 2 promises 8)

void mesh_attributes(size_t first_vertex) {
    const GLsizei stride = sizeof(MeshVertex);
    const char* base = reinterpret_cast<const char*>(first_vertex * sizeof(MeshVertex));
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, base);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, tx));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, lx));
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, p));
    glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, ka));
    glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, pa));
    glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, la));
    glVertexAttribPointer(7, 3, GL_FLOAT, GL_FALSE, stride, base + offsetof(MeshVertex, ku));
}

// The mesh's and the caps' program keys for a draw with or without a light.
// The cylindrical form has no row term (its kq is 0: view_mesh.h); one program per projection.
ViewProgramKey mesh_key(bool lit, const CompositeOptions& composite, ViewProbe probe, const PanoramaFrame& frame) {
    return {.exact = false, .light = lit, .mode = composite.mode, .poles = false, .probe = probe,
            .no_rows = frame.projection == Projection::cylindrical && probe != ViewProbe::rows_kept};
}
ViewProgramKey cap_key(bool lit, const CompositeOptions& composite, const PanoramaFrame& frame) {
    return {.exact = true, .light = lit, .mode = composite.mode, .poles = frame.projection == Projection::equirectangular};
}
} // namespace

void ViewPass::set_min_filter(const PanoramaTexture& pano, bool trilinear) {
    if (!pano.mipmapped) return;
    for (const TextureTile& tile : pano.tiles) {
        auto it = trilinear_now_.find(tile.texture);
        if (it != trilinear_now_.end() && it->second == trilinear) continue;
        glBindTexture(GL_TEXTURE_2D, tile.texture);
        const GLint mip = caps_.mip_nearest ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, trilinear ? mip : GL_LINEAR);
        trilinear_now_[tile.texture] = trilinear;
    }
}

bool ViewPass::draw_caps(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays, int width,
                         int height, const LightLayer* light, const CompositeOptions& composite, size_t cap_count,
                         std::string* error) {
    const GlProgram* p = program(cap_key(light != nullptr, composite, frame));
    if (!p) {
        *error = build_error_;
        return false;
    }
    const GlProgram& prog = *p;
    glUseProgram(prog.id());
    set_camera(prog, rays, width, height);
    glUniform4f(prog.uniform("u_frame"), frame.projection == Projection::cylindrical ? 1.f : 0.f, float(frame.top),
                float(frame.bottom), float(frame.yaw_deg * kPi / 180.0));
    glUniform2f(prog.uniform("u_pano_size"), float(pano.width), float(pano.height));
    if (light) set_light_uniforms(prog, *light, composite);
    glBindBuffer(GL_ARRAY_BUFFER, cap_vbo_);
    mesh_attributes(0);
    // Each pixel belongs to one tile's core; the others discard (as the whole view did before).
    for (size_t t = 0; t < pano.tiles.size(); ++t) {
        const TextureTile& tile = pano.tiles[t];
        const int col = int(t) % pano.columns, row = int(t) / pano.columns;
        const float cx = float(tile.core.x0) + 0.5f * float(tile.core.w);
        glBindTexture(GL_TEXTURE_2D, tile.texture);
        glUniform3f(prog.uniform("u_tile_map"), cx, 0.5f * float(tile.core.w) + float(pano.border),
                    float(tile.border_top - tile.core.y0));
        glUniform2f(prog.uniform("u_tile_inv_size"), 1.f / float(tile.tex_width), 1.f / float(tile.tex_height));
        const float open = 1e9f;
        glUniform4f(prog.uniform("u_tile_core"), col == 0 ? -open : float(tile.core.x0),
                    col == pano.columns - 1 ? open : float(tile.core.x0 + tile.core.w),
                    row == 0 ? -open : float(tile.core.y0), row == pano.rows - 1 ? open : float(tile.core.y0 + tile.core.h));
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(cap_count));
    }
    return true;
}

void ViewPass::bind_target(unsigned fb, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
}

std::vector<bool> ViewPass::mesh_filters(const PanoramaTexture& pano) const {
    if (!pano.mipmapped || probe_ == ViewProbe::bilinear_everywhere) return {false};
    return {false, true};
}

void ViewPass::upload_mesh(const std::vector<MeshVertex>& vertices, const std::vector<unsigned short>& indices) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(MeshVertex)), vertices.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned short)), indices.data(),
                 GL_STREAM_DRAW);
}

void ViewPass::draw_piece(const PanoramaTexture& pano, int tile, int first_vertex, int first_index, int index_count) {
    glBindTexture(GL_TEXTURE_2D, pano.tiles[size_t(tile)].texture);
    mesh_attributes(size_t(first_vertex));
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_SHORT,
                   reinterpret_cast<const void*>(size_t(first_index) * sizeof(unsigned short)));
}

bool ViewPass::draw(const PanoramaTexture& pano, const PanoramaFrame& frame_in, const Camera& camera, unsigned fb,
                    int width, int height, const LightLayer* light_in, const CompositeOptions& composite,
                    std::string* error) {
    const LightLayer* light = light_in && !light_in->empty() && light_in->texture ? light_in : nullptr;
    // The mesh and both shaders work in the image's own frame (panorama.yaw_deg, as in
    // direction_to_uv): the camera's rays are turned into it once here, and the frame they are
    // drawn with has no yaw left, so nothing downstream turns them a second time.
    CameraRays rays = camera_rays(camera, double(width) / double(height));
    rays.forward = rotate_azimuth(rays.forward, -frame_in.yaw_deg);
    rays.right = rotate_azimuth(rays.right, -frame_in.yaw_deg);
    rays.up = rotate_azimuth(rays.up, -frame_in.yaw_deg);
    PanoramaFrame frame = frame_in;
    frame.yaw_deg = 0.0;
    MeshOptions options;
    options.whole_rect = whole_rect_;
    options.span_trilinear = probe_ == ViewProbe::span_trilinear || probe_ == ViewProbe::round4;
    options.cull = probe_ != ViewProbe::no_cull;
    if (probe_ == ViewProbe::columns_64) options.columns = 64;
    const ViewMesh mesh = build_view_mesh(pano, frame, rays, width, height, light, options);
    lit_cells_ = 0;
    for (const MeshPiece& piece : mesh.pieces)
        if (piece.lit) lit_cells_ += piece.index_count / 6;
    const GlProgram* plain = program(mesh_key(false, composite, probe_, frame));
    const GlProgram* lit = light ? program(mesh_key(true, composite, probe_, frame)) : nullptr;
    if (!plain || (light && !lit)) {
        *error = build_error_;
        return false;
    }
    bind_target(fb, width, height);
    upload_mesh(mesh.vertices, mesh.indices);
    for (GLuint a = 0; a < kMeshAttributes; ++a) glEnableVertexAttribArray(a);
    std::vector<char> used(pano.tiles.size(), 0);
    // Plain bilinear on the pieces where no pixel minifies (the usual kiosk view, nearer the
    // horizon): the same fetch as a bare blit. Trilinear (implicit LOD, continuous across the
    // seam: the mesh's u never jumps inside a triangle) only on the pieces that may minify.
    bilinear_only_ = true;
    trilinear_triangles_ = 0;
    const std::vector<bool> filters = mesh_filters(pano);
    for (const GlProgram* prog : {plain, lit}) {
        if (!prog) continue;
        const bool want_lit = prog == lit;
        glUseProgram(prog->id());
        set_camera(*prog, rays, width, height);
        if (want_lit) set_light_uniforms(*prog, *light, composite);
        for (const bool trilinear : filters) {
            bool filter_set = false;
            for (const MeshPiece& piece : mesh.pieces) {
                const bool piece_trilinear = piece.minifies && filters.size() > 1;
                if (piece.lit != want_lit || piece.index_count == 0 || piece_trilinear != trilinear) continue;
                if (!filter_set) {
                    set_min_filter(pano, trilinear);
                    filter_set = true;
                }
                if (trilinear) {
                    bilinear_only_ = false;
                    trilinear_triangles_ += piece.index_count / 3;
                }
                used[size_t(piece.tile)] = 1;
                draw_piece(pano, piece.tile, piece.first_vertex, piece.first_index, piece.index_count);
            }
        }
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    caps_drawn_ = !mesh.cap_vertices.empty();
    if (caps_drawn_) {
        glBindBuffer(GL_ARRAY_BUFFER, cap_vbo_);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.cap_vertices.size() * sizeof(MeshVertex)),
                     mesh.cap_vertices.data(), GL_STREAM_DRAW);
        set_min_filter(pano, true);
        if (!draw_caps(pano, frame, rays, width, height, light, composite, mesh.cap_vertices.size(), error)) return false;
        std::fill(used.begin(), used.end(), 1);
    }
    tiles_drawn_ = int(std::count(used.begin(), used.end(), 1));
    mesh_vertices_ = int(mesh.vertices.size());
    mesh_triangles_ = int(mesh.indices.size() / 3 + mesh.cap_vertices.size() / 3);
    for (GLuint a = 0; a < kMeshAttributes; ++a) glDisableVertexAttribArray(a);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (std::string e = gl_error_message("view pass"); !e.empty()) {
        *error = e;
        return false;
    }
    return true;
}

namespace {
// One mesh cell for the warm-up: u 0.3..0.7 around the default camera's forward (-z) and heights
// -3..3, which covers pixel (0, 0) of any view of up to 120 degrees; its texture coordinates
// and row terms are plain values (what a variant is compiled for is state, not data).
std::vector<MeshVertex> warm_up_cell() {
    std::vector<MeshVertex> v(4);
    for (int k = 0; k < 4; ++k) {
        v[size_t(k)].u = (k & 1) ? 0.7f : 0.3f;
        v[size_t(k)].y = (k >> 1) ? 3.f : -3.f;
        v[size_t(k)].r = 1.f;
        v[size_t(k)].tx = v[size_t(k)].lx = (k & 1) ? 1.f : 0.f;
        v[size_t(k)].ty = v[size_t(k)].ly = (k >> 1) ? 0.f : 1.f;
        v[size_t(k)].s = float(k & 1);
        v[size_t(k)].p = float(k >> 1);
    }
    return v;
}
} // namespace

// The draws of one program for the warm-up: with each light-map shape in `lights` (nullptr: no
// light), each min filter it is drawn with and each tile. Returns the draws, or -1 (no program).
int ViewPass::warm_up_program(const ViewProgramKey& key, const PanoramaTexture& pano, const PanoramaFrame& frame,
                              const CameraRays& rays, int width, int height, const CompositeOptions& composite,
                              const std::vector<const LightLayer*>& lights) {
    const GlProgram* prog = program(key);
    if (!prog) return -1;
    glUseProgram(prog->id());
    set_camera(*prog, rays, width, height);
    if (key.exact) {
        glUniform4f(prog->uniform("u_frame"), frame.projection == Projection::cylindrical ? 1.f : 0.f, float(frame.top),
                    float(frame.bottom), 0.f);
        glUniform2f(prog->uniform("u_pano_size"), float(pano.width), float(pano.height));
    }
    // draw() sets trilinear for the caps, and each of mesh_filters() for the mesh's pieces.
    const std::vector<bool> filters = key.exact ? std::vector<bool>{true} : mesh_filters(pano);
    int draws = 0;
    for (const LightLayer* light : lights) {
        if (light) set_light_uniforms(*prog, *light, composite);
        for (const bool trilinear : filters) {
            set_min_filter(pano, trilinear);
            for (size_t t = 0; t < pano.tiles.size(); ++t, ++draws) {
                if (!key.exact) {
                    draw_piece(pano, int(t), 0, 0, 6);
                    continue;
                }
                // The caps as draw_caps() draws them: arrays from their own buffer.
                glBindTexture(GL_TEXTURE_2D, pano.tiles[t].texture);
                glBindBuffer(GL_ARRAY_BUFFER, cap_vbo_);
                mesh_attributes(0);
                glDrawArrays(GL_TRIANGLES, 0, 3);
                glBindBuffer(GL_ARRAY_BUFFER, vbo_);
            }
        }
    }
    return draws;
}

int ViewPass::warm_up(const PanoramaTexture& pano, const PanoramaFrame& frame, unsigned fb, int width, int height,
                      const CompositeOptions& composite, const std::vector<LightLayer>& light_shapes,
                      std::string* error) {
    if (pano.tiles.empty()) return 0;
    const CameraRays rays = camera_rays(Camera{}, double(width) / double(std::max(height, 1)));
    bind_target(fb, width, height);
    // Pixel (0, 0) only: the next frame draws over every pixel anyway, and neither llvmpipe's
    // fragment-shader key nor its triangle-setup key holds the scissor (lp_state_fs.c,
    // lp_state_setup.c: make_variant_key, lp_make_setup_variant_key).
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    const std::vector<MeshVertex> cell = warm_up_cell();
    glBindBuffer(GL_ARRAY_BUFFER, cap_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(cell.size() * sizeof(MeshVertex)), cell.data(), GL_STREAM_DRAW);
    upload_mesh(cell, {0, 1, 2, 1, 3, 2}); // leaves vbo_ bound
    for (GLuint a = 0; a < kMeshAttributes; ++a) glEnableVertexAttribArray(a);
    std::vector<const LightLayer*> shapes;
    for (const LightLayer& l : light_shapes) shapes.push_back(&l);
    // What draw() can ask for: the mesh's and the caps' programs, each plain and lit.
    int draws = 0;
    bool built = true;
    for (const bool exact : {false, true})
        for (const bool lit : {false, true}) {
            const ViewProgramKey key = exact ? cap_key(lit, composite, frame) : mesh_key(lit, composite, probe_, frame);
            const int n = built ? warm_up_program(key, pano, frame, rays, width, height, composite,
                                                  lit ? shapes : std::vector<const LightLayer*>{nullptr})
                                : 0;
            built = built && n >= 0;
            draws += std::max(n, 0);
        }
    glDisable(GL_SCISSOR_TEST);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    for (GLuint a = 0; a < kMeshAttributes; ++a) glDisableVertexAttribArray(a);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (!built) {
        *error = build_error_;
        return -1;
    }
    if (std::string e = gl_error_message("view pass warm-up"); !e.empty()) {
        *error = e;
        return -1;
    }
    return draws;
}

} // namespace pl
