// renderer.cpp: PanoramaRenderer (see renderer.h).
#include "render/renderer.h"
#include <GLES2/gl2.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <malloc.h>
#include <sstream>

namespace pl {

PanoramaRenderer::~PanoramaRenderer() { destroy_panorama(&pano_); }

bool PanoramaRenderer::init(const RendererOptions& options, std::string* error) {
    options_ = options;
    caps_ = query_gl_caps();
    return view_.init(caps_, error) && lightmap_.init(caps_, error);
}

bool PanoramaRenderer::load_panorama(const Image& image, const PanoramaFrame& frame, std::string* error,
                                     const std::vector<Image>* mips) {
    frame_ = frame;
    return upload_panorama(image, caps_, effective_max_texture_size(caps_, options_.max_texture_size), &pano_, error,
                           mips);
}

bool PanoramaRenderer::load_panorama_file(const std::string& path, const PanoramaFrame& frame, std::string* error) {
    bool ok;
    {
        Image image;
        if (!load_image(path, options_.image, &image, error)) return false;
        ok = load_panorama(image, frame, error);
    }
    // The decoded pixels are in the GL texture now: hand the decoder's freed heap back to the
    // system (glibc keeps freed chunks below the mmap threshold resident otherwise).
    malloc_trim(0);
    return ok;
}

bool PanoramaRenderer::load_scene(const Scene& scene, std::string* error) {
    if (!load_panorama_file(scene.panorama.image, scene.panorama.frame, error)) return false;
    scene_ = scene;
    return true;
}

bool PanoramaRenderer::uses_cpu_mips(int width, int height) const {
    return panorama_uses_cpu_mips(width, height, caps_, effective_max_texture_size(caps_, options_.max_texture_size));
}

void PanoramaRenderer::reserve_panorama(int width, int height) {
    pl::reserve_panorama(width, height, caps_, effective_max_texture_size(caps_, options_.max_texture_size), &pano_);
}

bool PanoramaRenderer::load_scene(const Scene& scene, DecodedPanorama&& pixels, std::string* error) {
    bool ok;
    {
        const DecodedPanorama px = std::move(pixels);
        ok = load_panorama(px.image, scene.panorama.frame, error, &px.mips);
    }
    malloc_trim(0); // as in load_panorama_file
    if (ok) scene_ = scene;
    return ok;
}

bool PanoramaRenderer::set_light(const std::optional<Light>& light, std::string* error) {
    if (!light) {
        light_on_ = false;
        return true;
    }
    if (!scene_) {
        *error = "a light needs a scene (the room and its windows)";
        return false;
    }
    const int max = caps_.max_texture_size - 2;
    int w = options_.lightmap_width > 0 ? options_.lightmap_width : std::min(pano_.width, 4096);
    w = std::min(w, max);
    int h = options_.lightmap_height > 0 ? options_.lightmap_height
                                         : std::max(1, int(std::lround(double(w) * pano_.height / pano_.width)));
    h = std::min(h, max);
    if (!lightmap_.update(*scene_, *light, options_.lightmap, w, h, nullptr, error)) return false;
    light_on_ = true;
    return true;
}

Camera PanoramaRenderer::clamp(const Camera& camera, int width, int height) const {
    return clamp_camera(frame_, camera, double(width) / double(std::max(height, 1)));
}

bool PanoramaRenderer::draw(unsigned fb, int width, int height, const Camera& camera, std::string* error) {
    if (pano_.tiles.empty()) {
        *error = "no panorama loaded";
        return false;
    }
    const LightLayer* light = light_on_ ? &lightmap_.layer() : nullptr;
    const Camera cam = options_.clamp_view ? clamp(camera, width, height) : camera;
    return view_.draw(pano_, frame_, cam, fb, width, height, light, options_.composite, error);
}

int PanoramaRenderer::warm_up(unsigned fb, int width, int height, std::string* error) {
    if (pano_.tiles.empty()) {
        *error = "no panorama loaded";
        return -1;
    }
    int draws = 0;
    if (scene_) {
        draws = lightmap_.warm_up(*scene_, scene_->light, options_.lightmap, error);
        if (draws < 0) return -1;
    }
    const LightTextureShapes shapes(caps_);
    const int view = view_.warm_up(pano_, frame_, fb, width, height, options_.composite, shapes.layers(), error);
    return view < 0 ? -1 : draws + view;
}

const char* PanoramaRenderer::sampling_path() const {
    if (!pano_.mipmapped) return "bilinear";
    return caps_.explicit_gradients ? "gradients" : "implicit";
}

bool parse_size(const std::string& s, int* w, int* h) {
    const size_t x = s.find('x');
    if (x == std::string::npos) return false;
    char* end = nullptr;
    const long a = std::strtol(s.c_str(), &end, 10);
    if (end != s.c_str() + x) return false;
    const long b = std::strtol(s.c_str() + x + 1, &end, 10);
    if (*end != '\0' || a <= 0 || b <= 0 || a > 65536 || b > 65536) return false;
    *w = int(a);
    *h = int(b);
    return true;
}

bool parse_doubles(const std::string& s, int count, double* out) {
    const char* p = s.c_str();
    for (int i = 0; i < count; ++i) {
        char* end = nullptr;
        out[i] = std::strtod(p, &end);
        if (end == p || !std::isfinite(out[i])) return false;
        p = end;
        if (i + 1 < count) {
            if (*p != ',') return false;
            ++p;
        }
    }
    return *p == '\0';
}

} // namespace pl
