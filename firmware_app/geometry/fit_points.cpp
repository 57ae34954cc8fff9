// fit_points.cpp: reads a `panolight fit` points file (docs/scene-format.md, "Points files")
// into a FitInput. Same error shape as the scene loader: "FILE:LINE: key 'fit.x': reason".
#include <filesystem>
#include "geometry/fit.h"
#include "scene/toml_kit.h"

namespace pl {
namespace {

using namespace tomlkit;

// [[x, y], ...] of pixel positions; `min`..`max` of them.
bool get_points(TomlCheck& r, const toml::node& n, const std::string& key, size_t min, size_t max,
                const char* what, std::vector<FitPoint>* out) {
    const toml::array* a = n.as_array();
    if (!a) return r.fail(line_of(n), key, "expected an array of pixel positions [[x, y], ...]");
    if (a->size() < min || a->size() > max) {
        const std::string range = min == max ? std::to_string(min)
                                  : max > 1000 ? "at least " + std::to_string(min)
                                               : std::to_string(min) + " to " + std::to_string(max);
        return r.fail(line_of(n), key, std::string("too few points: ") + what + " needs " + range +
                                           " (got " + std::to_string(a->size()) + ")");
    }
    out->clear();
    for (size_t i = 0; i < a->size(); ++i) {
        const std::string k = key + "[" + std::to_string(i) + "]";
        const toml::array* p = (*a)[i].as_array();
        if (!p || p->size() != 2) return r.fail(line_of((*a)[i]), k, "expected a pixel position [x, y]");
        FitPoint fp;
        fp.key = k;
        fp.line = line_of((*a)[i]);
        if (!get_number(r, (*p)[0], k + "[0]", &fp.px.x) || !get_number(r, (*p)[1], k + "[1]", &fp.px.y)) return false;
        out->push_back(fp);
    }
    return true;
}

bool get_positive(TomlCheck& r, const toml::node& n, const std::string& key, double* out) {
    if (!get_number(r, n, key, out)) return false;
    if (!(*out > 0.0)) return r.fail(line_of(n), key, "must be > 0 metres (got " + fmt_num(*out) + ")");
    return true;
}

bool parse_projection(TomlCheck& r, const toml::table& t, FitInput* out) {
    const toml::node* proj = t.get("projection");
    if (!proj) return r.fail(line_of(t), "fit.projection", "missing (\"cylindrical\" or \"equirectangular\")");
    std::string name;
    if (!get_string(r, *proj, "fit.projection", &name)) return false;
    const toml::node* top = t.get("top");
    const toml::node* bottom = t.get("bottom");
    if (name == "equirectangular") {
        out->frame.projection = Projection::equirectangular;
        if (top) return r.fail(line_of(*top), "fit.top", "not allowed for an equirectangular panorama");
        if (bottom) return r.fail(line_of(*bottom), "fit.bottom", "not allowed for an equirectangular panorama");
        return true;
    }
    if (name != "cylindrical")
        return r.fail(line_of(*proj), "fit.projection",
                      "unknown projection '" + name + "' (expected \"cylindrical\" or \"equirectangular\")");
    out->frame.projection = Projection::cylindrical;
    if (!top) return r.fail(line_of(t), "fit.top", "missing (cylindrical: y/sqrt(x^2+z^2) at the image's top edge)");
    if (!bottom) return r.fail(line_of(t), "fit.bottom", "missing (cylindrical: ... at the image's bottom edge)");
    if (!get_number(r, *top, "fit.top", &out->frame.top) || !get_number(r, *bottom, "fit.bottom", &out->frame.bottom))
        return false;
    if (!(out->frame.top > out->frame.bottom)) return r.fail(line_of(*top), "fit.top", "must be greater than fit.bottom");
    return true;
}

bool parse_windows(TomlCheck& r, const toml::table& t, FitInput* out) {
    const toml::node* wn = t.get("window");
    if (!wn) return r.fail(line_of(t), "fit.window", "missing: mark at least one window ([[fit.window]] corners)");
    const toml::array* warr = wn->as_array();
    if (!warr || !warr->is_array_of_tables() || warr->empty())
        return r.fail(line_of(*wn), "fit.window", "expected one or more [[fit.window]] tables");
    for (size_t i = 0; i < warr->size(); ++i) {
        const toml::table& wt = *(*warr)[i].as_table();
        const std::string key = "fit.window[" + std::to_string(i) + "]";
        if (!check_keys(r, wt, key + ".", {"corners"})) return false;
        FitWindowMarks w;
        w.key = key + ".corners";
        w.line = line_of(wt);
        const toml::node* c = wt.get("corners");
        if (!c) return r.fail(line_of(wt), w.key, "missing (the window's corners [[x, y], ...] in order)");
        w.line = line_of(*c);
        if (!get_points(r, *c, w.key, 3, 1u << 20, "a window", &w.corners)) return false;
        out->windows.push_back(std::move(w));
    }
    return true;
}

bool parse_fit_table(TomlCheck& r, const toml::table& t, const std::string& path, FitInput* out) {
    if (!check_keys(r, t, "fit.", {"image", "projection", "top", "bottom", "camera_height", "floor_corners",
                                   "ceiling_corners", "ceiling_height", "window"}))
        return false;
    const toml::node* image = t.get("image");
    if (!image) return r.fail(line_of(t), "fit.image", "missing (the panorama the points were marked on)");
    std::string name;
    if (!get_string(r, *image, "fit.image", &name)) return false;
    if (name.empty()) return r.fail(line_of(*image), "fit.image", "must not be empty");
    std::filesystem::path p(name);
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    out->image = p.lexically_normal().string();
    out->image_line = line_of(*image);
    if (!parse_projection(r, t, out)) return false;
    const toml::node* ch = t.get("camera_height");
    if (!ch) return r.fail(line_of(t), "fit.camera_height", "missing (the lens above the floor, metres)");
    if (!get_positive(r, *ch, "fit.camera_height", &out->camera_height)) return false;
    const toml::node* fc = t.get("floor_corners");
    if (!fc) return r.fail(line_of(t), "fit.floor_corners", "missing (3 or 4 floor corners [[x, y], ...])");
    if (!get_points(r, *fc, "fit.floor_corners", 3, 4, "the floor", &out->floor)) return false;
    const toml::node* cc = t.get("ceiling_corners");
    const toml::node* chh = t.get("ceiling_height");
    if (cc && chh)
        return r.fail(line_of(*chh), "fit.ceiling_height", "give ceiling_corners or ceiling_height, not both");
    if (!cc && !chh)
        return r.fail(line_of(t), "fit.ceiling_corners", "missing (1 to 4 ceiling corners, or ceiling_height)");
    if (cc) {
        out->ceiling_line = line_of(*cc);
        if (!get_points(r, *cc, "fit.ceiling_corners", 1, 4, "the ceiling", &out->ceiling)) return false;
    } else {
        double v = 0.0;
        out->ceiling_line = line_of(*chh);
        if (!get_positive(r, *chh, "fit.ceiling_height", &v)) return false;
        if (!(v > out->camera_height))
            return r.fail(line_of(*chh), "fit.ceiling_height",
                          "the ceiling (" + fmt_num(v) + " m) must be above the camera (" +
                              fmt_num(out->camera_height) + " m)");
        out->ceiling_height = v;
    }
    return parse_windows(r, t, out);
}

bool read_fit(TomlCheck& r, const toml::table& root, const std::string& path, FitInput* out) {
    if (!check_keys(r, root, "", {"fit"})) return false;
    const toml::node* fit = root.get("fit");
    if (!fit) return r.fail(1, "fit", "missing table [fit]");
    if (!fit->is_table()) return r.fail(line_of(*fit), "fit", "expected a table [fit]");
    FitInput in;
    in.path = path;
    if (!parse_fit_table(r, *fit->as_table(), path, &in)) return false;
    *out = std::move(in);
    return true;
}

} // namespace

bool parse_fit_points(const std::string& text, const std::string& path, FitInput* out, std::string* error) {
    TomlCheck r(path);
    bool ok = false;
    try {
        ok = read_fit(r, toml::parse(text, path), path, out);
    } catch (const toml::parse_error& e) {
        r.syntax_error(e);
    }
    if (!ok && error) *error = r.first_error();
    return ok;
}

} // namespace pl
