// test_scene.cpp: the scene loader accepts the documented format and rejects every kind of bad
// input with a one-line message that names the file, the line and the key.
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include "scene/scene.h"

namespace pl {
namespace {

const char* kGood = R"([panorama]
image = "room.jpg"
projection = "cylindrical"
top = 1.5
bottom = -1.5
[room]
min = [-2.0, -1.5, -2.0]
max = [ 2.0,  1.0,  2.0]
[[window]]
corners = [[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]
[light]
type = "sun"
azimuth_deg = 180
elevation_deg = 10
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

// Parses `text` and expects failure whose message starts "scene.toml:LINE: " and names `key`.
void expect_error(const std::string& text, int line, const std::string& key, const std::string& reason_part = "") {
    Scene s;
    std::string err;
    EXPECT_FALSE(parse_scene(text, "dir/scene.toml", &s, &err, false)) << text;
    EXPECT_EQ(err.rfind("dir/scene.toml:" + std::to_string(line) + ": ", 0), 0u) << err;
    EXPECT_NE(err.find("key '" + key + "'"), std::string::npos) << err;
    if (!reason_part.empty()) {
        EXPECT_NE(err.find(reason_part), std::string::npos) << err;
    }
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(Scene, ParsesTheContractExample) {
    Scene s;
    std::string err;
    ASSERT_TRUE(parse_scene(kGood, "dir/scene.toml", &s, &err, false)) << err;
    EXPECT_EQ(s.panorama.image, "dir/room.jpg");
    EXPECT_EQ(s.panorama.frame.projection, Projection::cylindrical);
    EXPECT_EQ(s.panorama.frame.top, 1.5);
    EXPECT_EQ(s.panorama.frame.bottom, -1.5);
    EXPECT_EQ(s.room.min, glm::dvec3(-2, -1.5, -2));
    EXPECT_EQ(s.room.max, glm::dvec3(2, 1, 2));
    ASSERT_EQ(s.windows.size(), 1u);
    EXPECT_EQ(s.windows[0].face, Face::z_max);
    EXPECT_EQ(s.windows[0].corners.size(), 4u);
    EXPECT_EQ(s.light.type, LightType::sun);
    EXPECT_EQ(s.light.azimuth_deg, 180.0);
    EXPECT_EQ(s.light.elevation_deg, 10.0);
}

TEST(Scene, PointLightEquirectangularAndFaces) {
    std::string t = replace(kGood, "projection = \"cylindrical\"\ntop = 1.5\nbottom = -1.5\n",
                            "projection = \"equirectangular\"\n");
    t = replace(t, "type = \"sun\"\nazimuth_deg = 180\nelevation_deg = 10\n", "type = \"point\"\nposition = [0.3, 0.9, 3]\n");
    t = replace(t, "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]",
                "[[-2, -0.5, 0], [-2, -0.5, 1], [-2, 0.5, 0.5]]");
    t += "[[window]]\ncorners = [[-1, 1, -1], [1, 1, -1], [0, 1, 1]]\n";
    Scene s;
    std::string err;
    ASSERT_TRUE(parse_scene(t, "scene.toml", &s, &err, false)) << err;
    EXPECT_EQ(s.panorama.frame.projection, Projection::equirectangular);
    EXPECT_EQ(s.light.type, LightType::point);
    EXPECT_EQ(s.light.position, glm::dvec3(0.3, 0.9, 3));
    ASSERT_EQ(s.windows.size(), 2u);
    EXPECT_EQ(s.windows[0].face, Face::x_min);
    EXPECT_EQ(s.windows[1].face, Face::y_max);
}

TEST(Scene, FaceNamesAndSunDirection) {
    EXPECT_STREQ(face_name(Face::y_min), "y_min");
    EXPECT_STREQ(face_name(Face::z_max), "z_max");
    const glm::dvec3 s = sun_direction(90, 0);
    EXPECT_NEAR(s.x, 1, 1e-15);
    EXPECT_NEAR(s.z, 0, 1e-15);
    const glm::dvec3 b = sun_direction(180, 30);
    EXPECT_NEAR(b.z, std::cos(30 * 3.14159265358979323846 / 180), 1e-15);
    EXPECT_NEAR(b.y, 0.5, 1e-15);
    EXPECT_EQ(sun_direction(37, 90), glm::dvec3(0, 1, 0 * -1.0));
}

TEST(Scene, UnknownKeysAndTables) {
    expect_error(replace(kGood, "top = 1.5", "top = 1.5\ntopp = 1"), 5, "panorama.topp", "unknown key");
    expect_error(std::string(kGood) + "[extra]\na = 1\n", 15, "extra", "unknown key");
    expect_error(replace(kGood, "[[window]]\n", "[[window]]\nshape = 1\n"), 10, "window[0].shape", "unknown key");
    expect_error(replace(kGood, "type = \"sun\"", "type = \"sun\"\ncolor = 3"), 13, "light.color", "unknown key");
    expect_error(replace(kGood, "max = [", "mx = 1\nmax = ["), 8, "room.mx");
}

TEST(Scene, WrongTypes) {
    expect_error(replace(kGood, "top = 1.5", "top = \"high\""), 4, "panorama.top", "number");
    expect_error(replace(kGood, "image = \"room.jpg\"", "image = 3"), 2, "panorama.image", "string");
    expect_error(replace(kGood, "min = [-2.0, -1.5, -2.0]", "min = [-2.0, -1.5]"), 7, "room.min", "3 numbers");
    expect_error(replace(kGood, "min = [-2.0, -1.5, -2.0]", "min = [-2.0, true, -2.0]"), 7, "room.min[1]", "number");
    expect_error(replace(kGood, "elevation_deg = 10", "elevation_deg = [10]"), 14, "light.elevation_deg", "number");
    expect_error(replace(kGood, "[[window]]", "[window]"), 9, "window", "[[window]]");
    expect_error(replace(kGood, "[light]", "[lamp]"), 11, "lamp", "unknown key");
}

TEST(Scene, NaNAndInfinity) {
    expect_error(replace(kGood, "top = 1.5", "top = nan"), 4, "panorama.top", "finite");
    expect_error(replace(kGood, "max = [ 2.0,  1.0,  2.0]", "max = [ inf,  1.0,  2.0]"), 8, "room.max[0]", "finite");
    expect_error(replace(kGood, "azimuth_deg = 180", "azimuth_deg = -inf"), 13, "light.azimuth_deg", "finite");
    expect_error(replace(kGood, "[0.6, 0.6, 2.0], [-0.6", "[0.6, nan, 2.0], [-0.6"), 10, "window[0].corners[2][1]", "finite");
}

TEST(Scene, RoomBounds) {
    expect_error(replace(kGood, "min = [-2.0, -1.5, -2.0]", "min = [-2.0, 1.5, -2.0]"), 7, "room.min", "less than");
    expect_error(replace(kGood, "min = [-2.0, -1.5, -2.0]", "min = [0.5, -1.5, -2.0]"), 7, "room.min", "eye");
    expect_error(replace(kGood, "max = [ 2.0,  1.0,  2.0]", "max = [ 2.0,  0.0,  2.0]"), 8, "room.max", "eye");
    expect_error(replace(kGood, "max = [ 2.0,  1.0,  2.0]\n", ""), 6, "room.max", "missing");
    expect_error(replace(kGood, "[room]\nmin = [-2.0, -1.5, -2.0]\nmax = [ 2.0,  1.0,  2.0]\n", ""), 1, "room", "missing");
}

TEST(Scene, Windows) {
    const std::string corners = "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]";
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0]]"), 10, "window[0].corners", "at least 3");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, 0.6, 1.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "not planar");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 1.0], [0.6, -0.5, 1.0], [0.6, 0.6, 1.0], [-0.6, 0.6, 1.0]]"),
                 10, "window[0].corners", "face");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.6, 0.6, 2.0], [0.6, -0.5, 2.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "not convex");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.0, 0.0, 2.0], [0.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "not convex");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [2.6, -0.5, 2.0], [2.6, 0.6, 2.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "outside face z_max");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [0.6, -0.5, 2.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "coincide");
    expect_error(replace(kGood, corners, "[[-0.6, -0.5, 2.0], [0.0, -0.5, 2.0], [0.6, -0.5, 2.0], [-0.6, 0.6, 2.0]]"),
                 10, "window[0].corners", "collinear");
    // A pentagram: every turn the same way, but it goes round twice.
    expect_error(replace(kGood, corners, "[[0, 1, 2], [0.588, -0.809, 2], [-0.951, 0.309, 2], [0.951, 0.309, 2], [-0.588, -0.809, 2]]"),
                 10, "window[0].corners", "crosses itself");
    expect_error(replace(kGood, "[[window]]\ncorners = " + corners + "\n", ""), 1, "window", "at least one");
    expect_error(replace(kGood, "corners = " + corners, "corners = 5"), 10, "window[0].corners", "array");
    // The second window's errors name it.
    expect_error(replace(kGood, "[light]", "[[window]]\ncorners = [[2, 0, 0], [2, 1, 0], [1.9, 1, 1]]\n[light]"), 12,
                 "window[1].corners");
}

