// view_pass.cpp: the view pass (see view_pass.h and docs/rendering.md).
#include "render/view_pass.h"
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>

namespace pl {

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
}

bool ViewPass::init(const GlCaps& caps, std::string* error) {
    caps_ = caps;
    vbo_ = make_fullscreen_triangle();
    // The program nearly every frame uses is built now, so a shader error shows at start-up.
    if (!program(caps.implicit_mipmaps ? "#define PL_IMPLICIT_SEAM 1\n#define PL_LIGHT 1\n" : "#define PL_LIGHT 1\n")) {
        *error = build_error_;
        return false;
    }
    return true;
}

const GlProgram* ViewPass::program(const std::string& defines) {
    auto it = programs_.find(defines);
    if (it == programs_.end()) {
        auto p = std::make_unique<GlProgram>();
        std::string error;
        if (!p->build(caps_, {"fullscreen.vert.glsl"}, {"projection.glsl", "view.frag.glsl"}, defines, {"a_ndc"}, &error)) {
            build_error_ = error;
            p.reset();
        }
        it = programs_.emplace(defines, std::move(p)).first;
    }
    return it->second.get();
}

std::vector<int> visible_tiles(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays) {
    const int n_tiles = int(pano.tiles.size());
    std::vector<int> all(n_tiles);
    for (int i = 0; i < n_tiles; ++i) all[i] = i;
    if (n_tiles <= 1) return all;
    if (frame.projection == Projection::equirectangular) {
        // A pole in view spans every azimuth.
        const glm::dvec3 f = glm::normalize(rays.forward);
        const glm::dvec3 r = glm::normalize(rays.right), u = glm::normalize(rays.up);
        const double th = glm::length(rays.right), tv = glm::length(rays.up);
        for (double s : {1.0, -1.0}) {
            const glm::dvec3 pole(0, s, 0);
            const double z = glm::dot(pole, f);
            if (z > 0 && std::abs(glm::dot(pole, r)) <= th * z * 1.05 + 1e-6 &&
                std::abs(glm::dot(pole, u)) <= tv * z * 1.05 + 1e-6)
                return all;
        }
    }
    const double W = pano.width, H = pano.height;
    std::vector<char> mark(n_tiles, 0);
    constexpr int N = 16;
    glm::dvec2 uv[N + 1][N + 1];
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            const double x = -1.0 + 2.0 * i / N, y = -1.0 + 2.0 * j / N;
            uv[j][i] = direction_to_uv(frame, rays.forward + x * rays.right + y * rays.up);
        }
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const glm::dvec2 c[4] = {uv[j][i], uv[j][i + 1], uv[j + 1][i], uv[j + 1][i + 1]};
            double umin = 0, umax = 0, vmin = c[0].y, vmax = c[0].y;
            for (const glm::dvec2& p : c) {
                double du = p.x - c[0].x;
                du -= std::round(du);
                umin = std::min(umin, du);
                umax = std::max(umax, du);
                vmin = std::min(vmin, p.y);
                vmax = std::max(vmax, p.y);
            }
            const double mu = 0.5 * (umax - umin) + 2.0 / W, mv = 0.5 * (vmax - vmin) + 2.0 / H;
            const double a = (c[0].x + umin - mu) * W, b = (c[0].x + umax + mu) * W;
            const double ya = (vmin - mv) * H, yb = (vmax + mv) * H;
            for (int t = 0; t < n_tiles; ++t) {
                const TextureTile& tile = pano.tiles[t];
                const int col = t % pano.columns, row = t / pano.columns;
                const double y0 = row == 0 ? -1e300 : tile.core.y0;
                const double y1 = row == pano.rows - 1 ? 1e300 : tile.core.y0 + tile.core.h;
                if (yb < y0 || ya >= y1) continue;
                bool hit = (b - a) >= W || umax - umin > 0.5;
                for (double shift : {-W, 0.0, W}) {
                    const double x0 = col == 0 ? -1e300 : tile.core.x0 + shift;
                    const double x1 = col == pano.columns - 1 ? 1e300 : tile.core.x0 + tile.core.w + shift;
                    // the first and last columns are open-ended like the shader's core test
                    if (!(b < x0 || a >= x1)) hit = true;
                }
                if (hit) mark[t] = 1;
            }
        }
    std::vector<int> out;
    for (int t = 0; t < n_tiles; ++t)
        if (mark[t]) out.push_back(t);
    return out;
}

