// scene.h: the room a panorama shows, as plain data. Loaded from a scene TOML file
// (see docs/scene-format.md); every distance is in metres in the frame of projection.h.
#pragma once
#include <string>
#include <vector>
#include <glm/glm.hpp>
#include "base/light.h"
#include "scene/projection.h"

namespace pl {

// The six faces of the room box, named by the coordinate they fix.
enum class Face { x_min, x_max, y_min, y_max, z_min, z_max }; // y_min = floor, y_max = ceiling
const char* face_name(Face face);

struct Room {
    glm::dvec3 min{-2.0, -1.5, -2.0};
    glm::dvec3 max{2.0, 1.0, 2.0};
    bool operator==(const Room&) const = default;
};

// A convex planar polygon lying in one face of the room, corners in order.
struct Window {
    std::vector<glm::dvec3> corners;
    Face face = Face::z_min; // derived by the loader
    bool operator==(const Window&) const = default;
};

struct Panorama {
    std::string image;          // absolute or relative to the working directory (resolved by the loader)
    PanoramaFrame frame;
};

struct Scene {
    std::string path;           // the scene file it came from
    Panorama panorama;
    Room room;
    std::vector<Window> windows;
    Light light;
};

// Loads and validates a scene file. On failure returns false and sets `error` to one line
// "FILE:LINE: key 'a.b': reason". Never throws.
bool load_scene(const std::string& path, Scene* out, std::string* error);
// Same, from text already in memory (`path` is used for messages and to resolve the image).
// `check_image` = false skips the image file's existence check (fuzzing, tests).
bool parse_scene(const std::string& text, const std::string& path, Scene* out, std::string* error,
                 bool check_image = true);

} // namespace pl
