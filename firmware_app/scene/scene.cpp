// scene.cpp: loads and validates a scene TOML file (docs/scene-format.md) into a Scene.
// Every rejection is one line "FILE:LINE: key 'a.b': reason" so a user can fix the file
// without reading code; nothing here throws past load_scene/parse_scene.
#include "scene/scene.h"
#include "base/log.h" // one_line
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <toml++/toml.h>
#include "scene/room_box.h"
#include "scene/toml_kit.h"
#include "base/units.h"

namespace pl {

const char* face_name(Face face) {
    switch (face) {
    case Face::x_min: return "x_min";
    case Face::x_max: return "x_max";
    case Face::y_min: return "y_min";
    case Face::y_max: return "y_max";
    case Face::z_min: return "z_min";
    case Face::z_max: return "z_max";
    }
    return "?";
}


namespace {

using namespace tomlkit;

const toml::table* get_table(TomlCheck& r, const toml::table& root, const std::string& key, bool required,
                             bool* ok) {
    const toml::node* n = root.get(key);
    *ok = true;
    if (!n) {
        if (required) *ok = r.fail(1, key, "missing table [" + key + "]");
        return nullptr;
    }
    const toml::table* t = n->as_table();
    if (!t) *ok = r.fail(line_of(*n), key, "expected a table [" + key + "]");
    return t;
}

bool parse_panorama(TomlCheck& r, const toml::table& t, const std::string& scene_path, bool check_image,
                    Panorama* out) {
    if (!check_keys(r, t, "panorama.", {"image", "projection", "top", "bottom", "yaw_deg"})) return false;
    if (const toml::node* yaw = t.get("yaw_deg")) {
        double deg = 0.0;
        if (!get_number(r, *yaw, "panorama.yaw_deg", &deg)) return false;
        if (deg < -360.0 || deg > 360.0)
            return r.fail(line_of(*yaw), "panorama.yaw_deg", "must be within [-360, 360] degrees (got " + fmt_num(deg) + ")");
        out->frame.yaw_deg = deg;
    }
    const unsigned tline = line_of(t);
    const toml::node* image = t.get("image");
    if (!image) return r.fail(tline, "panorama.image", "missing (the panorama image file, relative to the scene file)");
    std::string name;
    if (!get_string(r, *image, "panorama.image", &name)) return false;
    if (name.empty()) return r.fail(line_of(*image), "panorama.image", "must not be empty");
    std::filesystem::path p(name);
    if (p.is_relative()) p = std::filesystem::path(scene_path).parent_path() / p;
    p = p.lexically_normal();
    if (check_image) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(p, ec))
            return r.fail(line_of(*image), "panorama.image", "image file '" + p.string() + "' not found");
    }
    out->image = p.string();

    const toml::node* proj = t.get("projection");
    if (!proj) return r.fail(tline, "panorama.projection", "missing (\"cylindrical\" or \"equirectangular\")");
    std::string pname;
    if (!get_string(r, *proj, "panorama.projection", &pname)) return false;
    if (pname == "cylindrical")
        out->frame.projection = Projection::cylindrical;
    else if (pname == "equirectangular")
        out->frame.projection = Projection::equirectangular;
    else
        return r.fail(line_of(*proj), "panorama.projection",
                      "unknown projection '" + pname + "' (expected \"cylindrical\" or \"equirectangular\")");

