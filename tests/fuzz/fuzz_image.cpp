// fuzz_image.cpp: libFuzzer target for the image loading wrapper (load_image: libpng, libjpeg-turbo,
// OpenImageIO in its plugin). The bytes are written to a tmpfs file whose extension follows the magic number
// (PNG, JPEG, EXR; others .png), because OpenImageIO picks its reader by extension first.
// Properties: never crashes; a rejection is one line starting with the file name; an accepted
// image has width*height*4 bytes within the limits.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <sanitizer/common_interface_defs.h>
#include <unistd.h>

#include "fuzz_util.h"
#include "render/image_load.h"

namespace {

const char* extension_for(const uint8_t* data, size_t size) {
    if (size >= 4 && std::memcmp(data, "\x89PNG", 4) == 0) return ".png";
    if (size >= 2 && data[0] == 0xff && data[1] == 0xd8) return ".jpg";
    if (size >= 4 && std::memcmp(data, "\x76\x2f\x31\x01", 4) == 0) return ".exr";
    return ".png";
}

} // namespace

// OpenImageIO 2.4's PNG reader builds a std::string in PNGInput::PngReadCallback (geterror) and
// libpng longjmps out of that callback on a read error, so the string is never freed: 31 bytes
// per corrupt PNG of that kind, upstream code (regressions/fuzz_image/oiio_png_text_leak.png).
// This one leak is suppressed for this target only; the stack needs the slow unwinder to show
// the OpenImageIO frame (Debian's libstdc++ has no frame pointers).
extern "C" const char* __lsan_default_suppressions() { return "leak:PNGInput::PngReadCallback\n"; }
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // load_image sends stderr to /dev/null while OpenImageIO runs (its libraries print): keep
    // the sanitizer reports on the real stderr.
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<intptr_t>(dup(2))));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const pl::fuzz::ScratchFile png(".png"), jpg(".jpg"), exr(".exr");
    const char* ext = extension_for(data, size);
    const pl::fuzz::ScratchFile& file = ext[1] == 'p' ? png : ext[1] == 'j' ? jpg : exr;
    if (!file.write(data, size)) return 0;
    pl::ImageLoadOptions options;
    // Small limits: the fuzzer explores the decoders, not 512 MiB allocations (the header check
    // against the real limits is in tests/badcontent: a PNG declaring 100000x100000).
    options.max_pixels = 1 << 20;
    options.max_side = 4096;
    pl::Image image;
    std::string error;
    if (!pl::load_image(file.path(), options, &image, &error)) {
        pl::fuzz::check_error_line(error, file.path());
        return 0;
    }
    if (image.width <= 0 || image.height <= 0 || int64_t(image.width) * image.height > options.max_pixels ||
        image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
        pl::fuzz::fail("accepted image has a wrong shape", std::to_string(image.width) + "x" + std::to_string(image.height));
    return 0;
}
