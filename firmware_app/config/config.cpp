// config.cpp: reads panolight.toml with toml++ and checks every key against a fixed schema,
// collecting all problems with their source lines instead of stopping at the first one (the
// messages come from the shared kit, scene/toml_kit.h). The [input.*] tables are read through
// the input backends' key tables (input/backend_keys.h), the same ones `--input` is read through.
#include "config/config.h"
#include "input/backend_keys.h"
#include "scene/toml_kit.h"

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <toml++/toml.h>

namespace pl {
namespace {

using tomlkit::fmt_num;
using tomlkit::TomlCheck;

bool path_exists(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0;
}

std::string dir_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Relative paths in the file are relative to the file's folder, so a config works from anywhere.
std::string resolve(const std::string& base_file, const std::string& p) {
    if (p.empty() || p[0] == '/') return p;
    return dir_of(base_file) + p;
}

void warn_missing_device(TomlCheck& r, const toml::table& t, const std::string& key, const char* name,
                         const std::string& path) {
    if (path.rfind("/dev/", 0) == 0 && !path_exists(path))
        r.warn(t.get(name)->source(), key,
               path + " does not exist now (the run loop reports it when it opens the device)");
}

// A TOML value as the value of a backend key: the TOML type its KeyType wants.
bool toml_key_value(TomlCheck& r, const toml::node& n, const BackendKey& key, const std::string& dotted, KeyValue* out) {
    switch (key.type) {
    case KeyType::integer:
        if (!n.is_integer()) return r.type_error(n, dotted, "an integer");
        out->number = n.as_integer()->get();
        return true;
    case KeyType::flag:
        if (!n.is_boolean()) return r.type_error(n, dotted, "true or false");
        out->flag = n.as_boolean()->get();
        return true;
    case KeyType::line:
        if (n.is_integer()) {
            out->text = std::to_string(n.as_integer()->get());
            return true;
        }
        if (!n.is_string()) return r.type_error(n, dotted, "a line offset (integer) or line name (string)");
        out->text = n.as_string()->get();
        return true;
    default: return tomlkit::get_string(r, n, dotted, &out->text);
    }
}

// The value as the file wrote it, for "..., got X": 3, 0x11170, "strong".
std::string toml_shown(const toml::node& n, const BackendKey& key, const KeyValue& v) {
    if (key.type == KeyType::integer) {
        if (!key.hex) return std::to_string(v.number);
        char buf[32];
        std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(v.number));
        return buf;
    }
    return n.is_integer() ? v.text : "\"" + v.text + "\"";
}

// One [input.BACKEND] table through the backend's key table: the keys, checks, defaults and
// required keys of the spec string. File keys are relative to the config file and must exist.
bool read_backend(TomlCheck& r, const toml::table& t, const BackendTable& table, InputChoice* out) {
    const std::string prefix = std::string("input.") + table.backend + ".";
    const int errors_before = r.error_count();
    *out = table.defaults();
    for (auto&& [k, node] : t) {
        const std::string name(k.str()), dotted = prefix + name;
        const BackendKey* key = find_backend_key(table, name);
        if (!key) {
            r.fail(k.source().begin.line ? k.source().begin.line : tomlkit::line_of(node), dotted,
                   "unknown key (allowed here: " + backend_key_list(table) + ")");
            continue;
        }
        KeyValue v;
        std::string why;
        if (!toml_key_value(r, node, *key, dotted, &v)) continue;
        if (key->type == KeyType::file) v.text = resolve(r.file(), v.text);
        if (!apply_key_value(*key, v, out, &why)) {
            r.fail(node, dotted, why + ", got " + toml_shown(node, *key, v));
        } else if (key->type == KeyType::file && !path_exists(v.text)) {
            r.fail(node, dotted, "no such file: " + v.text);
        } else if (v.text.rfind("/dev/", 0) == 0 && !path_exists(v.text)) {
            r.warn(node.source(), dotted, v.text + " does not exist now (the run loop reports it when it opens the device)");
        }
    }
    if (r.error_count() != errors_before) return false;
    const KeyProblem problem = table.finish(out);
    if (problem.key.empty()) return true;
    const toml::node* n = t.get(problem.key);
    return r.fail(n ? tomlkit::line_of(*n) : tomlkit::line_of(t), prefix + problem.key, problem.reason);
}

// The key that names the device ("input.hid.path"), so that run's "no such device" names it.
std::string device_key(const toml::table& t, const BackendTable& table) {
    const std::string keys = std::string(table.device_keys) + "|";
    for (size_t i = 0, j; (j = keys.find('|', i)) != std::string::npos; i = j + 1)
        if (t.get(keys.substr(i, j - i))) return std::string("input.") + table.backend + "." + keys.substr(i, j - i);
    return "";
}

void read_input(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* in = r.table(root, "", "input");
    if (!in) return;
    const std::string p = "input.";
    r.check_keys(*in, p, {"backend", "spec", "long_press_ms", "reopen_interval_ms", "gpio", "hid", "evdev", "mock"});
    std::string backend = "auto";
    const bool has_backend = r.choice(*in, p, "backend", {"auto", "keyboard", "mock", "gpio", "hid", "evdev"}, &backend);
    int64_t v = 0;
    if (r.integer(*in, p, "long_press_ms", &v, 100, 10000)) c->input.long_press_ms = static_cast<int>(v);
    if (r.integer(*in, p, "reopen_interval_ms", &v, 1, 1000)) c->input.reopen_interval_ms = static_cast<int>(v);

    std::string spec;
    const bool has_spec = r.string(*in, p, "spec", &spec);
    if (has_spec) {
        // The whole spec is read here, through the same key tables as --input (devices are
        // opened by the run loop).
        static const char* prefixes[] = {"gpio:", "hid:", "evdev:", "mock:"};
        bool ok = spec == "auto" || spec == "keyboard";
        for (const char* pre : prefixes) ok = ok || (spec.rfind(pre, 0) == 0 && spec.size() > std::string(pre).size());
        InputChoice choice;
        std::string why;
        if (!ok) {
            r.error(in->get("spec")->source(), p + "spec",
                    "must be auto, keyboard, gpio:..., hid:..., evdev:... or mock:FILE, got \"" + spec + "\"");
        } else if (!parse_input_choice(spec, &choice, &why)) {
            r.error(in->get("spec")->source(), p + "spec", why);
        } else {
            c->input.choice = choice;
            c->input.choice_key = p + "spec";
            const size_t dev = spec.find("/dev/");
            if (dev != std::string::npos)
                warn_missing_device(r, *in, p + "spec", "spec", spec.substr(dev, spec.find(',', dev) - dev));
        }
        if (has_backend && backend != "auto")
            r.error(in->get("backend")->source(), p + "backend",
                    "give either input.spec or input.backend with its table, not both");
    }

    // The structured tables, read through the backends' key tables (input/backend_keys.h), the
    // same ones the --input spec string is read through. Each is checked when present, and used
    // when input.backend names it.
    const toml::table* gpio = r.table(*in, p, "gpio");
    const toml::table* hid = r.table(*in, p, "hid");
    const toml::table* evdev = r.table(*in, p, "evdev");
    const toml::table* mock = r.table(*in, p, "mock");
    for (const BackendTable& table : backend_tables()) {
        const toml::table* t = (*in)[table.backend].as_table(); // a non-table was reported above
        InputChoice choice;
        if (!t || !read_backend(r, *t, table, &choice) || backend != table.backend) continue;
        c->input.choice = choice;
        c->input.choice_key = device_key(*t, table);
    }
    struct Named { const char* name; const toml::table* t; };
    for (Named n : {Named{"gpio", gpio}, Named{"hid", hid}, Named{"evdev", evdev}, Named{"mock", mock}}) {
        if (backend == n.name && !n.t && in->get(n.name) == nullptr)
            r.error(in->get("backend")->source(), p + "backend",
                    std::string("\"") + n.name + "\" needs an [input." + n.name + "] table");
        if (n.t && backend != n.name && !has_spec)
            r.warn(n.t->source(), p + n.name,
                   std::string("ignored: input.backend is \"") + backend + "\", not \"" + n.name + "\"");
    }
    if (!has_spec && (backend == "auto" || backend == "keyboard")) {
        c->input.choice = bare_input_choice(backend);
        c->input.choice_key = has_backend ? p + "backend" : "";
    }
}

void read_display(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* d = r.table(root, "", "display");
    if (!d) return;
    const std::string p = "display.";
    r.check_keys(*d, p, {"backend", "width", "height", "fullscreen", "drm_device", "drm_connector", "drm_mode"});
    r.choice(*d, p, "backend", {"auto", "kms", "x11", "headless"}, &c->display.backend);
    int64_t w = c->display.width, h = c->display.height;
    if (r.integer(*d, p, "width", &w, 16, 16384)) c->display.width = static_cast<int>(w);
    if (r.integer(*d, p, "height", &h, 16, 16384)) c->display.height = static_cast<int>(h);
    r.boolean(*d, p, "fullscreen", &c->display.fullscreen);
    if (r.string(*d, p, "drm_device", &c->display.drm_device) && !c->display.drm_device.empty()) {
        if (c->display.drm_device[0] != '/')
            r.error(d->get("drm_device")->source(), p + "drm_device", "must be an absolute path such as /dev/dri/by-path/...");
        else
            warn_missing_device(r, *d, p + "drm_device", "drm_device", c->display.drm_device);
    }
    r.string(*d, p, "drm_connector", &c->display.drm_connector);
    if (r.string(*d, p, "drm_mode", &c->display.drm_mode) && !c->display.drm_mode.empty()) {
        unsigned mw = 0, mh = 0, hz = 0;
        char tail = 0;
        const std::string& m = c->display.drm_mode;
        const bool ok = std::sscanf(m.c_str(), "%ux%u%c", &mw, &mh, &tail) == 2 ||
                        (std::sscanf(m.c_str(), "%ux%u@%u%c", &mw, &mh, &hz, &tail) == 3 && hz > 0);
        if (!ok || mw == 0 || mh == 0)
            r.error(d->get("drm_mode")->source(), p + "drm_mode", "must look like \"1920x1080\" or \"1920x1080@60\", got \"" + m + "\"");
    }
}

// "HH:MM" / "HH:MM:SS" strings or a TOML local time, to minutes after midnight.
bool read_clock(TomlCheck& r, const toml::table& t, const std::string& key, const char* name, double* out) {
    const toml::node* n = t.get(name);
    if (!n) return false;
    int hh = -1, mm = -1;
    double ss = 0.0;
    if (n->is_time()) {
        const toml::time tm = n->as_time()->get();
        hh = tm.hour; mm = tm.minute; ss = tm.second + tm.nanosecond * 1e-9;
    } else if (n->is_string()) {
        const std::string s = n->as_string()->get();
        int sec = 0;
        char tail = 0;
        const int got = std::sscanf(s.c_str(), "%d:%d:%d%c", &hh, &mm, &sec, &tail);
        if (got == 2 || got == 3) ss = sec;
        else hh = -1;
    } else {
        r.error(n->source(), key, std::string("must be a time \"HH:MM\", not ") + tomlkit::type_name(*n));
        return false;
    }
    if (hh < 0 || hh > 23 || mm < 0 || mm > 59 || ss < 0.0 || ss >= 60.0) {
        r.error(n->source(), key, "must be a time of day \"HH:MM\" (00:00 to 23:59)");
        return false;
    }
    *out = hh * 60.0 + mm + ss / 60.0;
    return true;
}

bool real_date(int y, int m, int d) {
    static const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (y < 1901 || y > 2099 || m < 1 || m > 12 || d < 1) return false;
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return d <= (m == 2 && leap ? 29 : days[m - 1]);
}

void read_location(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* l = r.table(root, "", "location");
    if (!l) return;
    const std::string p = "location.";
    ControlSettings& s = c->control;
    r.check_keys(*l, p, {"latitude", "longitude", "utc_offset_hours", "date", "start_time",
                         "north_azimuth_deg", "refraction"});
    r.number(*l, p, "latitude", &s.latitude_deg, -90.0, 90.0);
    r.number(*l, p, "longitude", &s.longitude_deg, -180.0, 180.0);
    r.number(*l, p, "utc_offset_hours", &s.utc_offset_hours, -14.0, 14.0);
    r.number(*l, p, "north_azimuth_deg", &s.north_azimuth_deg, -360.0, 360.0);
    r.boolean(*l, p, "refraction", &s.refraction);
    read_clock(r, *l, p + "start_time", "start_time", &s.start_clock_min);
    if (const toml::node* n = l->get("date")) {
        int y = 0, m = 0, d = 0;
        bool ok = false;
        if (n->is_date()) {
            const toml::date dt = n->as_date()->get();
            y = dt.year; m = dt.month; d = dt.day;
            ok = true;
        } else if (n->is_string()) {
            const std::string v = n->as_string()->get();
            char tail = 0;
            if (v == "today") {
                // The booth's local date now, at load time.
                const std::time_t now = std::time(nullptr) + static_cast<std::time_t>(s.utc_offset_hours * 3600.0);
                std::tm tm{};
                gmtime_r(&now, &tm);
                y = tm.tm_year + 1900; m = tm.tm_mon + 1; d = tm.tm_mday;
                ok = true;
                c->date_is_today = true;
            } else {
                ok = std::sscanf(v.c_str(), "%d-%d-%d%c", &y, &m, &d, &tail) == 3;
            }
        } else {
            r.error(n->source(), p + "date", std::string("must be a date (2026-06-21 or \"today\"), not ") + tomlkit::type_name(*n));
            return;
        }
        if (!ok || !real_date(y, m, d)) {
            r.error(n->source(), p + "date", "must be a real date YYYY-MM-DD in 1901..2099, or \"today\"");
        } else {
            s.year = y; s.month = m; s.day = d;
        }
    }
}

void read_knob(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* k = r.table(root, "", "knob");
    if (!k) return;
    const std::string p = "knob.";
    ControlSettings& s = c->control;
    r.check_keys(*k, p, {"mode", "degrees_per_detent", "minutes_per_detent", "long_press_cycles",
                         "ease_time_s", "azimuth_wrap", "azimuth_min_deg", "azimuth_max_deg",
                         "elevation_min_deg", "elevation_max_deg"});
    std::string mode;
    if (r.choice(*k, p, "mode", {"azimuth", "elevation", "time_of_day"}, &mode))
        parse_knob_axis(mode.c_str(), &s.start_axis);
    if (r.number(*k, p, "degrees_per_detent", &s.degrees_per_detent, -90.0, 90.0) && s.degrees_per_detent == 0.0)
        r.error(k->get("degrees_per_detent")->source(), p + "degrees_per_detent", "must not be 0 (negative reverses)");
    if (r.number(*k, p, "minutes_per_detent", &s.minutes_per_detent, -720.0, 720.0) && s.minutes_per_detent == 0.0)
        r.error(k->get("minutes_per_detent")->source(), p + "minutes_per_detent", "must not be 0 (negative reverses)");
    r.boolean(*k, p, "long_press_cycles", &s.long_press_cycles);
    if (r.number(*k, p, "ease_time_s", &s.ease_time_s, 0.0, 5.0) && s.ease_time_s <= 0.0)
        r.error(k->get("ease_time_s")->source(), p + "ease_time_s", "must be > 0");
    const bool wrap = r.boolean(*k, p, "azimuth_wrap", &s.azimuth_wrap);
    const bool amin = r.number(*k, p, "azimuth_min_deg", &s.azimuth_min_deg, -180.0, 180.0);
    const bool amax = r.number(*k, p, "azimuth_max_deg", &s.azimuth_max_deg, -180.0, 180.0);
    // Named limits win over the scene's range; without azimuth_wrap they mean a clamped range.
    s.azimuth_range_given = wrap || amin || amax;
    if (!wrap && (amin || amax)) s.azimuth_wrap = false;
    if ((amin || amax) && s.azimuth_min_deg >= s.azimuth_max_deg)
        r.error(k->get(amax ? "azimuth_max_deg" : "azimuth_min_deg")->source(),
                p + (amax ? "azimuth_max_deg" : "azimuth_min_deg"),
                "azimuth_min_deg (" + fmt_num(s.azimuth_min_deg) + ") must be below azimuth_max_deg (" + fmt_num(s.azimuth_max_deg) + ")");
    if ((amin || amax) && s.azimuth_wrap)
        r.warn(k->get(amax ? "azimuth_max_deg" : "azimuth_min_deg")->source(),
               p + (amax ? "azimuth_max_deg" : "azimuth_min_deg"), "ignored while knob.azimuth_wrap = true");
    const bool emin = r.number(*k, p, "elevation_min_deg", &s.elevation_min_deg, -90.0, 90.0);
    const bool emax = r.number(*k, p, "elevation_max_deg", &s.elevation_max_deg, -90.0, 90.0);
    s.elevation_range_given = emin || emax;
    if ((emin || emax) && s.elevation_min_deg >= s.elevation_max_deg)
        r.error(k->get(emax ? "elevation_max_deg" : "elevation_min_deg")->source(),
                p + (emax ? "elevation_max_deg" : "elevation_min_deg"),
                "elevation_min_deg (" + fmt_num(s.elevation_min_deg) + ") must be below elevation_max_deg (" + fmt_num(s.elevation_max_deg) + ")");
}

void read_demo(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* d = r.table(root, "", "demo");
    if (!d) return;
    const std::string p = "demo.";
    ControlSettings& s = c->control;
    r.check_keys(*d, p, {"idle_timeout_s", "day_length_s", "night_speedup", "pan_deg_per_s", "blend_s", "start", "sun"});
    std::string sun;
    if (r.choice(*d, p, "sun", {"auto", "real", "showcase"}, &sun)) parse_demo_sun(sun, &s.demo_sun);
    r.number(*d, p, "idle_timeout_s", &s.idle_timeout_s, 0.0, 1e6);
    if (r.number(*d, p, "day_length_s", &s.demo_day_length_s, 0.0, 1e6) && s.demo_day_length_s <= 0.0)
        r.error(d->get("day_length_s")->source(), p + "day_length_s", "must be > 0");
    r.number(*d, p, "night_speedup", &s.demo_night_speedup, 1.0, 100.0);
    r.number(*d, p, "pan_deg_per_s", &s.demo_pan_deg_per_s, -90.0, 90.0);
    r.number(*d, p, "blend_s", &s.demo_blend_s, 0.0, 60.0);
    r.boolean(*d, p, "start", &s.start_in_demo);
}

// [view]: the camera (control/view_follow.h, docs/control.md "The view follows the light").
void read_view(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* v = r.table(root, "", "view");
    if (!v) return;
    const std::string p = "view.";
    ViewSettings& s = c->control.view;
    r.check_keys(*v, p, {"follow", "ease_time_s", "max_speed_deg_per_s", "max_pitch_deg"});
    std::string follow;
    if (r.choice(*v, p, "follow", {"patch", "pan", "fixed"}, &follow)) parse_view_follow(follow, &s.follow);
    if (r.number(*v, p, "ease_time_s", &s.ease_time_s, 0.0, 30.0) && s.ease_time_s <= 0.0)
        r.error(v->get("ease_time_s")->source(), p + "ease_time_s", "must be > 0");
    if (r.number(*v, p, "max_speed_deg_per_s", &s.max_speed_deg_s, 0.0, 720.0) && s.max_speed_deg_s <= 0.0)
        r.error(v->get("max_speed_deg_per_s")->source(), p + "max_speed_deg_per_s", "must be > 0");
    r.number(*v, p, "max_pitch_deg", &s.max_pitch_deg, 0.0, 89.0);
}

void read_log(TomlCheck& r, const toml::table& root, Config* c) {
    const toml::table* l = r.table(root, "", "log");
    if (!l) return;
    const std::string p = "log.";
    r.check_keys(*l, p, {"level", "trace"});
    r.choice(*l, p, "level", {"debug", "info", "warn", "error"}, &c->log.level);
    if (r.string(*l, p, "trace", &c->log.trace)) c->log.trace = resolve(r.file(), c->log.trace);
}

} // namespace

