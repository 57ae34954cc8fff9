// beam_internal.h: helpers shared by the geometry methods (not part of the renderer's API).
#pragma once
#include "scene/scene.h"

namespace pl {

// True when the light lies strictly on the outer side of the window's plane, far enough from it
// that the beam's planes are well defined (sun: sine of its angle to the plane > 1e-9).
bool light_reaches_window(const Scene& scene, const Light& light, const Window& w);

} // namespace pl
