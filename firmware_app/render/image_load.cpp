// image_load.cpp: OpenImageIO behind image_load.h. The pixel cap is checked from the header
// so a file that declares 100000 x 100000 never allocates; every OIIO error becomes one line.
// PNGs are encoded in memory and written with checked stdio calls (a full disk is an error).
#include "render/image_load.h"
#include "render/exr_header_check.h"
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pl {
namespace {

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string("unknown error") : s;
}

unsigned char encode_srgb(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<unsigned char>(std::lround(s * 255.0));
}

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

} // namespace

void tone_map_pixel(const float* rgb, double exposure, unsigned char* out) {
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::isfinite(rgb[k]) ? std::max(0.0, double(rgb[k]) * exposure) : 0.0;
    const double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    const double scale = lum > 0.0 ? (lum / (1.0 + lum)) / lum : 0.0;
    for (int k = 0; k < 3; ++k) out[k] = encode_srgb(c[k] * scale);
}

bool load_image(const std::string& path, const ImageLoadOptions& options, Image* out, std::string* error) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) {
        *error = path + ": no such file";
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        *error = path + ": not a regular file";
        return false;
    }
    if (st.st_size == 0) {
        *error = path + ": empty file (0 bytes)";
        return false;
    }
    if (std::string why; !exr_headers_fit(path, int64_t(st.st_size), &why)) {
        *error = path + ": corrupt or truncated image: " + one_line(why); // names come from the file
        return false;
    }
    QuietStderr quiet;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        *error = path + ": cannot read image: " + one_line(OIIO::geterror());
        return false;
    }
    const OIIO::ImageSpec spec = in->spec();
    const int64_t pixels = int64_t(spec.width) * int64_t(spec.height);
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1) {
        *error = path + ": unsupported image shape " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                 "x" + std::to_string(spec.nchannels);
        return false;
    }
    if (spec.width > options.max_side || spec.height > options.max_side || pixels > options.max_pixels) {
        *error = path + ": image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                 ", over the limit of " + std::to_string(options.max_pixels) + " pixels and " +
                 std::to_string(options.max_side) + " per side";
        return false;
    }
    const int channels = spec.nchannels;
    const bool is_float = spec.format.is_floating_point();
    const bool is_16 = spec.format.basetype == OIIO::TypeDesc::UINT16 || spec.format.basetype == OIIO::TypeDesc::INT16 ||
                       spec.format.basetype == OIIO::TypeDesc::UINT32 || spec.format.basetype == OIIO::TypeDesc::INT32;
    const OIIO::TypeDesc read_as = is_float ? OIIO::TypeDesc::FLOAT : is_16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    const size_t count = size_t(pixels) * size_t(channels);
    std::vector<unsigned char> raw(count * read_as.size());
    bool ok = false;
    try {
        ok = in->read_image(0, 0, 0, channels, read_as, raw.data());
    } catch (const std::exception& e) {
        *error = path + ": cannot read pixels: " + one_line(e.what());
        return false;
    }
    // A truncated file can read "successfully" with the missing rows filled in; OIIO still
    // records the error, so has_error() is checked as well as the return value.
    if (!ok || in->has_error()) {
        *error = path + ": corrupt or truncated image: " + one_line(in->geterror());
        return false;
    }
    in->close();

    out->width = spec.width;
    out->height = spec.height;
    out->rgba.assign(size_t(pixels) * 4, 255);
    const int colour = channels >= 3 ? 3 : 1;
    for (size_t i = 0; i < size_t(pixels); ++i) {
        unsigned char* o = &out->rgba[i * 4];
        if (is_float) {
            const float* p = reinterpret_cast<const float*>(raw.data()) + i * size_t(channels);
            const float rgb[3] = {p[0], p[colour == 3 ? 1 : 0], p[colour == 3 ? 2 : 0]};
            tone_map_pixel(rgb, options.exposure, o);
        } else if (is_16) {
            const uint16_t* p = reinterpret_cast<const uint16_t*>(raw.data()) + i * size_t(channels);
            for (int k = 0; k < 3; ++k) {
                const unsigned v = p[colour == 3 ? k : 0];
                o[k] = static_cast<unsigned char>((v * 255u + 32767u) / 65535u);
            }
        } else {
            const unsigned char* p = raw.data() + i * size_t(channels);
            for (int k = 0; k < 3; ++k) o[k] = p[colour == 3 ? k : 0];
        }
    }
    return true;
}

namespace {

// Writes all of `bytes` to an open stream and closes it; every step checked, because a full
// disk shows up only as a short fwrite or a failed fflush/fclose (ENOSPC, EDQUOT, EIO).
bool write_and_close(FILE* f, const std::vector<unsigned char>& bytes, const std::string& path, std::string* error) {
    const size_t put = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), f);
    int saved = put == bytes.size() ? 0 : errno;
    if (saved == 0 && std::fflush(f) != 0) saved = errno;
    if (std::fclose(f) != 0 && saved == 0) saved = errno;
    if (saved != 0) {
        *error = path + ": cannot write: " + std::strerror(saved);
        return false;
    }
    return true;
}

} // namespace

bool save_png(const std::string& path, int width, int height, int channels, const unsigned char* pixels,
              std::string* error) {
    // Encode into memory first: OpenImageIO's PNG writer does not check its write() calls, so a
    // file written by it on a full disk is cut short and still reported as saved.
    std::vector<unsigned char> png;
    OIIO::Filesystem::IOVecOutput memory(png);
    auto o = OIIO::ImageOutput::create("png", &memory);
    if (!o) {
        *error = path + ": cannot write: " + one_line(OIIO::geterror());
        return false;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!o->set_ioproxy(&memory) || !o->open(path, spec) || !o->write_image(OIIO::TypeDesc::UINT8, pixels) ||
        !o->close()) {
        *error = path + ": cannot encode PNG: " + one_line(o->geterror());
        return false;
    }
    o.reset();

    // A device or a pipe (e.g. /dev/full, or a link to one) is written in place; a file goes
    // through a temporary file in the same folder and a rename, so a failed write never leaves
    // half a PNG under the name (nor replaces a good older one).
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        FILE* f = std::fopen(path.c_str(), "wb");
        if (!f) {
            *error = path + ": cannot open for writing: " + std::strerror(errno);
            return false;
        }
        return write_and_close(f, png, path, error);
    }
    std::string tmp = path + ".tmp-XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) {
        *error = path + ": cannot create a temporary file next to it: " + std::strerror(errno);
        return false;
    }
    ::fchmod(fd, 0644); // mkstemp makes 0600; a screenshot is for people to look at
    FILE* f = ::fdopen(fd, "wb");
    if (!f) {
        const int saved = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        *error = path + ": cannot write: " + std::strerror(saved);
        return false;
    }
    if (!write_and_close(f, png, path, error)) {
        ::unlink(tmp.c_str());
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(tmp.c_str());
        *error = path + ": cannot write: rename from " + tmp + ": " + std::strerror(saved);
        return false;
    }
    return true;
}

} // namespace pl
