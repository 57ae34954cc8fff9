// truth_io.cpp: see truth.h: reading the truth masks with OpenImageIO (test binaries only).
#include "truth.h"
#include <OpenImageIO/imageio.h>

namespace pl::test {

bool read_gray(const std::string& path, GrayImage* out, std::string* error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        *error = path + ": " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    out->width = spec.width;
    out->height = spec.height;
    out->pixels.assign(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height), 0);
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, out->pixels.data())) {
        *error = path + ": " + in->geterror();
        return false;
    }
    return true;
}

bool load_truth_case(const std::string& name, Scene* scene, GrayImage* mask, std::string* error) {
    const std::string dir = truth_dir() + "/" + name;
    if (!load_scene(dir + "/scene.toml", scene, error)) return false;
    return read_gray(dir + "/mask.png", mask, error);
}

} // namespace pl::test
