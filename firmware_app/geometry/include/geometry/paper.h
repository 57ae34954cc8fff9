// paper.h: the seed paper's method (Kwon, Shin, Han), with READING.md's corrections: each
// corner of a rectangular wall window is followed from the light to the opposite wall (or a side
// wall past the room's edge), mapped to the panorama and joined by straight lines there.
#pragma once
#include "geometry/highlight.h"

namespace pl {

// True when the paper's method covers the window: four corners, a rectangle, on a wall.
bool paper_covers(const Window& window);

Highlight paper_highlight(const Scene& scene, const Light& light, int width, int height);

} // namespace pl
