// truth.h: test helpers: the POV-Ray truth cases (tests/truth), an 8-bit mask reader
// (OpenImageIO, test-only) and mask comparison figures.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "scene/scene.h"

namespace pl::test {

extern const char* const kTruthCases[9];

// The truth folder (PANOLIGHT_TRUTH_DIR at build time: tests/truth in the source tree).
std::string truth_dir();

struct GrayImage {
    int width = 0, height = 0;
    std::vector<unsigned char> pixels;
};
// Reads the first channel of an image as 8 bits. False with `error` set when unreadable.
bool read_gray(const std::string& path, GrayImage* out, std::string* error);

struct MaskCompare {
    int64_t both = 0, only_a = 0, only_b = 0;
    double iou() const { return both + only_a + only_b == 0 ? 1.0 : double(both) / double(both + only_a + only_b); }
    int64_t differ() const { return only_a + only_b; }
};
MaskCompare compare_masks(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b);

// Lit texels with an unlit 4-neighbour (wrapping at the seam): the patch's edge, where a
// method that approximates curves can be wrong.
int64_t edge_texels(const std::vector<unsigned char>& mask, int width, int height);

// Loads case `name`'s scene.toml (image checked) and mask.png.
bool load_truth_case(const std::string& name, Scene* scene, GrayImage* mask, std::string* error);

} // namespace pl::test