bool ViewPass::draw(const PanoramaTexture& pano, const PanoramaFrame& frame, const Camera& camera, unsigned fb,
                    int width, int height, const LightLayer* light, const CompositeOptions& composite,
                    std::string* error) {
    std::string defines;
    // Explicit gradients where the GPU has them (exact LOD, pole anisotropy cap, tiles equal to
    // untiled); else bilinear, or (experimental) implicit derivatives with the seam-free u choice.
    if (caps_.implicit_mipmaps && pano.border == 0 && pano.tiles.size() == 1)
        defines += "#define PL_IMPLICIT_SEAM 1\n";
    if (frame.projection == Projection::equirectangular) defines += "#define PL_POLES 1\n";
    if (light) defines += "#define PL_LIGHT 1\n";
    if (light && composite.mode == Composite::alpha) defines += "#define PL_LIGHT_ALPHA 1\n";
    const GlProgram* program_ptr = program(defines);
    if (!program_ptr) {
        *error = build_error_;
        return false;
    }
    const GlProgram& prog = *program_ptr;
    const CameraRays rays = camera_rays(camera, double(width) / double(height));
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(prog.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    const glm::vec3 f(rays.forward), r(rays.right), u(rays.up);
    glUniform3f(prog.uniform("u_forward"), f.x, f.y, f.z);
    glUniform3f(prog.uniform("u_right"), r.x, r.y, r.z);
    glUniform3f(prog.uniform("u_up"), u.x, u.y, u.z);
    const glm::vec3 rdx = r * (2.0f / float(width)), rdy = u * (2.0f / float(height));
    glUniform3f(prog.uniform("u_ray_dx"), rdx.x, rdx.y, rdx.z);
    glUniform3f(prog.uniform("u_ray_dy"), rdy.x, rdy.y, rdy.z);
    glUniform4f(prog.uniform("u_frame"), frame.projection == Projection::cylindrical ? 1.f : 0.f, float(frame.top),
                float(frame.bottom), float(frame.yaw_deg * 3.14159265358979323846 / 180.0));
    glUniform2f(prog.uniform("u_pano_size"), float(pano.width), float(pano.height));
    glUniform1i(prog.uniform("u_photo"), 0);
    if (light) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, light->texture);
        glUniform1i(prog.uniform("u_light"), 1);
        glUniform4f(prog.uniform("u_light_map"), float(light->width), float(light->border),
                    float(light->width + 2 * light->border), float(composite.gain));
        glUniform3f(prog.uniform("u_light_colour"), float(composite.colour.x), float(composite.colour.y),
                    float(composite.colour.z));
        glActiveTexture(GL_TEXTURE0);
    }
    const std::vector<int> tiles = visible_tiles(pano, frame, rays);
    if (tiles.size() < pano.tiles.size() || pano.tiles.size() > 1) {
        glClearColor(0.f, 0.f, 0.f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    for (int t : tiles) {
        const TextureTile& tile = pano.tiles[t];
        const int col = t % pano.columns, row = t / pano.columns;
        const float cx = float(tile.core.x0) + 0.5f * float(tile.core.w);
        glBindTexture(GL_TEXTURE_2D, tile.texture);
        glUniform3f(prog.uniform("u_tile_map"), cx, 0.5f * float(tile.core.w) + float(pano.border),
                    float(tile.border_top - tile.core.y0));
        glUniform2f(prog.uniform("u_tile_inv_size"), 1.f / float(tile.tex_width), 1.f / float(tile.tex_height));
        const float open = 1e9f;
        glUniform4f(prog.uniform("u_tile_core"), col == 0 ? -open : float(tile.core.x0),
                    col == pano.columns - 1 ? open : float(tile.core.x0 + tile.core.w),
                    row == 0 ? -open : float(tile.core.y0), row == pano.rows - 1 ? open : float(tile.core.y0 + tile.core.h));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    tiles_drawn_ = int(tiles.size());
    glDisableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (std::string e = gl_error_message("view pass"); !e.empty()) {
        *error = e;
        return false;
    }
    return true;
}

} // namespace pl
