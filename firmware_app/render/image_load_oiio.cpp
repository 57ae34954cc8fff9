// image_load_oiio.cpp: the OpenImageIO plugin (panolight-oiio.so, a MODULE). panolight decodes
// 8/16-bit PNG and baseline JPEG itself (image_png.cpp, image_jpeg.cpp); every other file (EXR,
// HDR, TIFF, PNG with alpha, CMYK JPEG, ...) comes here, through dlopen() at the first such image,
// so that linking OpenImageIO does not slow every start. C ABI: see image_codecs.h.
#include "image_codecs.h"

#include <OpenImageIO/imageio.h>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <unistd.h>

namespace {

// libpng and libjpeg print their own complaints to stderr before OIIO turns them into an error
// we report as one line; silence fd 2 while a file is decoded (loading happens at start-up,
// before other threads log).
class QuietStderr {
public:
    QuietStderr() {
        std::fflush(stderr);
        saved_ = dup(2);
        const int null_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (null_fd >= 0) {
            dup2(null_fd, 2);
            close(null_fd);
        }
    }
    ~QuietStderr() {
        if (saved_ >= 0) {
            std::fflush(stderr);
            dup2(saved_, 2);
            close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_ = -1;
};

int fail(pl_oiio_request* r, const std::string& message) {
    std::snprintf(r->error, sizeof r->error, "%s", message.c_str());
    return 0;
}

int read_image(pl_oiio_request* r) {
    const std::string path = r->path;
    QuietStderr quiet;
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail(r, path + ": cannot read image: " + pl::image_error_line(OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1)
        return fail(r, path + ": unsupported image shape " + std::to_string(spec.width) + "x" +
                           std::to_string(spec.height) + "x" + std::to_string(spec.nchannels));
    if (std::string why; !pl::image_within_limits(path, spec.width, spec.height, r->max_pixels, r->max_side, &why))
        return fail(r, why);
    const bool is_float = spec.format.is_floating_point();
    const bool is_16 = spec.format.basetype == OIIO::TypeDesc::UINT16 || spec.format.basetype == OIIO::TypeDesc::INT16 ||
                       spec.format.basetype == OIIO::TypeDesc::UINT32 || spec.format.basetype == OIIO::TypeDesc::INT32;
    const OIIO::TypeDesc read_as = is_float ? OIIO::TypeDesc::FLOAT : is_16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    const size_t bytes = size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels) * read_as.size();
    void* pixels = r->alloc(r->alloc_ctx, bytes);
    if (!pixels) return fail(r, path + ": out of memory for " + std::to_string(bytes) + " bytes of pixels");
    bool ok = false;
    try {
        ok = in->read_image(0, 0, 0, spec.nchannels, read_as, pixels);
    } catch (const std::exception& e) {
        return fail(r, path + ": cannot read pixels: " + pl::image_error_line(e.what()));
    }
    // A truncated file can read "successfully" with the missing rows filled in; OIIO still
    // records the error, so has_error() is checked as well as the return value.
    if (!ok || in->has_error()) return fail(r, path + ": corrupt or truncated image: " + pl::image_error_line(in->geterror()));
    in->close();
    r->width = spec.width;
    r->height = spec.height;
    r->channels = spec.nchannels;
    r->kind = int(is_float ? pl::SampleKind::f32 : is_16 ? pl::SampleKind::u16 : pl::SampleKind::u8);
    return 1;
}

} // namespace

extern "C" __attribute__((visibility("default"))) int panolight_oiio_read_v1(pl_oiio_request* r) {
    try {
        return read_image(r);
    } catch (const std::exception& e) {
        return fail(r, std::string(r->path) + ": cannot read image: " + pl::image_error_line(e.what()));
    } catch (...) {
        return fail(r, std::string(r->path) + ": cannot read image: unknown error");
    }
}
