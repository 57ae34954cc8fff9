// clip.h: convex polygon clipping (Sutherland-Hodgman) against planes, the core of the `quads`
// and `exact` methods: a face's rectangle clipped by a window's beam is the lit polygon.
#pragma once
#include <vector>
#include <glm/glm.hpp>
#include "geometry/highlight.h"

namespace pl {

// Keeps the part of convex polygon `poly` where dot(n, p) + d >= 0. The intersection parameter
// is da / (da - db) with da >= 0 > db, so the divisor is never smaller than |db|: no near-zero
// division, whatever the angle between plane and polygon.
std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& poly, const BeamPlane& plane);

// The face's rectangle, counter-clockwise seen from inside the room.
std::vector<glm::dvec3> face_rectangle(const Room& room, Face face);

// The lit polygon on `face` through `beam` (empty when none or when it has no area).
std::vector<glm::dvec3> lit_polygon(const Room& room, Face face, const Beam& beam);

} // namespace pl