TEST(Scene, Light) {
    expect_error(replace(kGood, "type = \"sun\"", "type = \"lamp\""), 12, "light.type", "unknown light type");
    expect_error(replace(kGood, "elevation_deg = 10", "elevation_deg = 91"), 14, "light.elevation_deg", "[-90, 90]");
    expect_error(replace(kGood, "elevation_deg = 10", "elevation_deg = 10\nposition = [0, 0, 3]"), 15, "light.position",
                 "not allowed");
    expect_error(replace(kGood, "type = \"sun\"", "type = \"point\""), 13, "light.azimuth_deg", "not allowed");
    expect_error(replace(kGood, "type = \"sun\"\nazimuth_deg = 180\nelevation_deg = 10", "type = \"point\""), 11,
                 "light.position", "missing");
    expect_error(replace(kGood, "azimuth_deg = 180\n", ""), 11, "light.azimuth_deg", "missing");
    // [light] is optional: a knob or --sun supplies it.
    Scene s;
    std::string err;
    EXPECT_TRUE(parse_scene(replace(kGood, "[light]\ntype = \"sun\"\nazimuth_deg = 180\nelevation_deg = 10\n", ""),
                            "scene.toml", &s, &err, false)) << err;
}

TEST(Scene, Panorama) {
    expect_error(replace(kGood, "projection = \"cylindrical\"", "projection = \"fisheye\""), 3, "panorama.projection",
                 "unknown projection");
    expect_error(replace(kGood, "top = 1.5", "top = -1.5"), 4, "panorama.top", "greater than");
    expect_error(replace(kGood, "bottom = -1.5\n", ""), 1, "panorama.bottom", "missing");
    expect_error(replace(kGood, "projection = \"cylindrical\"", "projection = \"equirectangular\""), 4, "panorama.top",
                 "not allowed");
    expect_error(replace(kGood, "image = \"room.jpg\"\n", ""), 1, "panorama.image", "missing");
}

