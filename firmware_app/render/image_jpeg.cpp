// image_jpeg.cpp: JPEG in through libjpeg-turbo directly, with the settings OpenImageIO 2.4 uses
// (the library's defaults: islow DCT, fancy upsampling, YCbCr -> RGB, gray stays one channel, no
// EXIF rotation), so the samples are the same. CMYK/YCCK files go to the plugin (OpenImageIO
// converts those itself). As in OpenImageIO, a warning (e.g. "Premature end of JPEG file", which
// libjpeg would otherwise pad over with gray) fails the file. libjpeg reports errors through
// error_exit, which longjmp()s back into run_jpeg_read: a C-style frame holding no object with a
// destructor.
#include "image_codecs.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
// clang-format off
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

namespace pl {
namespace {

enum class JpegStage { header, pixels };

struct JpegReadJob {
    jpeg_error_mgr err{}; // first: the callbacks get it back as cinfo->err
    std::jmp_buf jump{};
    FILE* file = nullptr;
    int64_t max_pixels = 0;
    int max_side = 0;
    std::vector<unsigned char>* pixels = nullptr;
    // results
    JDIMENSION width = 0, height = 0;
    int channels = 0;
    bool needs_oiio = false, too_big = false, no_memory = false;
    JpegStage stage = JpegStage::header;
    char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void jpeg_error_to_job(j_common_ptr cinfo) {
    auto* job = reinterpret_cast<JpegReadJob*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, job->message);
    std::longjmp(job->jump, 1);
}

void jpeg_message_to_job(j_common_ptr cinfo, int level) {
    if (level >= 0) return; // trace messages
    auto* job = reinterpret_cast<JpegReadJob*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, job->message);
    std::longjmp(job->jump, 1); // a warning fails the file, as in OpenImageIO
}

void jpeg_output_nothing(j_common_ptr) {}

unsigned char* grow_pixels(std::vector<unsigned char>* v, size_t bytes) noexcept {
    try {
        v->assign(bytes, 0);
        return v->data();
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

// true: ran to its end (pixels read, or needs_oiio / too_big / no_memory set); false: libjpeg
// stopped it (job->message, job->stage).
bool run_jpeg_read(JpegReadJob* job, jpeg_decompress_struct* cinfo) {
    cinfo->err = jpeg_std_error(&job->err);
    job->err.error_exit = jpeg_error_to_job;
    job->err.emit_message = jpeg_message_to_job;
    job->err.output_message = jpeg_output_nothing;
    if (setjmp(job->jump)) {
        jpeg_destroy_decompress(cinfo);
        return false;
    }
    jpeg_create_decompress(cinfo);
    jpeg_stdio_src(cinfo, job->file);
    jpeg_read_header(cinfo, TRUE);
    job->width = cinfo->image_width;
    job->height = cinfo->image_height;
    const J_COLOR_SPACE space = cinfo->jpeg_color_space;
    if (int64_t(job->width) > job->max_side || int64_t(job->height) > job->max_side ||
        int64_t(job->width) * int64_t(job->height) > job->max_pixels) {
        job->too_big = true; // before the plugin question: a huge file never loads OpenImageIO
    } else if (space == JCS_CMYK || space == JCS_YCCK || (cinfo->num_components != 1 && cinfo->num_components != 3)) {
        job->needs_oiio = true;
    } else {
        jpeg_start_decompress(cinfo);
        job->channels = cinfo->output_components;
        const size_t row_bytes = size_t(cinfo->output_width) * size_t(cinfo->output_components);
        unsigned char* data = grow_pixels(job->pixels, row_bytes * cinfo->output_height);
        if (!data) {
            job->no_memory = true;
        } else {
            job->stage = JpegStage::pixels;
            while (cinfo->output_scanline < cinfo->output_height) {
                JSAMPROW row = data + size_t(cinfo->output_scanline) * row_bytes;
                jpeg_read_scanlines(cinfo, &row, 1);
            }
            jpeg_finish_decompress(cinfo);
        }
    }
    jpeg_destroy_decompress(cinfo);
    return true;
}

} // namespace

Decoded decode_jpeg(const std::string& path, int64_t max_pixels, int max_side, RawImage* out, std::string* error) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
        *error = path + ": cannot read image: " + std::strerror(errno);
        return Decoded::failed;
    }
    JpegReadJob job;
    job.file = f;
    job.max_pixels = max_pixels;
    job.max_side = max_side;
    job.pixels = &out->bytes;
    jpeg_decompress_struct cinfo{};
    const bool ran = run_jpeg_read(&job, &cinfo);
    std::fclose(f);
    if (!ran) {
        out->bytes.clear();
        *error = path + (job.stage == JpegStage::header ? ": cannot read image: " : ": corrupt or truncated image: ") +
                 image_error_line(job.message);
        return Decoded::failed;
    }
    if (job.too_big) {
        image_within_limits(path, job.width, job.height, max_pixels, max_side, error);
        return Decoded::failed;
    }
    if (job.needs_oiio) return Decoded::use_oiio;
    if (job.no_memory) {
        *error = path + ": out of memory for the pixels of a " + std::to_string(job.width) + "x" +
                 std::to_string(job.height) + " image";
        return Decoded::failed;
    }
    out->width = int(job.width);
    out->height = int(job.height);
    out->channels = job.channels;
    out->kind = SampleKind::u8;
    return Decoded::ok;
}

} // namespace pl
