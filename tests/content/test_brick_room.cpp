// test_brick_room.cpp: checks the committed content/brick_room/ against its scene files:
// the files are there, the images have the sizes the scene files state, the geometry is
// consistent (window exactly on a face, eye inside, sun behind the window), and the POV-Ray
// sun reference agrees with its mask while the bundled panorama itself has no sun patch.
// Reads the TOML with toml++ directly, independently of the product's scene loader.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoom = fs::path(PANOLIGHT_CONTENT_DIR) / "brick_room";

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<unsigned char> pixels; // row-major, 8 bits per channel
};

bool read_image(const fs::path& path, Image* out, std::string* error) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        *error = path.string() + ": " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    out->width = spec.width;
    out->height = spec.height;
    out->channels = spec.nchannels;
    out->pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                       static_cast<size_t>(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, out->pixels.data())) {
        *error = path.string() + ": " + in->geterror();
        return false;
    }
    return true;
}

bool image_size(const fs::path& path, int* w, int* h) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return false;
    *w = in->spec().width;
    *h = in->spec().height;
    return true;
}

std::string read_text(const fs::path& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

template <typename View>
glm::dvec3 vec3(const View& node) {
    const toml::array* a = node.as_array();
    if (!a || a->size() != 3) return glm::dvec3(std::nan(""));
    return {a->get(0)->value<double>().value_or(std::nan("")),
            a->get(1)->value<double>().value_or(std::nan("")),
            a->get(2)->value<double>().value_or(std::nan(""))};
}

std::set<std::string> keys(const toml::table& t) {
    std::set<std::string> k;
    for (const auto& [key, value] : t) k.insert(std::string(key.str()));
    return k;
}

struct SceneCase {
    const char* file;
    const char* projection;
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.file; }

class SceneFile : public ::testing::TestWithParam<SceneCase> {
protected:
    void SetUp() override {
        path_ = kRoom / GetParam().file;
        ASSERT_TRUE(fs::exists(path_)) << path_;
        text_ = read_text(path_);
        try {
            table_ = toml::parse(text_, path_.string());
        } catch (const toml::parse_error& e) {
            FAIL() << path_ << ": " << e.description();
        }
    }
    fs::path path_;
    std::string text_;
    toml::table table_;
};

// Only the keys of the scene-file contract (issue 3), nothing else.
TEST_P(SceneFile, HasExactlyTheContractKeys) {
    EXPECT_EQ(keys(table_), (std::set<std::string>{"panorama", "room", "window", "light"}));
    std::set<std::string> pano{"image", "projection"};
    if (std::string(GetParam().projection) == "cylindrical") pano = {"image", "projection", "top", "bottom"};
    EXPECT_EQ(keys(*table_["panorama"].as_table()), pano);
    EXPECT_EQ(keys(*table_["room"].as_table()), (std::set<std::string>{"min", "max"}));
    EXPECT_EQ(keys(*table_["light"].as_table()),
              (std::set<std::string>{"type", "azimuth_deg", "elevation_deg"}));
    const toml::array* windows = table_["window"].as_array();
    ASSERT_NE(windows, nullptr);
    ASSERT_EQ(windows->size(), 1u);
    EXPECT_EQ(keys(*windows->get(0)->as_table()), (std::set<std::string>{"corners"}));
    EXPECT_EQ(table_["panorama"]["projection"].value_or(std::string()), GetParam().projection);
    EXPECT_EQ(table_["light"]["type"].value_or(std::string()), "sun");
}

// The image exists, has the size the file's "# Image size: WxH." line states, and that size
// fits the projection: W = 2H for equirectangular, square pixels at the horizon for the
// cylinder (H = (top - bottom) W / (2 pi)).
TEST_P(SceneFile, ImageHasTheStatedSize) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text_, m, std::regex(R"(# Image size: (\d+)x(\d+)\.)"))) << path_;
    const int stated_w = std::stoi(m[1]), stated_h = std::stoi(m[2]);
    const fs::path image = kRoom / table_["panorama"]["image"].value_or(std::string());
    int w = 0, h = 0;
    ASSERT_TRUE(image_size(image, &w, &h)) << image;
    EXPECT_EQ(w, stated_w) << image;
    EXPECT_EQ(h, stated_h) << image;
    if (std::string(GetParam().projection) == "equirectangular") {
        EXPECT_EQ(w, 2 * h);
    } else {
        const double top = table_["panorama"]["top"].value_or(std::nan(""));
        const double bottom = table_["panorama"]["bottom"].value_or(std::nan(""));
        ASSERT_GT(top, bottom);
        const double pixel_aspect = (top - bottom) / h / (2.0 * M_PI / w);
        EXPECT_NEAR(pixel_aspect, 1.0, 1e-3);
    }
}

