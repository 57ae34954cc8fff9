// config.cpp: reads panolight.toml with toml++ and checks every key against a fixed schema,
// collecting all problems with their source lines instead of stopping at the first one.
#include "config/config.h"
#include "base/log.h" // one_line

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

std::string fmt_num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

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

// Reads one file's tables; every problem goes to `errors` as "FILE:LINE: key 'a.b': reason".
class Reader {
public:
    Reader(std::string file, std::vector<std::string>* errors, std::vector<std::string>* warnings)
        : file_(std::move(file)), errors_(errors), warnings_(warnings) {}

    int error_count() const { return count_; }

    void error(const toml::source_region& where, const std::string& key, const std::string& why) {
        ++count_;
        errors_found_.push_back({where.begin.line, line(where) + "key '" + key + "': " + why});
    }
    void warn(const toml::source_region& where, const std::string& key, const std::string& why) {
        // No "warning:" word here: whoever prints it adds the level (PL_WARN).
        warnings_found_.push_back({where.begin.line, line(where) + "key '" + key + "': " + why});
    }
    void parse_error(const toml::source_region& where, const std::string& why) {
        ++count_;
        errors_found_.push_back({where.begin.line, line(where) + "syntax: " + why});
    }
    // Hands the messages over in line order (they are found table by table).
    void flush() {
        auto put = [](std::vector<Found>& found, std::vector<std::string>* to) {
            std::stable_sort(found.begin(), found.end(),
                             [](const Found& a, const Found& b) { return a.line < b.line; });
            // One line each, whatever the file held: a multi-line TOML string quoted in a
            // message must not split it (found by fuzz_config).
            if (to) for (Found& f : found) to->push_back(one_line(f.text));
            found.clear();
        };
        put(errors_found_, errors_);
        put(warnings_found_, warnings_);
    }

    // Reports every key of `t` that the schema does not know.
    void check_keys(const toml::table& t, const std::string& prefix,
                    std::initializer_list<const char*> known) {
        for (auto&& [k, v] : t) {
            bool ok = false;
            for (const char* name : known) ok = ok || k.str() == name;
            if (!ok) error(k.source(), prefix + std::string(k.str()), "unknown key");
        }
    }

    // A sub-table, or null when absent (a non-table there is an error).
    const toml::table* table(const toml::table& t, const std::string& prefix, const char* name) {
        const toml::node* n = t.get(name);
        if (!n) return nullptr;
        if (!n->is_table()) {
            error(n->source(), prefix + name, std::string("must be a table, not ") + type_name(*n));
            return nullptr;
        }
        return n->as_table();
    }

    // A real number (integers are accepted), finite, in [lo, hi]. False when absent or bad.
    bool number(const toml::table& t, const std::string& prefix, const char* name, double* out,
                double lo, double hi) {
        const toml::node* n = t.get(name);
        if (!n) return false;
        double v = 0.0;
        if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
        else if (n->is_floating_point()) v = n->as_floating_point()->get();
        else return type_error(*n, prefix + name, "a number");
        if (!std::isfinite(v)) {
            error(n->source(), prefix + name, "must be a finite number, not " + fmt_num(v));
            return false;
        }
        if (v < lo || v > hi) {
            error(n->source(), prefix + name,
                  "must be in [" + fmt_num(lo) + ", " + fmt_num(hi) + "], got " + fmt_num(v));
            return false;
        }
        *out = v;
        return true;
    }

