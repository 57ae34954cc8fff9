// test_image_decoders.cpp: panolight's own PNG/JPEG decoders (libpng, libjpeg-turbo) against
// OpenImageIO (the plugin path, the code that decoded every image before): for the bundled room,
// every image file under tests/ and the odd cases in tests/render/decoder_cases/ (palette, 1-bit
// and 16-bit gray, 16-bit RGB, interlaced, RGBA, 4:2:0/4:2:2/4:4:4, progressive, gray and CMYK
// JPEG, a JPEG with EXIF orientation 6), the decoded RGBA must be bit-identical, and a file one
// rejects the other rejects too.
#include <gtest/gtest.h>
#include <algorithm>
#include <dlfcn.h>
#include <filesystem>
#include <string>
#include <vector>
#include "render/image_load.h"

namespace pl::test {
namespace {

namespace fs = std::filesystem;

bool is_image_name(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".exr" || ext == ".hdr" || ext == ".tif";
}

std::vector<std::string> images_under(const fs::path& dir, bool recursive) {
    std::vector<std::string> out;
    auto add = [&](const fs::directory_entry& e) {
        if (e.is_regular_file() && is_image_name(e.path())) out.push_back(e.path().string());
    };
    if (recursive)
        for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
    else
        for (const auto& e : fs::directory_iterator(dir)) add(e);
    std::sort(out.begin(), out.end());
    return out;
}

// Decodes `path` both ways; returns whether it decoded (both agree on that, or the test fails).
bool expect_same(const std::string& path) {
    Image mine, oiio;
    std::string e1, e2;
    const bool ok1 = load_image_with(path, {}, ImageDecoder::automatic, &mine, &e1);
    const bool ok2 = load_image_with(path, {}, ImageDecoder::oiio, &oiio, &e2);
    EXPECT_EQ(ok1, ok2) << path << "\n  ours: " << (ok1 ? "decoded" : e1) << "\n  OIIO: " << (ok2 ? "decoded" : e2);
    if (!ok1 || !ok2) return false;
    EXPECT_EQ(mine.width, oiio.width) << path;
    EXPECT_EQ(mine.height, oiio.height) << path;
    if (mine.rgba != oiio.rgba) {
        size_t diff = 0, first = 0;
        for (size_t i = 0; i < std::min(mine.rgba.size(), oiio.rgba.size()); ++i)
            if (mine.rgba[i] != oiio.rgba[i] && diff++ == 0) first = i;
        ADD_FAILURE() << path << ": " << diff << " bytes differ, the first at pixel " << first / 4;
    }
    return true;
}

TEST(ImageDecoders, BundledRoomSameAsOpenImageIO) {
    const auto files = images_under(fs::path(PANOLIGHT_SOURCE_DIR) / "content/brick_room", false);
    ASSERT_GE(files.size(), 4u);
    for (const auto& f : files) EXPECT_TRUE(expect_same(f)) << f << " should decode";
}

TEST(ImageDecoders, BundledRoomNeedsNoPlugin) {
    // JPEG and 8-bit gray PNG are decoded here: the plugin (OpenImageIO) is never loaded for them.
    if (dlopen(PANOLIGHT_OIIO_PLUGIN_BUILD_PATH, RTLD_NOW | RTLD_NOLOAD))
        GTEST_SKIP() << "an earlier test in this process loaded the plugin (ctest runs each test alone)";
    for (const auto& f : images_under(fs::path(PANOLIGHT_SOURCE_DIR) / "content/brick_room", false)) {
        Image img;
        std::string error;
        ASSERT_TRUE(load_image(f, {}, &img, &error)) << error;
    }
    EXPECT_EQ(dlopen(PANOLIGHT_OIIO_PLUGIN_BUILD_PATH, RTLD_NOW | RTLD_NOLOAD), nullptr);
}

TEST(ImageDecoders, OddCasesSameAsOpenImageIO) {
    const auto files = images_under(fs::path(PANOLIGHT_SOURCE_DIR) / "tests/render/decoder_cases", false);
    ASSERT_GE(files.size(), 15u);
    for (const auto& f : files) EXPECT_TRUE(expect_same(f)) << f << " should decode";
}

TEST(ImageDecoders, EveryTestImageSameAsOpenImageIO) {
    // Good and bad files alike (truth masks, bad content, fuzz seeds and regressions).
    const auto files = images_under(fs::path(PANOLIGHT_SOURCE_DIR) / "tests", true);
    ASSERT_GE(files.size(), 30u);
    int decoded = 0;
    for (const auto& f : files) decoded += expect_same(f) ? 1 : 0;
    EXPECT_GE(decoded, 20) << "of " << files.size();
}

} // namespace
} // namespace pl::test
