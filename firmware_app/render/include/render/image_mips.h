// image_mips.h: a panorama's mip chain built on the CPU, and the panorama decoded on a worker
// thread while the display and the shaders start. On llvmpipe glGenerateMipmap of a 4096x2048
// texture costs 150-220 ms of the start-up (docs/performance.md, "Start-up"); the same 2x2 box
// filter on the CPU costs a few ms and can run beside the EGL start.
#pragma once
#include <atomic>
#include <string>
#include <thread>
#include <vector>
#include "render/image_load.h"

namespace pl {

// $PANOLIGHT_START, a comma list, brings back the old start-up's parts for A/B runs and the
// tests that compare the two: "serial" (the player decodes the panorama after the shaders, in
// the main thread) and "gl-mipmaps" (glGenerateMipmap instead of the CPU chain).
bool start_option(const char* name);

// Levels 1..kCpuMipLevels are built on the CPU: GL_TEXTURE_MAX_LEVEL 4 (texture_tiles.h).
inline constexpr int kCpuMipLevels = 4;

// How many levels (at most max_levels) halve both sides exactly: level k needs each side a
// multiple of 2^k. A tile's levels are cut from the whole panorama's only that far (its borders
// and core scale exactly); past them GL generates a tile's levels itself (texture_tiles.cpp).
// 4096x2048: 4; 4096x1956: 2; an odd side: 0.
int exact_mip_levels(int width, int height, int max_levels);

// Levels 1..levels of `base` (sides max(1, side / 2) each), each from the one above, as llvmpipe's
// glGenerateMipmap makes them: a bilinear sample at each new texel's centre, along x then y, the
// coordinate rounded to 1/256 texel, 8-bit weights. Where both sides halve that is each row's
// pair averaged, halves rounded up, then the two results the same way:
// ((a + b + 1) / 2 + (c + d + 1) / 2 + 1) / 2 (a plain (a + b + c + d + 2) / 4 differs from GL's
// in 28% of the samples). The MipChain tests check it equals GL's chain exactly on llvmpipe,
// odd sides (4096x1956's level 3, 1024x489 -> 512x244) included.
std::vector<Image> build_mip_chain(const Image& base, int levels);

// A decoded panorama: the image and its levels 1..kCpuMipLevels (build_mip_chain).
struct DecodedPanorama {
    Image image;
    std::vector<Image> mips;
};

// load_image and build_mip_chain on a worker thread. start() launches it; take() joins and hands the result
// over (decoding in the caller if the thread could not be started). The destructor joins a
// thread that take() never joined, so no path (an error before take) leaves it running.
class PanoramaPrefetch {
public:
    PanoramaPrefetch() = default;
    PanoramaPrefetch(const PanoramaPrefetch&) = delete;
    PanoramaPrefetch& operator=(const PanoramaPrefetch&) = delete;
    ~PanoramaPrefetch();

    void start(const std::string& path, const ImageLoadOptions& options);
    // Whether the upload will use the CPU chain (panorama_uses_cpu_mips), once the GL is known;
    // false: the worker skips building it (GLES 2 mipmaps on the GPU). Until told, or when told
    // after the decode ended, it builds the chain, which the upload then ignores if unwanted.
    void set_mips_wanted(bool wanted) { mips_wanted_.store(wanted ? 1 : 0); }
    bool take(DecodedPanorama* out, std::string* error);
    const std::string& path() const { return path_; }
    // For the -v start-up log: the worker's decode and mip times and the caller's wait in take().
    double decode_ms() const { return decode_ms_; }
    double mips_ms() const { return mips_ms_; }
    double waited_ms() const { return waited_ms_; }

private:
    void work();

    std::string path_;
    ImageLoadOptions options_;
    std::thread thread_;
    bool started_ = false;
    std::atomic<int> mips_wanted_{-1}; // -1 not told yet, 0 no, 1 yes (set by the caller's thread)
    // Written by the worker, read only after join().
    bool ok_ = false;
    std::string error_;
    DecodedPanorama result_;
    double decode_ms_ = 0, mips_ms_ = 0, waited_ms_ = 0;
};

} // namespace pl