// The eye is inside the room, the window lies exactly in the face z = max.z, inside it, and is
// a convex planar polygon; the sun shines in through it from behind (the wall ahead gets the
// patch), and stands above the horizon.
TEST_P(SceneFile, GeometryIsConsistent) {
    const glm::dvec3 lo = vec3(table_["room"]["min"]), hi = vec3(table_["room"]["max"]);
    for (int k = 0; k < 3; ++k) {
        EXPECT_LT(lo[k], 0.0);
        EXPECT_GT(hi[k], 0.0);
    }
    const toml::array* corners = table_["window"].as_array()->get(0)->as_table()->get("corners")->as_array();
    ASSERT_NE(corners, nullptr);
    ASSERT_GE(corners->size(), 3u);
    std::vector<glm::dvec3> c;
    for (const toml::node& n : *corners) {
        const toml::array* a = n.as_array();
        ASSERT_TRUE(a && a->size() == 3);
        c.push_back({a->get(0)->value<double>().value_or(std::nan("")),
                     a->get(1)->value<double>().value_or(std::nan("")),
                     a->get(2)->value<double>().value_or(std::nan(""))});
    }
    for (const glm::dvec3& p : c) {
        EXPECT_EQ(p.z, hi.z) << "a window corner is off the wall z = max.z";
        EXPECT_GE(p.x, lo.x);
        EXPECT_LE(p.x, hi.x);
        EXPECT_GE(p.y, lo.y);
        EXPECT_LE(p.y, hi.y);
    }
    // Convex, in order: every turn has the same sign (seen along +z), and the area is real.
    double area = 0.0;
    for (size_t i = 0; i < c.size(); ++i) {
        const glm::dvec3 a = c[i], b = c[(i + 1) % c.size()], d = c[(i + 2) % c.size()];
        const double turn = (b.x - a.x) * (d.y - b.y) - (b.y - a.y) * (d.x - b.x);
        EXPECT_GT(turn, 0.0) << "corner " << i + 1;
        area += a.x * b.y - b.x * a.y;
    }
    EXPECT_GT(area / 2.0, 1.0); // the 1.2 x 1.1 m opening
    const double az = table_["light"]["azimuth_deg"].value_or(std::nan(""));
    const double el = table_["light"]["elevation_deg"].value_or(std::nan(""));
    const glm::dvec3 to_sun(std::cos(glm::radians(el)) * std::sin(glm::radians(az)), std::sin(glm::radians(el)),
                            -std::cos(glm::radians(el)) * std::cos(glm::radians(az)));
    EXPECT_GT(to_sun.z, 0.5) << "the sun must be behind the window (azimuth near 180)";
    EXPECT_GT(el, 5.0);
    EXPECT_LT(el, 45.0);
}

INSTANTIATE_TEST_SUITE_P(BrickRoom, SceneFile,
                         ::testing::Values(SceneCase{"scene.toml", "cylindrical"},
                                           SceneCase{"scene_equirect.toml", "equirectangular"}),
                         [](const ::testing::TestParamInfo<SceneCase>& p) { return std::string(p.param.projection); });

TEST(BrickRoom, GeneratorAndDocsAreCommitted) {
    for (const char* f : {"src/brick_room.pov", "src/materials.inc", "src/brick_room_tool.py"})
        EXPECT_TRUE(fs::exists(kRoom / f)) << f;
    EXPECT_TRUE(fs::exists(kRoom / "../../scripts/make_brick_room.sh"));
}

// The POV-Ray sun reference: its mask is a clean 0/255 image at half the panorama's size whose
// lit texels are all in front of the default view; inside the (eroded) mask the sunlit render is
// much brighter than the bundled panorama, and away from it the two agree: the bundled room has
// no sun patch of its own, and the mask sits where the sun really is.
TEST(BrickRoom, SunReferenceMatchesItsMask) {
    Image unlit, lit, mask;
    std::string error;
    ASSERT_TRUE(read_image(kRoom / "room_cyl.jpg", &unlit, &error)) << error;
    ASSERT_TRUE(read_image(kRoom / "reference_sun_cyl.jpg", &lit, &error)) << error;
    ASSERT_TRUE(read_image(kRoom / "reference_sun_mask.png", &mask, &error)) << error;
    ASSERT_EQ(lit.width, unlit.width);
    ASSERT_EQ(lit.height, unlit.height);
    ASSERT_EQ(mask.channels, 1);
    ASSERT_EQ(mask.width * 2, unlit.width);
    ASSERT_EQ(mask.height * 2, unlit.height);

    const int mw = mask.width, mh = mask.height;
    auto at = [&](int i, int j) { return mask.pixels[static_cast<size_t>(j) * mw + static_cast<size_t>(i)]; };
    long lit_count = 0;
    for (int j = 0; j < mh; ++j)
        for (int i = 0; i < mw; ++i) {
            const unsigned v = at(i, j);
            ASSERT_TRUE(v == 0 || v == 255) << "mask value " << v << " at " << i << "," << j;
            if (v) {
                ++lit_count;
                EXPECT_GT(i, mw / 4) << "lit texel behind the default view";
                EXPECT_LT(i, 3 * mw / 4) << "lit texel behind the default view";
            }
        }
    EXPECT_GT(lit_count, 10000);

    // Mean brightness difference (sunlit minus bundled) over texels whose 5x5 neighbourhood is
    // uniformly lit or uniformly unlit, sampled at each mask texel's centre pixel.
    double sum_in = 0, sum_out = 0;
    long n_in = 0, n_out = 0;
    for (int j = 2; j < mh - 2; ++j)
        for (int i = 2; i < mw - 2; ++i) {
            int lit_nb = 0;
            for (int dj = -2; dj <= 2; ++dj)
                for (int di = -2; di <= 2; ++di) lit_nb += at(i + di, j + dj) ? 1 : 0;
            if (lit_nb != 0 && lit_nb != 25) continue;
            const size_t p = (static_cast<size_t>(2 * j + 1) * static_cast<size_t>(unlit.width) +
                              static_cast<size_t>(2 * i + 1)) * static_cast<size_t>(unlit.channels);
            double d = 0;
            for (int ch = 0; ch < 3; ++ch) d += double(lit.pixels[p + ch]) - double(unlit.pixels[p + ch]);
            d /= 3.0;
            if (lit_nb == 25) { sum_in += d; ++n_in; } else { sum_out += std::abs(d); ++n_out; }
        }
    ASSERT_GT(n_in, 0);
    ASSERT_GT(n_out, 0);
    EXPECT_GT(sum_in / double(n_in), 40.0) << "the sun patch is not brighter where the mask says";
    EXPECT_LT(sum_out / double(n_out), 2.0) << "the renders differ away from the sun patch";
}

} // namespace