bool parse_config(const std::string& text, const std::string& path, Config* out,
                  std::vector<std::string>* errors, std::vector<std::string>* warnings) {
    TomlCheck r(path);
    Config c;
    c.path = path;
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        r.syntax_error(e);
        r.flush(errors, warnings);
        return false;
    }
    r.check_keys(root, "", {"scene", "display", "input", "knob", "demo", "location", "view", "log"});
    if (r.string(root, "", "scene", &c.scene) && !c.scene.empty()) {
        c.scene = resolve(path, c.scene);
        if (!path_exists(c.scene)) r.error(root.get("scene")->source(), "scene", "no such file: " + c.scene);
    }
    read_display(r, root, &c);
    read_input(r, root, &c);
    read_location(r, root, &c); // before [knob]: nothing there depends on it, but keep file order-free
    read_knob(r, root, &c);
    read_demo(r, root, &c);
    read_view(r, root, &c);
    read_log(r, root, &c);
    if (r.error_count() > 0) {
        r.flush(errors, warnings);
        return false;
    }
    // What each key allowed on its own must also hold together (the controller's own check).
    std::string why;
    if (!validate_control_settings(c.control, &why)) {
        r.error(root.source(), "knob", why);
        r.flush(errors, warnings);
        return false;
    }
    r.flush(errors, warnings);
    if (out) *out = c;
    return true;
}

