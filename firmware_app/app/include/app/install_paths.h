// install_paths.h: where the installed program finds its bundled data. The .deb always lives
// in /usr while `cmake --install` uses the build's prefix, so the data is looked up next to the
// running executable (<prefix>/bin/panolight -> <prefix>/share/panolight/), not at a path fixed
// when it was compiled.
#pragma once
#include <string>

namespace pl {

// The bundled room's scene file: <exe>/../share/panolight/brick_room/scene.toml when it exists,
// else the source tree's content/brick_room/scene.toml (a binary run from its build tree).
std::string bundled_scene_path();

} // namespace pl
