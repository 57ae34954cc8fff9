// texture_tiles.cpp: tile planning, border extraction and upload (see texture_tiles.h).
#include "render/texture_tiles.h"
#include <GLES3/gl3.h>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include "base/log.h"
#include "render/image_mips.h"

namespace pl {
namespace {
bool is_pot(int v) { return v > 0 && (v & (v - 1)) == 0; }
int round_up(int v, int m) { return (v + m - 1) / m * m; }

// Splits `extent` into n cores, multiples of 16 except the last.
std::vector<std::pair<int, int>> split(int extent, int max_core) {
    int n = (extent + max_core - 1) / max_core;
    int base = std::min(round_up((extent + n - 1) / n, 16), max_core / 16 * 16);
    while (n > 1 && (n - 1) * base >= extent) --n;
    while (extent - (n - 1) * base > max_core) ++n; // rounding down max_core can need one more
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < n; ++i) out.emplace_back(i * base, i + 1 < n ? base : extent - (n - 1) * base);
    return out;
}
} // namespace

TilePlan plan_tiles(int width, int height, int max_size, bool npot_repeat) {
    TilePlan plan;
    const bool repeat_ok = npot_repeat || (is_pot(width) && is_pot(height));
    if (width <= max_size && height <= max_size && repeat_ok) {
        plan.cores.push_back({0, 0, width, height});
        return plan;
    }
    plan.border = kTileBorder;
    const int max_core = std::max(16, max_size - 2 * kTileBorder);
    const auto cols = split(width, max_core);
    const auto rows = split(height, max_core);
    plan.columns = int(cols.size());
    plan.rows = int(rows.size());
    for (const auto& r : rows)
        for (const auto& c : cols) plan.cores.push_back({c.first, r.first, c.second, r.second});
    return plan;
}

std::vector<unsigned char> tile_pixels(const Image& image, const TileRect& core, int border, int top, int bottom) {
    const int tw = core.w + 2 * border, th = core.h + top + bottom;
    std::vector<unsigned char> out(size_t(tw) * size_t(th) * 4);
    for (int y = 0; y < th; ++y) {
        const int sy = std::clamp(core.y0 - top + y, 0, image.height - 1);
        const unsigned char* src_row = image.rgba.data() + size_t(sy) * size_t(image.width) * 4;
        unsigned char* dst = out.data() + size_t(y) * size_t(tw) * 4;
        for (int x = 0; x < tw; ++x) {
            int sx = (core.x0 - border + x) % image.width;
            if (sx < 0) sx += image.width;
            std::memcpy(dst + size_t(x) * 4, src_row + size_t(sx) * 4, 4);
        }
    }
    return out;
}

int effective_max_texture_size(const GlCaps& caps, int override_max) {
    int m = caps.max_texture_size;
    if (const char* env = std::getenv("PANOLIGHT_MAX_TEXTURE_SIZE"); env && *env) {
        const int v = std::atoi(env);
        if (v > 0) m = std::min(m, v);
    }
    if (override_max > 0) m = std::min(m, override_max);
    return std::max(m, 64);
}

