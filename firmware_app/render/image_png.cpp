// image_png.cpp: PNG in and out through libpng directly (no OpenImageIO on the start path).
// Read: 8- and 16-bit gray, RGB and palette files without transparency, with the transforms
// OpenImageIO 2.4 applies (palette -> RGB, gray 1/2/4 -> 8 bits, interlace handled, no gamma), so
// the samples are the same; files with an alpha channel or tRNS go to the plugin, because
// OpenImageIO premultiplies their colour. libpng reports errors by longjmp(): the frames that call
// setjmp() are plain C-style functions that hold no object with a destructor. What a read found
// goes back in a DecodeReport (image_codecs.h); decode_file() (image_load.cpp) makes the messages.
#include "image_codecs.h"

#include <csetjmp>
#include <cstdio>
#include <new>
#include <png.h>

namespace pl {
namespace {

struct PngReadJob {
    DecodeReport* report = nullptr;
    png_bytepp rows = nullptr; // here, not a local: it changes after setjmp()
    png_uint_32 width = 0, height = 0;
    int bit_depth = 0;
};

// libpng's errors, reading or writing: the text goes into the message buffer given to libpng as
// its error pointer (kPngMessageBytes long), then back to the setjmp().
constexpr size_t kPngMessageBytes = sizeof(DecodeReport::message);
void png_error_to_buffer(png_structp png, png_const_charp message) {
    std::snprintf(static_cast<char*>(png_get_error_ptr(png)), kPngMessageBytes, "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}

// OpenImageIO silences libpng's warnings too (stderr goes to /dev/null while it decodes).
void png_warning_ignored(png_structp, png_const_charp) {}

// Returns true when the job ran to its end (pixels read, or a reason set: needs_oiio, too_big,
// no_memory); false after a libpng error (the report's message and in_pixels say which).
bool run_png_read(PngReadJob* job, FILE* file) {
    DecodeReport* r = job->report;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r->message, png_error_to_buffer, png_warning_ignored);
    if (!png) {
        std::snprintf(r->message, sizeof r->message, "cannot create a libpng reader");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        if (job->rows) png_free(png, job->rows);
        job->rows = nullptr;
        if (!info) std::snprintf(r->message, sizeof r->message, "cannot create a libpng reader");
        png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); // (sets info to null)
        return false;
    }
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff); // our own limits are checked below
    png_init_io(png, file);
    png_read_info(png, info);
    int interlace = 0, colour = 0;
    png_get_IHDR(png, info, &job->width, &job->height, &job->bit_depth, &colour, &interlace, nullptr, nullptr);
    r->width = job->width;
    r->height = job->height;
    const bool alpha = (colour & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (image_over_limits(r->width, r->height, r->max_pixels, r->max_side)) {
        r->too_big = true; // before the plugin question: a huge file never loads OpenImageIO
    } else if (alpha) {
        r->needs_oiio = true;
    } else {
        if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
        if (colour == PNG_COLOR_TYPE_GRAY && job->bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
        if (job->bit_depth == 16) png_set_swap(png); // host order (little-endian), as OIIO hands them
        if (job->bit_depth <= 8) { // 8-bit RGBA with alpha 255 from libpng itself (RawImage::opaque_rgba)
            if (colour == PNG_COLOR_TYPE_GRAY) png_set_gray_to_rgb(png);
            png_set_filler(png, 0xff, PNG_FILLER_AFTER);
            r->opaque_rgba = true;
        }
        png_set_interlace_handling(png);
        png_read_update_info(png, info);
        r->channels = png_get_channels(png, info);
        r->kind = png_get_bit_depth(png, info) == 16 ? SampleKind::u16 : SampleKind::u8;
        const size_t row_bytes = png_get_rowbytes(png, info);
        unsigned char* data = grow_pixels(r->pixels, row_bytes * job->height);
        if (!data) {
            r->no_memory = true;
        } else {
            r->in_pixels = true;
            job->rows = static_cast<png_bytepp>(png_malloc(png, sizeof(png_bytep) * job->height));
            for (png_uint_32 y = 0; y < job->height; ++y) job->rows[y] = data + size_t(y) * row_bytes;
            png_read_image(png, job->rows); // not png_read_end: OIIO ignores what follows the pixels
        }
    }
    if (job->rows) png_free(png, job->rows);
    job->rows = nullptr;
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

struct PngWriteJob {
    int width = 0, height = 0, channels = 0;
    const unsigned char* pixels = nullptr;
    std::vector<unsigned char>* out = nullptr;
    bool no_memory = false;
    char message[kPngMessageBytes] = {};
};

void png_write_to_vector(png_structp png, png_bytep data, png_size_t length) {
    auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
    try {
        job->out->insert(job->out->end(), data, data + length);
    } catch (const std::bad_alloc&) {
        job->no_memory = true;
    }
    if (job->no_memory) png_error(png, "out of memory"); // longjmp, outside the handler
}

void png_flush_nothing(png_structp) {}

bool run_png_write(PngWriteJob* job) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job->message, png_error_to_buffer, png_warning_ignored);
    if (!png) {
        std::snprintf(job->message, sizeof job->message, "cannot create a libpng writer");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        if (!info) std::snprintf(job->message, sizeof job->message, "cannot create a libpng writer");
        png_destroy_write_struct(&png, info ? &info : nullptr); // (sets info to null)
        return false;
    }
    png_set_write_fn(png, job, png_write_to_vector, png_flush_nothing);
    const int colour = job->channels == 1 ? PNG_COLOR_TYPE_GRAY
                       : job->channels == 3 ? PNG_COLOR_TYPE_RGB
                                            : PNG_COLOR_TYPE_RGB_ALPHA;
    png_set_IHDR(png, info, png_uint_32(job->width), png_uint_32(job->height), 8, colour, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const size_t row_bytes = size_t(job->width) * size_t(job->channels);
    for (int y = 0; y < job->height; ++y) png_write_row(png, job->pixels + size_t(y) * row_bytes);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

} // namespace

bool read_png(FILE* file, DecodeReport* report) {
    PngReadJob job;
    job.report = report;
    return run_png_read(&job, file);
}

bool encode_png(int width, int height, int channels, const unsigned char* pixels, std::vector<unsigned char>* png,
                std::string* error) {
    if (width <= 0 || height <= 0 || (channels != 1 && channels != 3 && channels != 4)) {
        *error = "cannot encode PNG: " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                 std::to_string(channels) + " is not a 1, 3 or 4 channel image";
        return false;
    }
    PngWriteJob job;
    job.width = width;
    job.height = height;
    job.channels = channels;
    job.pixels = pixels;
    job.out = png;
    png->clear();
    if (!run_png_write(&job)) {
        *error = std::string("cannot encode PNG: ") + image_error_line(job.message);
        return false;
    }
    return true;
}

} // namespace pl