std::string toml_key_where(const std::string& file, const std::string& dotted_key) {
    const std::string unknown_line = file + ": key '" + dotted_key + "'";
    std::ifstream in(file, std::ios::binary);
    if (!in) return unknown_line;
    std::ostringstream text;
    text << in.rdbuf();
    try {
        const toml::table root = toml::parse(text.str(), file);
        const toml::node* n = root.at_path(dotted_key).node();
        if (!n || n->source().begin.line == 0) return unknown_line;
        return file + ":" + std::to_string(n->source().begin.line) + ": key '" + dotted_key + "'";
    } catch (const toml::parse_error&) {
        return unknown_line; // the file changed since it was loaded; the key is still named
    }
}

std::string error_at_key(const std::string& file, const std::string& dotted_key, const std::string& value,
                         const std::string& error) {
    if (file.empty() || value.empty() || error.rfind(value + ": ", 0) != 0) return error;
    return toml_key_where(file, dotted_key) + ": " + error;
}

bool load_config(const std::string& path, Config* out, std::vector<std::string>* errors,
                 std::vector<std::string>* warnings) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (errors) errors->push_back(path + ": cannot open the config file");
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        if (errors) errors->push_back(path + ": cannot read the config file");
        return false;
    }
    return parse_config(text.str(), path, out, errors, warnings);
}

} // namespace pl
