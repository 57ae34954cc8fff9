// test_image_load.cpp: images in through OpenImageIO. Bad files (missing, zero bytes, truncated
// JPEG, garbage PNG, a PNG header declaring 100000 x 100000, over the pixel cap) give one line
// naming the file and no crash; 16-bit and float (EXR) files convert as documented; save_png
// round-trips and reports a full disk (/dev/full) as one line naming the file.
#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>
#include "render/image_load.h"

namespace pl::test {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "pl_image_" + name; }

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

uint32_t crc32(const unsigned char* p, size_t n) {
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

void put32(std::vector<unsigned char>* v, uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) v->push_back(static_cast<unsigned char>(x >> s));
}

// A well-formed PNG signature + IHDR (with a correct CRC) declaring width x height, no pixels.
std::vector<unsigned char> png_header_only(uint32_t width, uint32_t height) {
    std::vector<unsigned char> v = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> chunk = {'I', 'H', 'D', 'R'};
    put32(&chunk, width);
    put32(&chunk, height);
    chunk.insert(chunk.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA
    put32(&v, 13);
    v.insert(v.end(), chunk.begin(), chunk.end());
    put32(&v, crc32(chunk.data(), chunk.size()));
    // An IDAT (libpng stops reading the header there) and an IEND: only the size is wrong.
    const unsigned char idat[6] = {'I', 'D', 'A', 'T', 0x78, 0x9c};
    put32(&v, 2);
    v.insert(v.end(), idat, idat + 6);
    put32(&v, crc32(idat, 6));
    const unsigned char iend[4] = {'I', 'E', 'N', 'D'};
    put32(&v, 0);
    v.insert(v.end(), iend, iend + 4);
    put32(&v, crc32(iend, 4));
    return v;
}

void expect_one_line_error(const std::string& path, const ImageLoadOptions& o = {}) {
    Image img;
    std::string error;
    EXPECT_FALSE(load_image(path, o, &img, &error)) << path;
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(ImageLoad, BadFilesGiveOneLineNamingTheFile) {
    expect_one_line_error(temp_path("missing.png"));
    write_bytes(temp_path("empty.jpg"), {});
    expect_one_line_error(temp_path("empty.jpg"));
    std::vector<unsigned char> garbage = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (int i = 0; i < 500; ++i) garbage.push_back(static_cast<unsigned char>((i * 7919) & 255));
    write_bytes(temp_path("garbage.png"), garbage);
    expect_one_line_error(temp_path("garbage.png"));
    write_bytes(temp_path("huge.png"), png_header_only(100000, 100000));
    {
        Image img;
        std::string error;
        EXPECT_FALSE(load_image(temp_path("huge.png"), {}, &img, &error));
        EXPECT_NE(error.find("100000x100000"), std::string::npos) << error; // caught by the cap
    }
    expect_one_line_error(temp_path("huge.png"));

    // A real JPEG cut short.
    std::vector<unsigned char> px(size_t(256) * 128 * 3);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<unsigned char>((i * 31) ^ (i >> 7));
    std::string error;
    ASSERT_TRUE(save_png(temp_path("whole.jpg"), 256, 128, 3, px.data(), &error)) << error;
    std::ifstream in(temp_path("whole.jpg"), std::ios::binary);
    std::vector<unsigned char> jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(jpeg.size(), 2000u);
    jpeg.resize(jpeg.size() / 3);
    write_bytes(temp_path("truncated.jpg"), jpeg);
    expect_one_line_error(temp_path("truncated.jpg"));
}

TEST(ImageLoad, PixelCapIsCheckedFromTheHeader) {
    std::vector<unsigned char> px(size_t(64) * 64 * 3, 100);
    std::string error;
    ASSERT_TRUE(save_png(temp_path("small.png"), 64, 64, 3, px.data(), &error)) << error;
    ImageLoadOptions o;
    o.max_pixels = 1000;
    expect_one_line_error(temp_path("small.png"), o);
    Image img;
    ASSERT_TRUE(load_image(temp_path("small.png"), {}, &img, &error)) << error;
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(int(img.rgba[0]), 100);
    EXPECT_EQ(int(img.rgba[3]), 255);
}

TEST(ImageLoad, SixteenBitAndFloatConvert) {
    const std::string p16 = temp_path("deep.png");
    {
        std::vector<uint16_t> px = {0, 65535, 32896, 257, 1000, 60000};
        auto out = OIIO::ImageOutput::create(p16);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(p16, OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::UINT16)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
        out->close();
    }
    Image img;
    std::string error;
    ASSERT_TRUE(load_image(p16, {}, &img, &error)) << error;
    EXPECT_EQ(int(img.rgba[0]), 0);
    EXPECT_EQ(int(img.rgba[1]), 255);
    EXPECT_EQ(int(img.rgba[2]), 128);
    EXPECT_EQ(int(img.rgba[4]), 1);

    const std::string pexr = temp_path("hdr.exr");
    const float lin[6] = {0.f, 0.f, 0.f, 1.f, 0.5f, 0.25f};
    {
        auto out = OIIO::ImageOutput::create(pexr);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(pexr, OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, lin));
        out->close();
    }
    ASSERT_TRUE(load_image(pexr, {}, &img, &error)) << error;
    unsigned char expect[3];
    tone_map_pixel(lin + 3, 1.0, expect);
    EXPECT_EQ(int(img.rgba[0]), 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(int(img.rgba[4 + k]), int(expect[k]));
    // Reinhard keeps a bright pixel below white and the hue order.
    EXPECT_LT(int(expect[0]), 255);
    EXPECT_GT(expect[0], expect[1]);
    EXPECT_GT(expect[1], expect[2]);
}

// save_png: the round trip, and a full disk (/dev/full, which fails every write with ENOSPC)
// reported as one line naming the file instead of a silently lost screenshot.
TEST(SavePng, RoundTripsAndLeavesNoTemporaryFile) {
    const std::string dir = ::testing::TempDir() + "pl_save_png_dir";
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(std::filesystem::create_directories(dir));
    const std::string path = dir + "/shot.png";
    // Opaque: OpenImageIO reads a PNG with alpha < 255 as associated (premultiplied) colour.
    const std::vector<unsigned char> px = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 1, 2, 3, 255};
    std::string error;
    ASSERT_TRUE(save_png(path, 2, 2, 4, px.data(), &error)) << error;
    Image img;
    ASSERT_TRUE(load_image(path, {}, &img, &error)) << error;
    ASSERT_EQ(img.width, 2);
    ASSERT_EQ(img.height, 2);
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(int(img.rgba[size_t(i * 4 + k)]), int(px[size_t(i * 4 + k)]));
    // Overwriting an existing file works too, and only the PNG is left in the folder.
    ASSERT_TRUE(save_png(path, 2, 2, 4, px.data(), &error)) << error;
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        ++entries;
        EXPECT_EQ(e.path().filename(), "shot.png");
    }
    EXPECT_EQ(entries, 1);
    std::filesystem::remove_all(dir);
}

