// compare_png.cpp: `compare_png A B TOLERANCE` exits 0 when the two images have the same size and
// no RGB channel differs by more than TOLERANCE levels; prints the largest difference.
#include <cstdio>
#include <cstdlib>
#include <string>
#include "render/image_load.h"

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: compare_png A.png B.png TOLERANCE\n");
        return 2;
    }
    pl::Image a, b;
    std::string error;
    if (!pl::load_image(argv[1], {}, &a, &error) || !pl::load_image(argv[2], {}, &b, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    if (a.width != b.width || a.height != b.height) {
        std::fprintf(stderr, "size %dx%d vs %dx%d\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    int worst = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        if (i % 4 != 3) worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    std::printf("%s vs %s: max difference %d/255\n", argv[1], argv[2], worst);
    return worst <= std::atoi(argv[3]) ? 0 : 1;
}
