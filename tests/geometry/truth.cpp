// truth.cpp: see truth.h (the parts without image I/O).
#include "truth.h"
#include <algorithm>

namespace pl::test {

const char* const kTruthCases[9] = {"straight", "corner", "floor_cyl", "floor_sph", "grazing",
                                    "point_close", "point_far", "ceiling", "corner_4k"};

std::string truth_dir() { return PANOLIGHT_TRUTH_DIR; }

MaskCompare compare_masks(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    MaskCompare c;
    const size_t n = std::min(a.size(), b.size());
    for (size_t k = 0; k < n; ++k) {
        const bool x = a[k] != 0, y = b[k] != 0;
        c.both += x && y;
        c.only_a += x && !y;
        c.only_b += !x && y;
    }
    return c;
}

int64_t edge_texels(const std::vector<unsigned char>& m, int width, int height) {
    int64_t n = 0;
    auto at = [&](int i, int j) { return m[static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i)] != 0; };
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            if (!at(i, j)) continue;
            const bool edge = !at((i + 1) % width, j) || !at((i + width - 1) % width, j) ||
                              (j > 0 && !at(i, j - 1)) || (j + 1 < height && !at(i, j + 1));
            n += edge;
        }
    return n;
}

} // namespace pl::test
