// tessellate.h: turns a lit polygon on a room face into PanoQuads in panorama pixels (the
// `quads` method), and the per-vertex light attributes shared with the `paper` method.
#pragma once
#include <span>
#include "geometry/highlight.h"

namespace pl {

// What a quad vertex needs to know about the light and the window it shines through.
struct VertexShading {
    const Window* window = nullptr;
    bool sun = true;
    glm::dvec3 to_sun{0.0};      // sun: unit vector toward the sun
    glm::dvec3 position{0.0};    // point light position
    glm::dvec2 window_min{0.0};  // the window's bounding box in its face's (u, v) axes
    glm::dvec2 window_size{1.0};
};
VertexShading make_shading(const Window& window, const Light& light);

// Irradiance and window_uv of the room point `p` on face `face` (px left at 0).
QuadVertex shade_point(const VertexShading& s, const glm::dvec3& p, Face face);

// Fills piece->quads from piece->polygon: split into azimuth quadrants (so nothing crosses the
// seam), sliced along lines of constant azimuth (which map to vertical lines in both
// projections) and subdivided until each curved edge is within tess.max_error_px (or into
// tess.level columns and rows per slice). Cylindrical parts beyond top/bottom are cut off
// exactly at the image edge. Every vertex lies in [0, width] x [0, height].
void tessellate_piece(const Scene& scene, const Light& light, int width, int height, const TessOptions& tess,
                      HighlightPiece* piece);
// The same for all pieces of one beam (one window) at once: pieces on two faces that meet at a
// room edge cut it at the same azimuths, so their quads share the vertices along it (no crack).
void tessellate_pieces(const Scene& scene, const Light& light, int width, int height, const TessOptions& tess,
                       std::span<HighlightPiece> pieces);

} // namespace pl