namespace {
// Level `level` of one tile: untiled, `source` (that level of the panorama) itself; a tile's
// rectangle (core and borders, multiples of 2^level) scaled down by 2^level and cut from it.
// `sub`: into storage made by glTexStorage2D (every level allocated once; level-by-level
// glTexImage2D would make Mesa copy the whole chain into one resource at the first draw).
void upload_tile_level(const Image& source, const TilePlan& plan, const TextureTile& tile, int bottom, int level,
                       bool sub) {
    const int s = 1 << level;
    std::vector<unsigned char> cut;
    if (plan.border != 0) {
        const TileRect core{tile.core.x0 / s, tile.core.y0 / s, tile.core.w / s, tile.core.h / s};
        cut = tile_pixels(source, core, plan.border / s, tile.border_top / s, bottom / s);
    }
    const unsigned char* px = plan.border == 0 ? source.rgba.data() : cut.data();
    const int w = plan.border == 0 ? source.width : tile.tex_width / s;
    const int h = plan.border == 0 ? source.height : tile.tex_height / s;
    if (sub) glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    else glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
}
struct MipChoice {
    bool mip = false;   // mipmapped at all
    int cpu_levels = 0; // levels 1..n from the CPU chain, into glTexStorage2D storage
};

MipChoice choose_mips(const TilePlan& plan, int tex_width, int tex_height, const GlCaps& caps, int width, int height) {
    MipChoice c;
    const bool pot = is_pot(tex_width) && is_pot(tex_height);
    // Mipmaps need NPOT support (or a POT tile) and a shader that keeps the azimuth wrap out
    // of the LOD: explicit gradients, or (experimental, $PANOLIGHT_GL_ENABLE=implicit-mipmaps)
    // for one GL_REPEAT texture derivatives for the seam-free choice of u. Else bilinear.
    // (Tiles without explicit gradients stay bilinear: their per-tile implicit LOD would not
    // match the untiled texture's.)
    const bool seam_ok = caps.explicit_gradients || (plan.border == 0 && caps.implicit_mipmaps);
    c.mip = seam_ok && (caps.npot_full || pot);
    // The CPU chain on GLES 3 (levels 0-4 only) where the texture has all five levels: every
    // level untiled; a tile's only as far as they halve exactly (image_mips.h).
    const bool five_levels = (std::max(tex_width, tex_height) >> kCpuMipLevels) >= 1;
    if (c.mip && caps.gles_major >= 3 && !start_option("gl-mipmaps") && five_levels)
        c.cpu_levels = plan.border == 0 ? kCpuMipLevels : exact_mip_levels(width, height, kCpuMipLevels);
    return c;
}

// The storage reserve_panorama made, if it is the one this tile needs; else it is deleted.
unsigned take_reserved(PanoramaTexture* out, int tex_width, int tex_height, bool wanted) {
    const unsigned t = out->reserved;
    const bool fits = t && wanted && out->reserved_width == tex_width && out->reserved_height == tex_height;
    out->reserved = 0;
    if (t && !fits) glDeleteTextures(1, &t);
    return fits ? t : 0;
}
} // namespace

bool panorama_uses_cpu_mips(int width, int height, const GlCaps& caps, int max_size) {
    const TilePlan plan = plan_tiles(width, height, max_size, caps.npot_full);
    for (size_t index = 0; index < plan.cores.size(); ++index) { // each tile's texture as upload_panorama sizes it
        const int row = int(index) / plan.columns;
        const int top = row > 0 ? plan.border : 0, bottom = row + 1 < plan.rows ? plan.border : 0;
        const TileRect& core = plan.cores[index];
        if (choose_mips(plan, core.w + 2 * plan.border, core.h + top + bottom, caps, width, height).cpu_levels > 0)
            return true;
    }
    return false;
}

bool reserve_panorama(int width, int height, const GlCaps& caps, int max_size, PanoramaTexture* out) {
    const TilePlan plan = plan_tiles(width, height, max_size, caps.npot_full);
    if (plan.border != 0 || out->reserved) return false;
    if (choose_mips(plan, width, height, caps, width, height).cpu_levels == 0) return false;
    glGenTextures(1, &out->reserved);
    glBindTexture(GL_TEXTURE_2D, out->reserved);
    glTexStorage2D(GL_TEXTURE_2D, kCpuMipLevels + 1, GL_RGBA8, width, height);
    glBindTexture(GL_TEXTURE_2D, 0);
    out->reserved_width = width;
    out->reserved_height = height;
    if (gl_error_message("reserving the panorama's texture").empty()) return true;
    take_reserved(out, 0, 0, false);
    return false;
}

