// hwsim_compare_screen.cpp: `hwsim_compare_screen SCREEN.png REFERENCE.png MAX_DIFF MAX_FRACTION`
// compares what QEMU's display showed (QMP screendump) with the same frame rendered headless.
// Passes when the sizes agree, no RGB channel differs by more than MAX_DIFF levels and at most
// MAX_FRACTION of the pixels differ at all (the lane's bar: 1 level on at most 0.001). Prints the
// figures either way, and a histogram of the differences.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/image_load.h"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: hwsim_compare_screen SCREEN.png REFERENCE.png MAX_DIFF MAX_FRACTION\n");
        return 2;
    }
    pl::Image a, b;
    std::string error;
    if (!pl::load_image(argv[1], {}, &a, &error) || !pl::load_image(argv[2], {}, &b, &error)) {
        std::fprintf(stderr, "hwsim_compare_screen: %s\n", error.c_str());
        return 1;
    }
    if (a.width != b.width || a.height != b.height) {
        std::fprintf(stderr, "hwsim_compare_screen: %s is %dx%d, %s is %dx%d\n", argv[1], a.width, a.height, argv[2],
                     b.width, b.height);
        return 1;
    }
    const int max_diff = std::atoi(argv[3]);
    const double max_fraction = std::atof(argv[4]);
    long differing = 0, histogram[4] = {0, 0, 0, 0}; // worst channel: 1, 2-3, 4-15, 16+
    int worst = 0;
    const long pixels = long(a.width) * a.height;
    for (long p = 0; p < pixels; ++p) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])));
        if (d == 0) continue;
        ++differing;
        worst = std::max(worst, d);
        ++histogram[d == 1 ? 0 : d < 4 ? 1 : d < 16 ? 2 : 3];
    }
    const double fraction = pixels ? double(differing) / double(pixels) : 0.0;
    std::printf("screen %s vs %s (%dx%d): %ld of %ld pixels differ (%.4f%%), max difference %d/255"
                " [1: %ld, 2-3: %ld, 4-15: %ld, 16+: %ld]\n",
                argv[1], argv[2], a.width, a.height, differing, pixels, 100.0 * fraction, worst, histogram[0],
                histogram[1], histogram[2], histogram[3]);
    return worst <= max_diff && fraction <= max_fraction ? 0 : 1;
}