    const toml::node* top = t.get("top");
    const toml::node* bottom = t.get("bottom");
    if (out->frame.projection == Projection::equirectangular) {
        // Rows of an equirectangular image always span +90..-90 deg; a top/bottom would be ignored,
        // which hides a mistake (a cylindrical image declared equirectangular), so reject it.
        if (top) return r.fail(line_of(*top), "panorama.top", "not allowed for an equirectangular panorama (it always spans +90..-90 deg)");
        if (bottom) return r.fail(line_of(*bottom), "panorama.bottom", "not allowed for an equirectangular panorama (it always spans +90..-90 deg)");
        return true;
    }
    if (!top) return r.fail(tline, "panorama.top", "missing (cylindrical: y/sqrt(x^2+z^2) at the image's top edge)");
    if (!bottom) return r.fail(tline, "panorama.bottom", "missing (cylindrical: y/sqrt(x^2+z^2) at the image's bottom edge)");
    if (!get_number(r, *top, "panorama.top", &out->frame.top)) return false;
    if (!get_number(r, *bottom, "panorama.bottom", &out->frame.bottom)) return false;
    if (!(out->frame.top > out->frame.bottom))
        return r.fail(line_of(*top), "panorama.top",
                      "must be greater than panorama.bottom (" + fmt_num(out->frame.top) + " <= " +
                          fmt_num(out->frame.bottom) + ")");
    return true;
}

bool parse_room(TomlCheck& r, const toml::table& t, Room* out) {
    if (!check_keys(r, t, "room.", {"min", "max"})) return false;
    const toml::node* mn = t.get("min");
    const toml::node* mx = t.get("max");
    if (!mn) return r.fail(line_of(t), "room.min", "missing (the box's lowest corner [x, y, z], metres)");
    if (!mx) return r.fail(line_of(t), "room.max", "missing (the box's highest corner [x, y, z], metres)");
    if (!get_vec3(r, *mn, "room.min", &out->min) || !get_vec3(r, *mx, "room.max", &out->max)) return false;
    static const char* axis[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        if (!(out->min[a] < out->max[a]))
            return r.fail(line_of(*mn), "room.min",
                          std::string("min.") + axis[a] + " must be less than max." + axis[a] + " (" +
                              fmt_num(out->min[a]) + " >= " + fmt_num(out->max[a]) + ")");
    }
    for (int a = 0; a < 3; ++a) {
        if (!(out->min[a] < 0.0))
            return r.fail(line_of(*mn), "room.min",
                          std::string("the eye (the origin) must be strictly inside the room: min.") + axis[a] +
                              " = " + fmt_num(out->min[a]) + " is not < 0");
        if (!(out->max[a] > 0.0))
            return r.fail(line_of(*mx), "room.max",
                          std::string("the eye (the origin) must be strictly inside the room: max.") + axis[a] +
                              " = " + fmt_num(out->max[a]) + " is not > 0");
    }
    return true;
}