bool upload_panorama(const Image& image, const GlCaps& caps, int max_size, PanoramaTexture* out, std::string* error,
                     const std::vector<Image>* mips) {
    const unsigned reserved = out->reserved; // destroy_panorama would delete it
    out->reserved = 0;
    destroy_panorama(out);
    out->reserved = reserved;
    const TilePlan plan = plan_tiles(image.width, image.height, max_size, caps.npot_full);
    out->width = image.width;
    out->height = image.height;
    out->border = plan.border;
    out->columns = plan.columns;
    out->rows = plan.rows;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<Image> built; // the CPU mip chain when the caller brought none
    for (size_t index = 0; index < plan.cores.size(); ++index) {
        const TileRect& core = plan.cores[index];
        const int row = int(index) / plan.columns;
        const int top = row > 0 ? plan.border : 0, bottom = row + 1 < plan.rows ? plan.border : 0;
        TextureTile tile;
        tile.core = core;
        tile.border_top = top;
        tile.tex_width = core.w + 2 * plan.border;
        tile.tex_height = core.h + top + bottom;
        const MipChoice choice = choose_mips(plan, tile.tex_width, tile.tex_height, caps, image.width, image.height);
        const bool mip = choice.mip;
        const int cpu_levels = choice.cpu_levels;
        if (cpu_levels > 0 && (!mips || int(mips->size()) < cpu_levels || (*mips)[0].width != std::max(1, image.width / 2) ||
                               (*mips)[0].height != std::max(1, image.height / 2))) {
            built = build_mip_chain(image, kCpuMipLevels);
            mips = &built;
        }
        tile.texture = take_reserved(out, tile.tex_width, tile.tex_height, plan.border == 0 && cpu_levels > 0);
        const bool have_storage = tile.texture != 0;
        if (!have_storage) glGenTextures(1, &tile.texture);
        glBindTexture(GL_TEXTURE_2D, tile.texture);
        if (cpu_levels > 0 && !have_storage)
            glTexStorage2D(GL_TEXTURE_2D, kCpuMipLevels + 1, GL_RGBA8, tile.tex_width, tile.tex_height);
        upload_tile_level(image, plan, tile, bottom, 0, cpu_levels > 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mip ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, plan.border == 0 ? GL_REPEAT : GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        // Levels 0-4 only: a tile's 16-texel border makes those equal to the untiled texture's
        // (GLES 3; GLES 2 has no max level, and its views rarely minify 16 times).
        if (mip && caps.gles_major >= 3) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 4);
        out->cpu_mip_levels = cpu_levels;
        for (int level = 1; level <= cpu_levels; ++level)
            upload_tile_level((*mips)[size_t(level - 1)], plan, tile, bottom, level, true);
        if (mip && cpu_levels < kCpuMipLevels) {
            // GL makes the rest from the last level given (all of them without a CPU chain; on
            // GLES 2 the whole chain, as it has no max level).
            if (cpu_levels > 0) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, cpu_levels);
            glGenerateMipmap(GL_TEXTURE_2D);
            if (cpu_levels > 0) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        }
        out->mipmapped = mip;
        out->tiles.push_back(tile);
        if (std::string e = gl_error_message("uploading the panorama"); !e.empty()) {
            *error = e + " (tile " + std::to_string(tile.tex_width) + "x" + std::to_string(tile.tex_height) + ")";
            destroy_panorama(out);
            return false;
        }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    PL_DEBUG("panorama %dx%d: %dx%d tile(s), border %d, mipmaps %d%s", image.width, image.height, plan.columns,
             plan.rows, plan.border, int(out->mipmapped),
             out->cpu_mip_levels > 0 ? (" (levels 1-" + std::to_string(out->cpu_mip_levels) + " from the CPU)").c_str() : "");
    return true;
}

void destroy_panorama(PanoramaTexture* t) {
    take_reserved(t, 0, 0, false);
    for (TextureTile& tile : t->tiles)
        if (tile.texture) glDeleteTextures(1, &tile.texture);
    t->tiles.clear();
}

} // namespace pl