TEST(SavePng, FullDiskIsOneLineNamingTheFile) {
    const std::vector<unsigned char> px(64 * 64 * 3, 77);
    std::string error;
    EXPECT_FALSE(save_png("/dev/full", 64, 64, 3, px.data(), &error));
    EXPECT_EQ(error.rfind("/dev/full: ", 0), 0u) << error;
    EXPECT_NE(error.find(std::strerror(ENOSPC)), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;

    // Through a link named .png, as a screenshot path would be.
    const std::string link = temp_path("full_link.png");
    std::filesystem::remove(link);
    std::filesystem::create_symlink("/dev/full", link);
    error.clear();
    EXPECT_FALSE(save_png(link, 64, 64, 3, px.data(), &error));
    EXPECT_EQ(error.rfind(link + ": ", 0), 0u) << error;
    EXPECT_TRUE(std::filesystem::is_symlink(link)) << "the link to the device must stay";
    std::filesystem::remove(link);
}

TEST(SavePng, MissingFolderIsOneLineNamingTheFile) {
    const std::vector<unsigned char> px(4 * 4, 9);
    const std::string path = ::testing::TempDir() + "pl_no_such_folder/sub/shot.png";
    std::string error;
    EXPECT_FALSE(save_png(path, 4, 4, 1, px.data(), &error));
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
    EXPECT_FALSE(std::filesystem::exists(path));
}

} // namespace
} // namespace pl::test
