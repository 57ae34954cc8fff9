// install_paths.cpp: see install_paths.h.
#include "app/install_paths.h"

#include <filesystem>
#include <system_error>

#include "base/log.h"

namespace pl {

std::string bundled_scene_path() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share/panolight/brick_room/scene.toml";
        if (fs::exists(installed, ec)) {
            PL_DEBUG("bundled scene: %s (installed beside %s)", installed.c_str(), exe.c_str());
            return installed.string();
        }
    }
    PL_DEBUG("bundled scene: %s (the source tree's)", PANOLIGHT_SOURCE_SCENE);
    return PANOLIGHT_SOURCE_SCENE;
}

} // namespace pl