    bool integer(const toml::table& t, const std::string& prefix, const char* name, int64_t* out,
                 int64_t lo, int64_t hi) {
        const toml::node* n = t.get(name);
        if (!n) return false;
        if (!n->is_integer()) return type_error(*n, prefix + name, "an integer");
        const int64_t v = n->as_integer()->get();
        if (v < lo || v > hi) {
            error(n->source(), prefix + name,
                  "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                      std::to_string(v));
            return false;
        }
        *out = v;
        return true;
    }

    bool boolean(const toml::table& t, const std::string& prefix, const char* name, bool* out) {
        const toml::node* n = t.get(name);
        if (!n) return false;
        if (!n->is_boolean()) return type_error(*n, prefix + name, "true or false");
        *out = n->as_boolean()->get();
        return true;
    }

    bool string(const toml::table& t, const std::string& prefix, const char* name, std::string* out) {
        const toml::node* n = t.get(name);
        if (!n) return false;
        if (!n->is_string()) return type_error(*n, prefix + name, "a string");
        *out = n->as_string()->get();
        return true;
    }

    bool choice(const toml::table& t, const std::string& prefix, const char* name,
                std::initializer_list<const char*> choices, std::string* out) {
        std::string v;
        if (!string(t, prefix, name, &v)) return false;
        std::string list;
        for (const char* c : choices) {
            if (v == c) {
                *out = v;
                return true;
            }
            list += list.empty() ? "" : ", ";
            list += std::string("\"") + c + "\"";
        }
        error(t.get(name)->source(), prefix + name, "must be one of " + list + ", got \"" + v + "\"");
        return false;
    }

    static const char* type_name(const toml::node& n) {
        switch (n.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a float";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        default: return "nothing";
        }
    }

    const std::string& file() const { return file_; }

private:
    bool type_error(const toml::node& n, const std::string& key, const char* want) {
        error(n.source(), key, std::string("must be ") + want + ", not " + type_name(n));
        return false;
    }
    std::string line(const toml::source_region& where) const {
        return file_ + ":" + std::to_string(where.begin.line) + ": ";
    }

    struct Found {
        toml::source_index line;
        std::string text;
    };
    std::string file_;
    std::vector<std::string>* errors_;
    std::vector<std::string>* warnings_;
    std::vector<Found> errors_found_, warnings_found_;
    int count_ = 0;
};

// "gpiochip0", 17 or "GPIO17": a line is an offset or a name.
bool gpio_line(Reader& r, const toml::table& t, const std::string& prefix, const char* name,
               std::string* out) {
    const toml::node* n = t.get(name);
    if (!n) return false;
    if (n->is_integer()) {
        const int64_t v = n->as_integer()->get();
        if (v < 0 || v > 1023) {
            r.error(n->source(), prefix + name, "line offset must be in [0, 1023], got " + std::to_string(v));
            return false;
        }
        *out = std::to_string(v);
        return true;
    }
    if (n->is_string()) {
        const std::string s = n->as_string()->get();
        if (s.empty() || s.find_first_of(",= ") != std::string::npos) {
            r.error(n->source(), prefix + name, "line name must be non-empty without ',', '=' or spaces");
            return false;
        }
        *out = s;
        return true;
    }
    r.error(n->source(), prefix + name,
            std::string("must be a line offset (integer) or line name (string), not ") + Reader::type_name(*n));
    return false;
}

bool spec_value_ok(const std::string& s) { return !s.empty() && s.find_first_of(",") == std::string::npos; }

void warn_missing_device(Reader& r, const toml::table& t, const std::string& key, const char* name,
                         const std::string& path) {
    if (path.rfind("/dev/", 0) == 0 && !path_exists(path))
        r.warn(t.get(name)->source(), key,
               path + " does not exist now (the run loop reports it when it opens the device)");
}

std::string hex4(int64_t v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(v));
    return buf;
}

