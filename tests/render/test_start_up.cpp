// test_start_up.cpp: the start-up's parts that `panolight run` overlaps (docs/performance.md,
// "Start-up"): the CPU mip chain against llvmpipe's glGenerateMipmap, textures drawn from it
// against ones drawn from GL's own chain, and the panorama decoded on a worker (good file, bad
// file, a worker never joined by take()). The tsan preset runs these under ThreadSanitizer.
#include <GLES3/gl3.h>
#include <gtest/gtest.h>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <tuple>
#include "gl_fixture.h"
#include "render/image_mips.h"
#include "render/texture_tiles.h"
#include "app/frame_renderer.h"

namespace pl::test {
namespace {

// test_panorama plus a pseudo-random low bit pattern, so that every rounding case of the 2x2
// mean (sums 0-3 mod 4) occurs in every channel.
Image noisy_panorama(int w, int h) {
    Image im = test_panorama(w, h);
    unsigned state = 12345;
    for (size_t i = 0; i < im.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        state = state * 1103515245u + 12345u;
        im.rgba[i] = static_cast<unsigned char>(std::min(255u, im.rgba[i] + ((state >> 16) & 7u)));
    }
    return im;
}

// Level `level` of the bound texture `tex`, read back through a framebuffer.
Image read_level(unsigned tex, int level, int w, int h) {
    unsigned fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, level);
    Image out;
    out.width = w;
    out.height = h;
    out.rgba.assign(size_t(w) * size_t(h) * 4, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    return out;
}

TEST(MipChain, ExactOnlyWhereEveryLevelHalves) {
    EXPECT_EQ(exact_mip_levels(4096, 2048, 4), 4);
    EXPECT_EQ(exact_mip_levels(16, 16, 4), 4);
    EXPECT_EQ(exact_mip_levels(4096, 1956, 4), 2); // the bundled cylindrical room: 1956 = 4 * 489
    EXPECT_EQ(exact_mip_levels(4104, 2048, 4), 3); // 4104 = 8 * 513
    EXPECT_EQ(exact_mip_levels(4097, 2048, 4), 0);
    EXPECT_EQ(exact_mip_levels(0, 16, 4), 0);
    Image odd;
    odd.width = 24;
    odd.height = 8;
    odd.rgba.assign(24 * 8 * 4, 7);
    const std::vector<Image> chain = build_mip_chain(odd, 4); // 24x8 -> 12x4 -> 6x2 -> 3x1 -> 1x1
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_EQ(chain[2].width, 3);
    EXPECT_EQ(chain[2].height, 1);
    EXPECT_EQ(chain[3].width, 1);
    EXPECT_EQ(chain[3].height, 1);
    for (const Image& level : chain)
        for (unsigned char v : level.rgba) EXPECT_EQ(int(v), 7); // a flat image stays flat, odd steps too
}

TEST(MipChain, RoundsTheMeanOfEachBlock) {
    Image im;
    im.width = 2;
    im.height = 2;
    im.rgba = {0, 1, 2, 255, 0, 1, 1, 255, 0, 0, 1, 255, 1, 0, 1, 255};
    const std::vector<Image> chain = build_mip_chain(im, 1);
    ASSERT_EQ(chain.size(), 1u);
    // Rows first, halves up: ((a + b + 1) / 2 + (c + d + 1) / 2 + 1) / 2.
    EXPECT_EQ(int(chain[0].rgba[0]), 1); // rows 0,0 -> 0 and 0,1 -> 1; then 0,1 -> 1 (a box mean: 0)
    EXPECT_EQ(int(chain[0].rgba[1]), 1); // rows 1,1 -> 1 and 0,0 -> 0; then 1,0 -> 1
    EXPECT_EQ(int(chain[0].rgba[2]), 2); // rows 2,1 -> 2 and 1,1 -> 1; then 2,1 -> 2 (a box mean: 1)
    EXPECT_EQ(int(chain[0].rgba[3]), 255);
}

// The chain glGenerateMipmap makes on this GL, level by level, against the CPU's.
TEST(MipChain, MatchesGlGenerateMipmap) {
    gl_display();
    GLint major = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    if (glGetError() != GL_NO_ERROR || major < 3) GTEST_SKIP() << "the CPU chain is used on GLES 3 only";
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const bool llvmpipe = renderer && std::strstr(renderer, "llvmpipe");
    for (auto [w, h] : {std::pair{512, 256}, {1024, 489}, {61, 64}, {100, 37}}) {
    const Image base = noisy_panorama(w, h);
    unsigned tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, base.width, base.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.rgba.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, kCpuMipLevels);
    glGenerateMipmap(GL_TEXTURE_2D);
    const std::vector<Image> cpu = build_mip_chain(base, kCpuMipLevels);
    ASSERT_EQ(int(cpu.size()), kCpuMipLevels);
    for (int level = 1; level <= kCpuMipLevels; ++level) {
        const Image& want = cpu[size_t(level - 1)];
        ASSERT_EQ(want.width, std::max(1, w >> level));
        ASSERT_EQ(want.height, std::max(1, h >> level));
        const Image got = read_level(tex, level, want.width, want.height);
        size_t differ = 0;
        int worst = 0;
        for (size_t i = 0; i < got.rgba.size(); ++i) {
            const int d = std::abs(int(got.rgba[i]) - int(want.rgba[i]));
            differ += d != 0;
            worst = std::max(worst, d);
        }
        std::printf("%dx%d level %d: %zu of %zu samples differ, by at most %d\n", w, h, level, differ,
                    got.rgba.size(), worst);
        // llvmpipe's chain exactly; another driver's filter is its own (within 2 after 4 levels).
        if (llvmpipe) EXPECT_EQ(worst, 0) << w << "x" << h << " level " << level;
        else EXPECT_LE(worst, 2) << w << "x" << h << " level " << level;
    }
    glDeleteTextures(1, &tex);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

std::string temp_file(const std::string& name);

// upload_panorama with the CPU chain against the old upload (glGenerateMipmap for every level):
// every level of every tile the same, untiled and tiled, with all four levels halving (512x256)
// and with odd sides (512x244 and 1024x489; tiled, levels 3-4 from GL from the CPU's level 2).
TEST(MipChain, UploadEqualsGlGeneratedUpload) {
    gl_display();
    const GlCaps caps = query_gl_caps();
    if (caps.gles_major < 3 || !caps.explicit_gradients) GTEST_SKIP() << "the CPU chain is used on GLES 3 only";
    const bool llvmpipe = caps.renderer.find("llvmpipe") != std::string::npos;
    for (auto [w, h, max] : {std::tuple{512, 256, 4096}, {512, 244, 4096}, {1024, 489, 4096}, {512, 256, 256},
                             {512, 240, 200}, {512, 244, 200}}) {
        const Image pano = noisy_panorama(w, h);
        PanoramaTexture cpu, gl;
        std::string error;
        ASSERT_TRUE(upload_panorama(pano, caps, max, &cpu, &error)) << error;
        setenv("PANOLIGHT_START", "gl-mipmaps", 1);
        const bool ok = upload_panorama(pano, caps, max, &gl, &error);
        unsetenv("PANOLIGHT_START");
        ASSERT_TRUE(ok) << error;
        // Untiled every level from the CPU; a tile only the levels that halve exactly.
        EXPECT_EQ(cpu.cpu_mip_levels, max >= w ? kCpuMipLevels : exact_mip_levels(w, h, kCpuMipLevels));
        EXPECT_EQ(gl.cpu_mip_levels, 0);
        ASSERT_EQ(cpu.tiles.size(), gl.tiles.size());
        EXPECT_EQ(cpu.tiles.size() > 1, max < 512) << w << "x" << h << " max " << max;
        for (size_t t = 0; t < cpu.tiles.size(); ++t)
            for (int level = 0; level <= kCpuMipLevels; ++level) {
                const int lw = std::max(1, cpu.tiles[t].tex_width >> level), lh = std::max(1, cpu.tiles[t].tex_height >> level);
                const Image a = read_level(cpu.tiles[t].texture, level, lw, lh);
                const Image b = read_level(gl.tiles[t].texture, level, lw, lh);
                const int d = max_difference(a, b);
                if (llvmpipe) EXPECT_EQ(d, 0) << w << "x" << h << " max " << max << " tile " << t << " level " << level;
                else EXPECT_LE(d, 2) << w << "x" << h << " max " << max << " tile " << t << " level " << level;
            }
        destroy_panorama(&cpu);
        destroy_panorama(&gl);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Storage made before the pixels (the start-up's reserve_panorama): used when the image has its
// size (the same texels as without it), deleted when not, never made for a tiled panorama.
TEST(MipChain, ReservedStorageIsUsedOrDeleted) {
    gl_display();
    const GlCaps caps = query_gl_caps();
    if (caps.gles_major < 3 || !caps.explicit_gradients) GTEST_SKIP() << "the CPU chain is used on GLES 3 only";
    const int live_before = frame_renderer_gl_live_objects();
    const Image pano = noisy_panorama(256, 128);
    std::string error;
    PanoramaTexture plain, used, other;
    ASSERT_TRUE(upload_panorama(pano, caps, 4096, &plain, &error)) << error;
    ASSERT_TRUE(reserve_panorama(256, 128, caps, 4096, &used));
    const unsigned storage = used.reserved;
    ASSERT_TRUE(upload_panorama(pano, caps, 4096, &used, &error)) << error;
    EXPECT_EQ(used.tiles.at(0).texture, storage); // filled, not made again
    EXPECT_EQ(used.reserved, 0u);
    for (int level = 0; level <= kCpuMipLevels; ++level)
        EXPECT_EQ(max_difference(read_level(plain.tiles[0].texture, level, 256 >> level, 128 >> level),
                                 read_level(used.tiles[0].texture, level, 256 >> level, 128 >> level)), 0)
            << "level " << level;
    ASSERT_TRUE(reserve_panorama(512, 256, caps, 4096, &other)); // the header said another size
    const unsigned wrong = other.reserved;
    ASSERT_TRUE(upload_panorama(pano, caps, 4096, &other, &error)) << error;
    EXPECT_FALSE(glIsTexture(wrong));
    EXPECT_EQ(other.tiles.at(0).tex_width, 256);
    PanoramaTexture tiled, dropped;
    EXPECT_FALSE(reserve_panorama(512, 256, caps, 256, &tiled)); // tiles: the old upload
    EXPECT_EQ(tiled.reserved, 0u);
    ASSERT_TRUE(reserve_panorama(256, 128, caps, 4096, &dropped)); // the decode failed: never filled
    destroy_panorama(&plain);
    destroy_panorama(&used);
    destroy_panorama(&other);
    destroy_panorama(&dropped);
    EXPECT_EQ(frame_renderer_gl_live_objects(), live_before);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(ImageSize, FromTheHeaderOnly) {
    int w = 0, h = 0;
    EXPECT_TRUE(read_image_size(std::string(PANOLIGHT_CONTENT_DIR) + "/brick_room/room_cyl.jpg", ImageLoadOptions{}, &w, &h));
    EXPECT_EQ(w, 4096);
    EXPECT_EQ(h, 1956);
    const Image pano = noisy_panorama(48, 20);
    const std::string png = temp_file("size.png");
    std::string error;
    ASSERT_TRUE(save_png(png, pano.width, pano.height, 4, pano.rgba.data(), &error)) << error;
    EXPECT_TRUE(read_image_size(png, ImageLoadOptions{}, &w, &h));
    EXPECT_EQ(w, 48);
    EXPECT_EQ(h, 20);
    ImageLoadOptions small;
    small.max_side = 40;
    EXPECT_FALSE(read_image_size(png, small, &w, &h)); // over the caps: no storage for it
    EXPECT_FALSE(read_image_size(temp_file("missing.jpg"), ImageLoadOptions{}, &w, &h));
    std::remove(png.c_str());
}

std::string temp_file(const std::string& name) { return ::testing::TempDir() + "start_up_" + name; }

TEST(PanoramaPrefetch, DecodesWhatLoadImageDecodes) {
    const Image pano = noisy_panorama(128, 64);
    const std::string path = temp_file("good.png");
    std::string error;
    ASSERT_TRUE(save_png(path, pano.width, pano.height, 4, pano.rgba.data(), &error)) << error;
    Image direct;
    ASSERT_TRUE(load_image(path, ImageLoadOptions{}, &direct, &error)) << error;
    PanoramaPrefetch prefetch;
    prefetch.start(path, ImageLoadOptions{});
    DecodedPanorama got;
    ASSERT_TRUE(prefetch.take(&got, &error)) << error;
    EXPECT_EQ(got.image.width, 128);
    EXPECT_EQ(got.image.rgba, direct.rgba);
    const std::vector<Image> chain = build_mip_chain(direct, kCpuMipLevels);
    ASSERT_EQ(got.mips.size(), chain.size());
    for (size_t k = 0; k < chain.size(); ++k) EXPECT_EQ(got.mips[k].rgba, chain[k].rgba) << "level " << k + 1;
    // Taken once: a second take is an error, not a second copy.
    EXPECT_FALSE(prefetch.take(&got, &error));
    std::remove(path.c_str());
}

// Told that the upload takes no CPU chain (GLES 2), the worker decodes and builds none; told yes,
// or not told at all, it builds it (DecodesWhatLoadImageDecodes checks the levels).
TEST(PanoramaPrefetch, SkipsTheChainWhenTheUploadTakesNone) {
    const Image pano = noisy_panorama(128, 64);
    const std::string path = temp_file("nochain.png");
    std::string error;
    ASSERT_TRUE(save_png(path, pano.width, pano.height, 4, pano.rgba.data(), &error)) << error;
    for (const bool wanted : {false, true}) {
        PanoramaPrefetch prefetch;
        prefetch.set_mips_wanted(wanted);
        prefetch.start(path, ImageLoadOptions{});
        DecodedPanorama got;
        ASSERT_TRUE(prefetch.take(&got, &error)) << error;
        EXPECT_EQ(got.image.width, 128);
        EXPECT_EQ(got.mips.size(), wanted ? size_t(kCpuMipLevels) : 0u) << (wanted ? "wanted" : "not wanted");
    }
    std::remove(path.c_str());
}

// panorama_uses_cpu_mips says what upload_panorama does: CPU levels exactly where it answers yes,
// untiled and tiled; on GLES 2 (the gles2 variants of this test) never.
TEST(MipChain, UsesCpuMipsSaysWhatTheUploadDoes) {
    gl_display();
    const GlCaps caps = query_gl_caps();
    for (auto [w, h, max] : {std::tuple{512, 256, 4096}, {512, 244, 4096}, {512, 256, 256}, {512, 240, 200}}) {
        const Image pano = noisy_panorama(w, h);
        PanoramaTexture tex;
        std::string error;
        ASSERT_TRUE(upload_panorama(pano, caps, max, &tex, &error)) << error;
        EXPECT_EQ(panorama_uses_cpu_mips(w, h, caps, max), tex.cpu_mip_levels > 0) << w << "x" << h << " max " << max;
        if (caps.gles_major < 3) {
            EXPECT_FALSE(panorama_uses_cpu_mips(w, h, caps, max));
        }
        destroy_panorama(&tex);
    }
}

// A file that does not decode gives load_image's own one line, naming the file.
TEST(PanoramaPrefetch, BadFileGivesLoadImagesError) {
    const std::string path = temp_file("garbage.jpg");
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        const unsigned char bytes[] = {0xff, 0xd8, 0xff, 0xe0, 'n', 'o', 't', ' ', 'a', ' ', 'j', 'p', 'e', 'g'};
        std::fwrite(bytes, 1, sizeof bytes, f);
        std::fclose(f);
    }
    for (const std::string& bad : {path, temp_file("missing.png")}) {
        Image direct;
        std::string want, error;
        EXPECT_FALSE(load_image(bad, ImageLoadOptions{}, &direct, &want));
        PanoramaPrefetch prefetch;
        prefetch.start(bad, ImageLoadOptions{});
        DecodedPanorama got;
        EXPECT_FALSE(prefetch.take(&got, &error));
        EXPECT_EQ(error, want);
        EXPECT_EQ(error.rfind(bad, 0), 0u) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos);
        EXPECT_TRUE(got.image.rgba.empty());
    }
    std::remove(path.c_str());
}

// Start-up can fail after the worker started (no display, a shader error): the prefetch is then
// destroyed without take(), and must join its worker, good file or bad (TSan and ASan see it).
TEST(PanoramaPrefetch, DestroyedWithoutTakeJoinsItsWorker) {
    const Image pano = noisy_panorama(256, 128);
    const std::string path = temp_file("untaken.png");
    std::string error;
    ASSERT_TRUE(save_png(path, pano.width, pano.height, 4, pano.rgba.data(), &error)) << error;
    for (int i = 0; i < 4; ++i) {
        PanoramaPrefetch prefetch;
        prefetch.start(i % 2 ? temp_file("missing.png") : path, ImageLoadOptions{});
    }
    PanoramaPrefetch never_started;
    DecodedPanorama got;
    EXPECT_FALSE(never_started.take(&got, &error));
    std::remove(path.c_str());
}

} // namespace
} // namespace pl::test