TEST(Scene, TomlSyntaxAndDuplicateKeys) {
    Scene s;
    std::string err;
    EXPECT_FALSE(parse_scene(replace(kGood, "top = 1.5", "top = 1.5\ntop = 2"), "scene.toml", &s, &err, false));
    EXPECT_EQ(err.rfind("scene.toml:5: ", 0), 0u) << err;
    EXPECT_NE(err.find("top"), std::string::npos) << err;
    EXPECT_FALSE(parse_scene(replace(kGood, "[room]", "[room"), "scene.toml", &s, &err, false));
    EXPECT_EQ(err.rfind("scene.toml:6: ", 0), 0u) << err;
    EXPECT_FALSE(parse_scene(std::string(kGood) + "[room]\n", "scene.toml", &s, &err, false));
    EXPECT_EQ(err.rfind("scene.toml:15: ", 0), 0u) << err;
}

TEST(Scene, ImageFileResolvedAgainstTheSceneFile) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pl_scene_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string scene_path = (dir / "scene.toml").string();
    { std::ofstream(scene_path) << kGood; }
    Scene s;
    std::string err;
    EXPECT_FALSE(load_scene(scene_path, &s, &err));
    EXPECT_EQ(err.rfind(scene_path + ":2: key 'panorama.image'", 0), 0u) << err;
    EXPECT_NE(err.find("not found"), std::string::npos) << err;
    { std::ofstream(dir / "room.jpg") << "x"; }
    EXPECT_TRUE(load_scene(scene_path, &s, &err)) << err;
    EXPECT_EQ(s.panorama.image, (dir / "room.jpg").string());
    EXPECT_EQ(s.path, scene_path);
    EXPECT_FALSE(load_scene((dir / "missing.toml").string(), &s, &err));
    EXPECT_NE(err.find("missing.toml"), std::string::npos);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace pl