void read_input(Reader& r, const toml::table& root, Config* c) {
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
        // Only the form is checked here; the input backend parses the rest when it opens.
        static const char* prefixes[] = {"gpio:", "hid:", "evdev:", "mock:"};
        bool ok = spec == "auto" || spec == "keyboard";
        for (const char* pre : prefixes) ok = ok || (spec.rfind(pre, 0) == 0 && spec.size() > std::string(pre).size());
        if (!ok) {
            r.error(in->get("spec")->source(), p + "spec",
                    "must be auto, keyboard, gpio:..., hid:..., evdev:... or mock:FILE, got \"" + spec + "\"");
        } else {
            c->input.spec = spec;
            c->input.spec_key = p + "spec";
            const size_t dev = spec.find("/dev/");
            if (dev != std::string::npos)
                warn_missing_device(r, *in, p + "spec", "spec", spec.substr(dev, spec.find(',', dev) - dev));
        }
        if (has_backend && backend != "auto")
            r.error(in->get("backend")->source(), p + "backend",
                    "give either input.spec or input.backend with its table, not both");
    }

    // The structured tables. Each one is checked when present, and used when backend names it.
    const toml::table* gpio = r.table(*in, p, "gpio");
    const toml::table* hid = r.table(*in, p, "hid");
    const toml::table* evdev = r.table(*in, p, "evdev");
    const toml::table* mock = r.table(*in, p, "mock");
    if (gpio) {
        const std::string g = "input.gpio.";
        r.check_keys(*gpio, g, {"chip", "a", "b", "sw", "steps", "rest", "debounce_us", "sw_active", "reverse"});
        std::string chip, a, b, sw, rest, sw_active;
        int64_t steps = -1, debounce = -1;
        bool reverse = false;
        if (!gpio->get("chip")) {
            r.error(gpio->source(), g + "chip", "missing (a gpiochip label such as \"pinctrl-bcm2711\", or a /dev path)");
        } else if (r.string(*gpio, g, "chip", &chip)) {
            if (!spec_value_ok(chip)) r.error(gpio->get("chip")->source(), g + "chip", "must be non-empty without ','");
            else warn_missing_device(r, *gpio, g + "chip", "chip", chip);
        }
        const bool has_a = gpio_line(r, *gpio, g, "a", &a);
        const bool has_b = gpio_line(r, *gpio, g, "b", &b);
        if (!gpio->get("a")) r.error(gpio->source(), g + "a", "missing (the encoder's A line)");
        if (!gpio->get("b")) r.error(gpio->source(), g + "b", "missing (the encoder's B line)");
        const bool has_sw = gpio_line(r, *gpio, g, "sw", &sw);
        if (has_a && has_b && a == b) r.error(gpio->get("b")->source(), g + "b", "must differ from a");
        if (has_sw && ((has_a && sw == a) || (has_b && sw == b)))
            r.error(gpio->get("sw")->source(), g + "sw", "must differ from a and b");
        if (r.integer(*gpio, g, "steps", &steps, 1, 4) && steps == 3) {
            r.error(gpio->get("steps")->source(), g + "steps", "must be 4, 2 or 1 (edges per detent)");
            steps = -1;
        }
        const bool has_rest = r.choice(*gpio, g, "rest", {"00", "11"}, &rest);
        r.integer(*gpio, g, "debounce_us", &debounce, 0, 1000000);
        const bool has_active = r.choice(*gpio, g, "sw_active", {"low", "high"}, &sw_active);
        const bool has_reverse = r.boolean(*gpio, g, "reverse", &reverse);
        std::string built = "gpio:chip=" + chip + ",a=" + a + ",b=" + b;
        if (has_sw) built += ",sw=" + sw;
        if (steps > 0) built += ",steps=" + std::to_string(steps);
        if (has_rest) built += ",rest=" + rest;
        if (debounce >= 0) built += ",debounce_us=" + std::to_string(debounce);
        if (has_active) built += ",sw_active=" + sw_active;
        if (has_reverse) built += std::string(",reverse=") + (reverse ? "1" : "0");
        if (backend == "gpio") {
            c->input.spec = built;
            c->input.spec_key = g + "chip";
        }
    }
    if (hid) {
        const std::string h = "input.hid.";
        r.check_keys(*hid, h, {"vid", "pid", "usage", "path", "per_detent"});
        int64_t vid = -1, pid = -1, per_detent = -1;
        std::string usage, path;
        r.integer(*hid, h, "vid", &vid, 0, 0xffff);
        r.integer(*hid, h, "pid", &pid, 0, 0xffff);
        r.choice(*hid, h, "usage", {"radial", "consumer", "shuttle"}, &usage);
        r.integer(*hid, h, "per_detent", &per_detent, 1, 1000000);
        if (r.string(*hid, h, "path", &path)) {
            if (!spec_value_ok(path)) r.error(hid->get("path")->source(), h + "path", "must be non-empty without ','");
            else warn_missing_device(r, *hid, h + "path", "path", path);
        }
        if (!hid->get("vid") && !hid->get("pid") && !hid->get("usage") && !hid->get("path"))
            r.error(hid->source(), h + "vid", "missing: give vid/pid, usage or path");
        std::string built = "hid:";
        std::string sep;
        auto add = [&](const std::string& kv) { built += sep + kv; sep = ","; };
        if (vid >= 0) add("vid=" + hex4(vid));
        if (pid >= 0) add("pid=" + hex4(pid));
        if (!usage.empty()) add("usage=" + usage);
        if (!path.empty()) add("path=" + path);
        if (per_detent > 0) add("per_detent=" + std::to_string(per_detent));
        if (backend == "hid") {
            c->input.spec = built;
            // The key that names the device: the path when given, else the first id given.
            c->input.spec_key = h + (hid->get("path") ? "path" : hid->get("vid") ? "vid" : hid->get("pid") ? "pid" : "usage");
        }
    }
    if (evdev) {
        const std::string e = "input.evdev.";
        r.check_keys(*evdev, e, {"device", "name", "grab"});
        std::string device, name;
        const bool has_device = r.string(*evdev, e, "device", &device);
        const bool has_name = r.string(*evdev, e, "name", &name);
        if (has_device) {
            if (device.empty() || device[0] != '/' || device.find(',') != std::string::npos)
                r.error(evdev->get("device")->source(), e + "device", "must be an absolute path such as /dev/input/by-id/...-event-mouse");
            else warn_missing_device(r, *evdev, e + "device", "device", device);
        }
        if (has_name && !spec_value_ok(name)) r.error(evdev->get("name")->source(), e + "name", "must be non-empty without ','");
        if (evdev->get("device") && evdev->get("name"))
            r.error(evdev->get("name")->source(), e + "name", "give either device or name, not both");
        else if (!evdev->get("device") && !evdev->get("name"))
            r.error(evdev->source(), e + "device", "missing: give device (a path) or name (part of the device's name)");
        r.boolean(*evdev, e, "grab", &c->input.grab);
        if (backend == "evdev") {
            c->input.spec = has_device ? "evdev:" + device : "evdev:name=" + name;
            c->input.spec_key = e + (has_device ? "device" : "name");
        }
    }
    if (mock) {
        const std::string m = "input.mock.";
        r.check_keys(*mock, m, {"file"});
        std::string file;
        if (r.string(*mock, m, "file", &file)) {
            file = resolve(r.file(), file);
            if (file.empty() || !path_exists(file))
                r.error(mock->get("file")->source(), m + "file", "no such file: " + file);
        } else if (!mock->get("file")) {
            r.error(mock->source(), m + "file", "missing (the mock script)");
        }
        if (backend == "mock") {
            c->input.spec = "mock:" + file;
            c->input.spec_key = m + "file";
        }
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
        c->input.spec = backend;
        c->input.spec_key = has_backend ? p + "backend" : "";
    }
}

