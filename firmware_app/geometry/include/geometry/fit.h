// fit.h: a room box, its yaw, its ceiling and its windows from pixels marked on a panorama
// (`panolight fit`, the points-file contract in docs/scene-format.md). Plain data in, a Scene and
// every point's residual out; no image I/O here (the command reads the image's size).
#pragma once
#include <optional>
#include <string>
#include <vector>
#include <glm/glm.hpp>
#include "scene/scene.h"

namespace pl {

// One marked pixel: continuous coordinates, (0, 0) the top-left corner of the top-left pixel.
struct FitPoint {
    glm::dvec2 px{0.0};
    std::string key;   // "fit.floor_corners[2]", for messages and the residual table
    unsigned line = 1; // its line in the points file
};

struct FitWindowMarks {
    std::vector<FitPoint> corners; // in order around the opening
    std::string key;               // "fit.window[0].corners"
    unsigned line = 1;
};

// The points file, parsed (parse_fit_points), plus the image's size (set by the caller).
struct FitInput {
    std::string path;            // the points file, for messages
    std::string image;           // resolved against the points file's folder
    unsigned image_line = 1;
    PanoramaFrame frame;         // projection, top, bottom; yaw is what the fit finds
    int width = 0, height = 0;   // the image's size in pixels
    double camera_height = 0.0;  // the lens above the floor, metres
    std::vector<FitPoint> floor, ceiling;
    std::optional<double> ceiling_height; // metres above the floor, instead of ceiling corners
    unsigned ceiling_line = 1;
    std::vector<FitWindowMarks> windows;
};

// Reads a points file's text. Errors are one line, "FILE:LINE: key 'fit.x': reason".
bool parse_fit_points(const std::string& text, const std::string& path, FitInput* out, std::string* error);

struct FitOptions {
    double max_residual_px = 3.0; // a point further than this from the fitted model is an error
};

struct FitResidual {
    std::string key;
    glm::dvec2 marked{0.0}, fitted{0.0};
    double px = 0.0; // distance between them (the column difference taken the short way round)
};

struct FitResult {
    Scene scene;                      // panorama (with yaw_deg), room, windows; default light
    std::vector<FitResidual> residuals; // every point, in the file's order
    double rms_px = 0.0;
    int worst = -1;                   // index into residuals
};

// Solves the box (walls, yaw; the floor from camera_height), the ceiling (from its corners by
// least squares, or ceiling_height) and each window (a rectangle with level edges when it has 4
// corners, else each corner where its ray meets the wall). Rejections name a key and a line:
// too few points, a point outside the image, two corners at one place, a floor corner above the
// horizon, points no box fits (the worst point and its residual), windows on no wall.
// `result` is filled as far as the fit got even on failure (residuals for the table).
bool fit_room(const FitInput& input, const FitOptions& options, FitResult* result, std::string* error);

// The fitted scene as a scene file's text; `image` is the path to write for panorama.image.
std::string fit_scene_toml(const FitResult& result, const std::string& image, const std::string& comment);

// The pixel where scene point `p` shows in a width x height panorama of `frame` (yaw included).
glm::dvec2 scene_point_to_pixel(const PanoramaFrame& frame, int width, int height, const glm::dvec3& p);

} // namespace pl
