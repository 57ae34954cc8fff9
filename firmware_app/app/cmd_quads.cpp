// cmd_quads.cpp: `panolight quads --scene FILE [--sun AZ,EL | --point X,Y,Z] [--method paper|quads|exact]
// [--tess N] [--max-error PX] [--size WxH]` prints the highlight as JSON: for each piece its face,
// window index, lit polygon in room coordinates and quads in panorama pixel coordinates.
// --size defaults to the panorama image's own size, read from its JPEG or PNG header (no
// decoding), or 2048x512 when the header cannot be read.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>
#include "app/command.h"
#include "base/log.h"
#include "geometry/highlight.h"
#include "scene/scene.h"

namespace pl {
namespace {

struct QuadsOptions {
    std::string scene;
    std::string sun, point, method = "quads", size;
    int tess = 0;
    double max_error = TessOptions{}.max_error_px;
};

// Parses exactly `n` comma-separated finite numbers.
bool parse_numbers(const std::string& s, int n, double* out) {
    const char* p = s.c_str();
    for (int i = 0; i < n; ++i) {
        char* end = nullptr;
        out[i] = std::strtod(p, &end);
        if (end == p || !std::isfinite(out[i])) return false;
        p = end;
        if (i + 1 < n) {
            if (*p != ',') return false;
            ++p;
        }
    }
    return *p == '\0';
}

bool parse_size(const std::string& s, int* w, int* h) {
    char* end = nullptr;
    const long a = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || (*end != 'x' && *end != 'X')) return false;
    const char* q = end + 1;
    const long b = std::strtol(q, &end, 10);
    if (end == q || *end != '\0' || a < 1 || b < 1 || a > 65536 || b > 65536) return false;
    *w = static_cast<int>(a);
    *h = static_cast<int>(b);
    return true;
}

// The image's size from its PNG IHDR or JPEG SOF header; false for anything else.
bool image_header_size(const std::string& path, int* w, int* h) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::vector<unsigned char> buf(1 << 16);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    const size_t n = static_cast<size_t>(in.gcount());
    auto be16 = [&](size_t i) { return (buf[i] << 8) | buf[i + 1]; };
    auto be32 = [&](size_t i) {
        return (static_cast<uint32_t>(buf[i]) << 24) | (static_cast<uint32_t>(buf[i + 1]) << 16) |
               (static_cast<uint32_t>(buf[i + 2]) << 8) | buf[i + 3];
    };
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (n >= 24 && std::equal(png, png + 8, buf.begin()) && std::equal(buf.begin() + 12, buf.begin() + 16, "IHDR")) {
        const uint32_t a = be32(16), b = be32(20);
        if (a < 1 || b < 1 || a > 65536 || b > 65536) return false;
        *w = static_cast<int>(a);
        *h = static_cast<int>(b);
        return true;
    }
    if (n < 4 || buf[0] != 0xFF || buf[1] != 0xD8) return false;
    size_t i = 2;
    while (i + 9 < n) {
        if (buf[i] != 0xFF) return false;
        const int marker = buf[i + 1];
        if (marker == 0xFF) { // fill byte
            ++i;
            continue;
        }
        const size_t len = static_cast<size_t>(be16(i + 2));
        const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
            const int b = be16(i + 5), a = be16(i + 7);
            if (a < 1 || b < 1) return false;
            *w = a;
            *h = b;
            return true;
        }
        if (len < 2) return false;
        i += 2 + len;
    }
    return false;
}

void print_vec3(const glm::dvec3& v) { std::printf("[%.9g, %.9g, %.9g]", v.x, v.y, v.z); }

