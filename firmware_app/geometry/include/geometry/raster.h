// raster.h: a CPU rasterizer for PanoQuads, the same coverage rule as GL (a texel is covered
// when its centre is inside one of the quad's two triangles, top-left fill rule). Tests and
// benchmarks use it to turn a Highlight into a mask comparable with oracle_mask.
#pragma once
#include <vector>
#include "geometry/highlight.h"

namespace pl {

// Sets mask[j * width + i] = 255 for every texel (i, j) whose centre (i + 0.5, j + 0.5) a quad
// covers. `mask` must hold width * height bytes.
void rasterize_quads(const std::vector<PanoQuad>& quads, int width, int height, std::vector<unsigned char>* mask);

// Every piece's quads into a fresh width * height mask.
std::vector<unsigned char> rasterize_highlight(const Highlight& h, int width, int height);

} // namespace pl
