// truth.cpp: see truth.h (the parts without image I/O).
#include "truth.h"
#include <algorithm>
#include <cstdint>
#include <cstring>

namespace pl::test {

const char* const kTruthCases[9] = {"straight", "corner", "floor_cyl", "floor_sph", "grazing",
                                    "point_close", "point_far", "ceiling", "corner_4k"};

std::string truth_dir() { return PANOLIGHT_TRUTH_DIR; }

namespace {
// Eight mask bytes at once: most of a mask is 0 in both, and under the sanitizers each byte read
// is a call (Yaw and the quads tests compare masks of up to 1024 x 512 many times). The counts
// are the byte loops' own.
uint64_t word_at(const unsigned char* p) {
    uint64_t w;
    std::memcpy(&w, p, sizeof w);
    return w;
}
} // namespace

MaskCompare compare_masks(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    MaskCompare c;
    const size_t n = std::min(a.size(), b.size());
    size_t k = 0;
    for (; k < n; ++k) {
        if (k % 8 == 0 && k + 8 <= n && (word_at(a.data() + k) | word_at(b.data() + k)) == 0) {
            k += 7; // eight texels dark in both
            continue;
        }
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
    for (int j = 0; j < height; ++j) {
        const unsigned char* row = m.data() + static_cast<size_t>(j) * static_cast<size_t>(width);
        for (int i = 0; i < width; ++i) {
            if (i + 8 <= width && word_at(row + i) == 0) { // eight dark texels: none is an edge
                i += 7;
                continue;
            }
            if (!at(i, j)) continue;
            const bool edge = !at((i + 1) % width, j) || !at((i + width - 1) % width, j) ||
                              (j > 0 && !at(i, j - 1)) || (j + 1 < height && !at(i, j + 1));
            n += edge;
        }
    }
    return n;
}

} // namespace pl::test
