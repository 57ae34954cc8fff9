// test_exr_header_check.cpp: the OpenEXR header bounds check that runs before OpenEXR does
// (render/exr_header_check.h), on a real EXR from the fuzz seeds and on corrupted copies.
#include <gtest/gtest.h>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include "render/exr_header_check.h"
#include "render/image_load.h"

namespace pl {
namespace {

std::vector<char> read_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string write_temp(const std::string& name, const std::vector<char>& bytes) {
    const std::string path = testing::TempDir() + "pl_exr_" + name;
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    return path;
}

const std::string kSeed = std::string(PANOLIGHT_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_image/half_none.exr";

TEST(ExrHeaderCheck, AcceptsARealFileAndIgnoresOtherFormats) {
    const std::vector<char> exr = read_file(kSeed);
    ASSERT_GT(exr.size(), 100u);
    std::string why;
    EXPECT_TRUE(exr_headers_fit(kSeed, int64_t(exr.size()), &why)) << why;
    const std::string png = std::string(PANOLIGHT_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_image/rgb.png";
    EXPECT_TRUE(exr_headers_fit(png, 1000, &why));
}

TEST(ExrHeaderCheck, RejectsAnAttributeLargerThanTheFile) {
    std::vector<char> exr = read_file(kSeed);
    ASSERT_GT(exr.size(), 100u);
    // The first attribute's size follows its name and type, each NUL-terminated, from byte 8.
    size_t at = 8;
    while (exr[at] != 0) ++at;
    const std::string name(exr.data() + 8, at - 8);
    ++at;
    while (exr[at] != 0) ++at;
    ++at;
    exr[at + 3] = 0x70; // the size's top byte: about 1.8 GB, as the fuzzer's file declared
    const std::string path = write_temp("huge_attr.exr", exr);
    std::string why;
    EXPECT_FALSE(exr_headers_fit(path, int64_t(exr.size()), &why));
    EXPECT_NE(why.find("OpenEXR attribute '" + name + "' declares "), std::string::npos) << why;
    // Through load_image: one line naming the file, and no 1.8 GB allocation inside OpenEXR.
    Image image;
    std::string error;
    EXPECT_FALSE(load_image(path, ImageLoadOptions{}, &image, &error));
    EXPECT_EQ(error.rfind(path + ": corrupt or truncated image: OpenEXR attribute", 0), 0u) << error;
}

TEST(ExrHeaderCheck, RejectsATruncatedHeader) {
    std::vector<char> exr = read_file(kSeed);
    exr.resize(40);
    const std::string path = write_temp("truncated.exr", exr);
    std::string why;
    EXPECT_FALSE(exr_headers_fit(path, int64_t(exr.size()), &why));
    EXPECT_FALSE(why.empty());
}

} // namespace
} // namespace pl