int run_quads(const QuadsOptions& o) {
    Method method;
    if (!parse_method(o.method, &method)) {
        PL_ERROR("--method: unknown method '%s' (paper, quads or exact)", o.method.c_str());
        return exit_usage;
    }
    Light light;
    double v[3];
    Scene scene;
    std::string error;
    if (!load_scene(o.scene, &scene, &error)) {
        PL_ERROR("%s", error.c_str());
        return exit_failure;
    }
    light = scene.light;
    if (!o.sun.empty()) {
        if (!parse_numbers(o.sun, 2, v) || v[1] < -90.0 || v[1] > 90.0) {
            PL_ERROR("--sun: expected AZ,EL in degrees with EL in [-90, 90], got '%s'", o.sun.c_str());
            return exit_usage;
        }
        light = Light{};
        light.type = LightType::sun;
        light.azimuth_deg = v[0];
        light.elevation_deg = v[1];
    } else if (!o.point.empty()) {
        if (!parse_numbers(o.point, 3, v)) {
            PL_ERROR("--point: expected X,Y,Z in metres, got '%s'", o.point.c_str());
            return exit_usage;
        }
        light = Light{};
        light.type = LightType::point;
        light.position = {v[0], v[1], v[2]};
    }
    int width = 2048, height = 512;
    if (!o.size.empty()) {
        if (!parse_size(o.size, &width, &height)) {
            PL_ERROR("--size: expected WxH (1..65536), got '%s'", o.size.c_str());
            return exit_usage;
        }
    } else if (!image_header_size(scene.panorama.image, &width, &height)) {
        width = 2048;
        height = 512;
    }
    if (o.tess < 0 || o.tess > 64) {
        PL_ERROR("--tess: expected 0 (adaptive) to 64, got %d", o.tess);
        return exit_usage;
    }
    if (!(o.max_error >= 0.01 && o.max_error <= 100.0)) {
        PL_ERROR("--max-error: expected 0.01 to 100 pixels, got %g", o.max_error);
        return exit_usage;
    }
    TessOptions tess;
    tess.level = o.tess;
    tess.max_error_px = o.max_error;
    const Highlight h = compute_highlight(scene, light, method, width, height, tess);

    std::printf("{\n  \"scene\": \"%s\",\n  \"method\": \"%s\",\n  \"size\": [%d, %d],\n", o.scene.c_str(),
                method_name(method), width, height);
    if (light.type == LightType::sun)
        std::printf("  \"light\": {\"type\": \"sun\", \"azimuth_deg\": %.9g, \"elevation_deg\": %.9g},\n",
                    light.azimuth_deg, light.elevation_deg);
    else
        std::printf("  \"light\": {\"type\": \"point\", \"position\": [%.9g, %.9g, %.9g]},\n", light.position.x,
                    light.position.y, light.position.z);
    std::printf("  \"quad_count\": %d,\n  \"pieces\": [", h.quad_count());
    for (size_t i = 0; i < h.pieces.size(); ++i) {
        const HighlightPiece& p = h.pieces[i];
        std::printf("%s\n    {\"face\": \"%s\", \"window\": %d,\n     \"polygon\": [", i ? "," : "", face_name(p.face),
                    p.window);
        for (size_t k = 0; k < p.polygon.size(); ++k) {
            if (k) std::printf(", ");
            print_vec3(p.polygon[k]);
        }
        std::printf("],\n     \"quads\": [");
        for (size_t k = 0; k < p.quads.size(); ++k) {
            const PanoQuad& q = p.quads[k];
            std::printf("%s[[%.4f, %.4f], [%.4f, %.4f], [%.4f, %.4f], [%.4f, %.4f]]", k ? ",\n               " : "",
                        q.v[0].px.x, q.v[0].px.y, q.v[1].px.x, q.v[1].px.y, q.v[2].px.x, q.v[2].px.y, q.v[3].px.x,
                        q.v[3].px.y);
        }
        std::printf("]}");
    }
    std::printf("\n  ]\n}\n");
    return exit_ok;
}

CommandRun setup_quads(CLI::App& sub) {
    auto o = std::make_shared<QuadsOptions>();
    sub.add_option("--scene", o->scene, "Scene file (TOML, see docs/scene-format.md)")->required();
    auto* sun = sub.add_option("--sun", o->sun, "Sun azimuth,elevation in degrees (overrides the scene's light)");
    auto* point = sub.add_option("--point", o->point, "Point light x,y,z in metres (overrides the scene's light)");
    auto* method = sub.add_option("--method", o->method, "paper, quads (default) or exact (polygons only)");
    method->capture_default_str();
    auto* tess = sub.add_option("--tess", o->tess, "Fixed subdivision level per slice (0: adaptive, the default)");
    auto* max_error =
        sub.add_option("--max-error", o->max_error, "Adaptive tessellation: largest chord error in pixels (default 0.2)");
    sub.add_option("--size", o->size, "Panorama size WxH (default: the image's own size, else 2048x512)");
    // Contradictions (main.cpp refuses them with one line naming both; tests/cli/check_cli.py).
    forbid_together(sun, point, "one light at a time");
    forbid_together(max_error, tess, "a fixed tessellation level has no chord error to bound",
                    [o, max_error] { return max_error->count() > 0 && o->tess > 0; });
    for (CLI::Option* t : {tess, max_error})
        forbid_together(t, method, "only the quads method tessellates", [o] { return o->method != "quads"; });
    return [o]() { return run_quads(*o); };
}

} // namespace
PL_COMMAND("quads", "Print the highlight's pieces and quads as JSON", setup_quads);
} // namespace pl