void read_display(Reader& r, const toml::table& root, Config* c) {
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
bool read_clock(Reader& r, const toml::table& t, const std::string& key, const char* name, double* out) {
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
        r.error(n->source(), key, std::string("must be a time \"HH:MM\", not ") + Reader::type_name(*n));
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

void read_location(Reader& r, const toml::table& root, Config* c) {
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
            r.error(n->source(), p + "date", std::string("must be a date (2026-06-21 or \"today\"), not ") + Reader::type_name(*n));
            return;
        }
        if (!ok || !real_date(y, m, d)) {
            r.error(n->source(), p + "date", "must be a real date YYYY-MM-DD in 1901..2099, or \"today\"");
        } else {
            s.year = y; s.month = m; s.day = d;
        }
    }
}

void read_knob(Reader& r, const toml::table& root, Config* c) {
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

void read_demo(Reader& r, const toml::table& root, Config* c) {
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
void read_view(Reader& r, const toml::table& root, Config* c) {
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

void read_log(Reader& r, const toml::table& root, Config* c) {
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
    Reader r(path, errors, warnings);
    Config c;
    c.path = path;
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        r.parse_error(e.source(), one_line(e.description()));
        r.flush();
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
        r.flush();
        return false;
    }
    // What each key allowed on its own must also hold together (the controller's own check).
    std::string why;
    if (!validate_control_settings(c.control, &why)) {
        r.error(root.source(), "knob", why);
        r.flush();
        return false;
    }
    r.flush();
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
