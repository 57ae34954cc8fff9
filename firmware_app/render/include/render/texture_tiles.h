// texture_tiles.h: a panorama as GL textures. One texture when it fits (GL_REPEAT across the
// azimuth seam); otherwise tiles no larger than the GPU's maximum, each with a border of
// neighbouring texels (wrapped across the seam, clamped at the top and bottom), so bilinear and
// mip filtering at a tile's edge read the same texels an untiled texture would.
#pragma once
#include <string>
#include <vector>
#include "render/gl_program.h"
#include "render/image_load.h"

namespace pl {

// The part of the panorama one tile draws, in panorama pixels.
struct TileRect {
    int x0 = 0, y0 = 0, w = 0, h = 0;
};

struct TilePlan {
    int border = 0;          // texels of neighbour on every side of each tile (0: single texture)
    int columns = 1, rows = 1;
    std::vector<TileRect> cores; // row-major
};

// Pure planning: max_size is the largest texture side allowed; npot_repeat says GL_REPEAT and
// mipmaps work at this size. Cores are multiples of 16 pixels apart, so mip levels 0-4 of a tile
// see the same 2x2 blocks as an untiled texture.
TilePlan plan_tiles(int width, int height, int max_size, bool npot_repeat);
inline constexpr int kTileBorder = 16;

// The tile's texels with its border: (w + 2b) x (h + top + bottom) RGBA, columns wrapped.
// Rows get a border only towards a neighbouring tile: at the panorama's top and bottom edge the
// texture's own CLAMP_TO_EDGE must act, as it does untiled, at every mip level.
std::vector<unsigned char> tile_pixels(const Image& image, const TileRect& core, int border, int top, int bottom);

struct TextureTile {
    unsigned texture = 0;
    TileRect core;
    int tex_width = 0, tex_height = 0;
    int border_top = 0; // texture rows above the core
};

struct PanoramaTexture {
    int width = 0, height = 0; // the panorama's size
    int border = 0;
    int columns = 1, rows = 1;
    bool mipmapped = false;
    int cpu_mip_levels = 0; // levels 1..n uploaded from the CPU chain; the rest glGenerateMipmap's
    unsigned reserved = 0;  // storage made by reserve_panorama, not yet filled
    int reserved_width = 0, reserved_height = 0;
    std::vector<TextureTile> tiles;
};

// The largest texture side to use: GL's, lowered by `override_max` (> 0) or by
// $PANOLIGHT_MAX_TEXTURE_SIZE (the debug knob that forces tiling on any GPU).
int effective_max_texture_size(const GlCaps& caps, int override_max);

// With mipmaps on GLES 3, the levels that halve exactly (1-4 for 4096x2048, 1-2 for 4096x1956)
// come from the CPU (image_mips.h, llvmpipe's own filter): `mips` when it holds them (decoded
// beside the EGL start), else built here; uploaded level by level into glTexStorage2D storage,
// tiles cut from each level. glGenerateMipmap makes the levels past them, and all of them on
// GLES 2 or with $PANOLIGHT_START=gl-mipmaps.
bool upload_panorama(const Image& image, const GlCaps& caps, int max_size, PanoramaTexture* out, std::string* error,
                     const std::vector<Image>* mips = nullptr);
void destroy_panorama(PanoramaTexture* texture);

// Makes the glTexStorage2D storage that upload_panorama would make for a width x height panorama
// on the CPU-chain path (untiled only; false and nothing made otherwise). On llvmpipe that
// allocation zero-fills 43 MB for 4096x2048 with its levels, 30 ms: the start-up makes it while a
// worker still decodes the pixels. upload_panorama fills it if the image has that size, else
// deletes it; destroy_panorama deletes it too.
bool reserve_panorama(int width, int height, const GlCaps& caps, int max_size, PanoramaTexture* out);
// Whether uploading a width x height panorama on this GL takes mip levels from the CPU chain
// (build_mip_chain; GLES 3 with explicit gradients): false where the GPU builds them (GLES 2).
bool panorama_uses_cpu_mips(int width, int height, const GlCaps& caps, int max_size);

} // namespace pl