bool parse_window(TomlCheck& r, const toml::table& t, const std::string& key, const Room& room, Window* out) {
    if (!check_keys(r, t, key + ".", {"corners"})) return false;
    const std::string ckey = key + ".corners";
    const toml::node* cn = t.get("corners");
    if (!cn) return r.fail(line_of(t), ckey, "missing (the window's corners [[x, y, z], ...] in order)");
    const toml::array* arr = cn->as_array();
    if (!arr) return r.fail(line_of(*cn), ckey, "expected an array of corners [[x, y, z], ...]");
    const unsigned line = line_of(*cn);
    if (arr->size() < 3)
        return r.fail(line, ckey, "a window needs at least 3 corners (got " + std::to_string(arr->size()) + ")");
    out->corners.clear();
    for (size_t i = 0; i < arr->size(); ++i) {
        glm::dvec3 c;
        if (!get_vec3(r, (*arr)[i], ckey + "[" + std::to_string(i) + "]", &c)) return false;
        out->corners.push_back(c);
    }
    const std::vector<glm::dvec3>& c = out->corners;
    const size_t n = c.size();
    const double scale = std::max({1.0, glm::length(room.max - room.min)});
    const double tol = 1e-6 * scale;

    // Which faces hold every corner?
    int found = -1, count = 0;
    for (Face f : all_faces) {
        bool all = true;
        for (const glm::dvec3& p : c) all = all && std::fabs(p[face_axis(f)] - face_value(room, f)) <= tol;
        if (all) {
            found = static_cast<int>(f);
            ++count;
        }
    }
    if (count == 0) {
        // Tell "not planar" from "planar but not on a face" (Newell's normal, then distances).
        glm::dvec3 nrm(0.0), centre(0.0);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 &a = c[i], &b = c[(i + 1) % n];
            nrm += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
            centre += a;
        }
        centre /= static_cast<double>(n);
        const double len = glm::length(nrm);
        if (len > 0.0) {
            nrm /= len;
            for (size_t i = 0; i < n; ++i) {
                const double d = glm::dot(c[i] - centre, nrm);
                if (std::fabs(d) > tol)
                    return r.fail(line, ckey, "the corners are not planar (corner " + std::to_string(i) + " " +
                                                  fmt_vec(c[i]) + " is " + fmt_num(std::fabs(d)) +
                                                  " m off their plane)");
            }
        }
        return r.fail(line, ckey,
                      "the corners do not lie on one face of the room box (all corners must share x, y or z "
                      "with room.min or room.max)");
    }
    if (count > 1) return r.fail(line, ckey, "the corners are collinear (they lie on an edge of the room)");
    const Face face = static_cast<Face>(found);
    out->face = face;
    const int ua = face_u_axis(face), va = face_v_axis(face);
    for (size_t i = 0; i < n; ++i) {
        out->corners[i][face_axis(face)] = face_value(room, face); // exactly on the face
        for (int a : {ua, va}) {
            if (c[i][a] < room.min[a] - tol || c[i][a] > room.max[a] + tol)
                return r.fail(line, ckey, "corner " + std::to_string(i) + " " + fmt_vec(c[i]) +
                                              " lies outside face " + face_name(face) + " of the room");
        }
    }
    // Convex: every turn in the face's 2D frame has the same sign, and the turns add up to one
    // full revolution (a star polygon turns twice).
    double sign = 0.0, turning = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 &p0 = c[i], &p1 = c[(i + 1) % n], &p2 = c[(i + 2) % n];
        const glm::dvec2 e0(p1[ua] - p0[ua], p1[va] - p0[va]);
        const glm::dvec2 e1(p2[ua] - p1[ua], p2[va] - p1[va]);
        const double l0 = glm::length(e0), l1 = glm::length(e1);
        if (l0 <= tol)
            return r.fail(line, ckey, "corners " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                                          " coincide");
        const double cr = (e0.x * e1.y - e0.y * e1.x) / (l0 * l1);
        if (std::fabs(cr) <= 1e-9) {
            if (glm::dot(e0, e1) < 0.0)
                return r.fail(line, ckey, "not convex: the outline folds back at corner " +
                                              std::to_string((i + 1) % n));
            return r.fail(line, ckey, "corner " + std::to_string((i + 1) % n) +
                                          " is collinear with its neighbours (remove it)");
        }
        if (sign == 0.0) sign = cr > 0.0 ? 1.0 : -1.0;
        if (cr * sign < 0.0)
            return r.fail(line, ckey, "not convex: the outline turns the other way at corner " +
                                          std::to_string((i + 1) % n));
        turning += std::atan2(e0.x * e1.y - e0.y * e1.x, glm::dot(e0, e1));
    }
    if (std::fabs(std::fabs(turning) - 2.0 * kPi) > 1e-6)
        return r.fail(line, ckey, "not convex: the outline crosses itself");
    return true;
}

bool parse_light(TomlCheck& r, const toml::table& t, Light* out) {
    if (!check_keys(r, t, "light.", {"type", "azimuth_deg", "elevation_deg", "position"})) return false;
    const toml::node* type = t.get("type");
    if (!type) return r.fail(line_of(t), "light.type", "missing (\"sun\" or \"point\")");
    std::string name;
    if (!get_string(r, *type, "light.type", &name)) return false;
    const toml::node* az = t.get("azimuth_deg");
    const toml::node* el = t.get("elevation_deg");
    const toml::node* pos = t.get("position");
    if (name == "sun") {
        out->type = LightType::sun;
        if (pos) return r.fail(line_of(*pos), "light.position", "not allowed for a sun (it has azimuth_deg and elevation_deg)");
        if (!az) return r.fail(line_of(t), "light.azimuth_deg", "missing (where the sun is, degrees, same azimuth as the panorama)");
        if (!el) return r.fail(line_of(t), "light.elevation_deg", "missing (the sun's elevation, degrees)");
        if (!get_number(r, *az, "light.azimuth_deg", &out->azimuth_deg)) return false;
        if (!get_number(r, *el, "light.elevation_deg", &out->elevation_deg)) return false;
        if (out->elevation_deg < -90.0 || out->elevation_deg > 90.0)
            return r.fail(line_of(*el), "light.elevation_deg",
                          "must be within [-90, 90] (got " + fmt_num(out->elevation_deg) + ")");
        return true;
    }
    if (name == "point") {
        out->type = LightType::point;
        if (az) return r.fail(line_of(*az), "light.azimuth_deg", "not allowed for a point light (it has a position)");
        if (el) return r.fail(line_of(*el), "light.elevation_deg", "not allowed for a point light (it has a position)");
        if (!pos) return r.fail(line_of(t), "light.position", "missing (the light's position [x, y, z], metres)");
        return get_vec3(r, *pos, "light.position", &out->position);
    }
    return r.fail(line_of(*type), "light.type", "unknown light type '" + name + "' (expected \"sun\" or \"point\")");
}

// The scene's tables, in file order; stops at the first problem (recorded in r).
bool read_scene(TomlCheck& r, const toml::table& root, const std::string& path, bool check_image, Scene* out) {
    Scene scene;
    scene.path = path;
    if (!check_keys(r, root, "", {"panorama", "room", "window", "light"})) return false;
    bool ok;
    const toml::table* pano = get_table(r, root, "panorama", true, &ok);
    if (!ok || !parse_panorama(r, *pano, path, check_image, &scene.panorama)) return false;
    const toml::table* room = get_table(r, root, "room", true, &ok);
    if (!ok || !parse_room(r, *room, &scene.room)) return false;

    const toml::node* wn = root.get("window");
    if (!wn) return r.fail(1, "window", "missing: a scene needs at least one [[window]]");
    const toml::array* warr = wn->as_array();
    if (!warr || !warr->is_array_of_tables())
        return r.fail(line_of(*wn), "window", "expected an array of tables [[window]] (write [[window]], not [window])");
    if (warr->empty()) return r.fail(line_of(*wn), "window", "a scene needs at least one [[window]]");
    for (size_t i = 0; i < warr->size(); ++i) {
        Window w;
        if (!parse_window(r, *(*warr)[i].as_table(), "window[" + std::to_string(i) + "]", scene.room, &w))
            return false;
        scene.windows.push_back(std::move(w));
    }
    const toml::table* light = get_table(r, root, "light", false, &ok);
    if (!ok) return false;
    if (light && !parse_light(r, *light, &scene.light)) return false;
    *out = std::move(scene);
    return true;
}

} // namespace

bool parse_scene(const std::string& text, const std::string& path, Scene* out, std::string* error,
                 bool check_image) {
    TomlCheck r(path);
    bool ok = false;
    try {
        const toml::table root = toml::parse(text, path);
        ok = read_scene(r, root, path, check_image, out);
    } catch (const toml::parse_error& e) {
        r.syntax_error(e);
    }
    if (!ok && error) *error = r.first_error();
    return ok;
}

bool load_scene(const std::string& path, Scene* out, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error) *error = path + ": cannot open scene file";
        return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) {
        if (error) *error = path + ": cannot read scene file";
        return false;
    }
    return parse_scene(ss.str(), path, out, error, true);
}

} // namespace pl
