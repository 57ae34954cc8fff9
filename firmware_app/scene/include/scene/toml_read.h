// toml_read.h: the small readers every TOML loader here shares (scene files, fit points files):
// one-line "FILE:LINE: key 'a.b': reason" errors, typed getters, unknown-key checks.
#pragma once
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <glm/glm.hpp>
#include <toml++/toml.h>
#include "base/log.h" // one_line

namespace pl::tomlread {

// Collects the file name for messages and formats the one-line error.
struct Reporter {
    std::string file;
    std::string* error;
    bool fail(unsigned line, const std::string& key, const std::string& reason) const {
        if (error) {
            std::ostringstream s;
            s << file << ':' << (line ? line : 1) << ": key '" << key << "': " << reason;
            *error = one_line(s.str()); // a quoted multi-line TOML string must not split it
        }
        return false;
    }
};

inline unsigned line_of(const toml::node& n) { return n.source().begin.line; }

inline const char* type_name(const toml::node& n) {
    if (n.is_string()) return "a string";
    if (n.is_boolean()) return "a boolean";
    if (n.is_array()) return "an array";
    if (n.is_table()) return "a table";
    if (n.is_date_time() || n.is_date() || n.is_time()) return "a date/time";
    return "a value";
}

inline std::string fmt_num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
// One snprintf, not a chain of std::string operator+: GCC 12 at -O3 raises a false -Wrestrict
// inside the inlined operator+ (GCC bug 105651), which -Werror would turn into an error.
inline std::string fmt_vec(const glm::dvec3& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

// Rejects any key of `table` that is not in `allowed`.
inline bool check_keys(const Reporter& r, const toml::table& table, const std::string& prefix,
                std::initializer_list<std::string_view> allowed) {
    for (auto&& [k, v] : table) {
        bool known = false;
        for (std::string_view a : allowed) known = known || k.str() == a;
        if (!known) {
            std::string list;
            for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
            const unsigned line = k.source().begin.line ? k.source().begin.line : line_of(v);
            return r.fail(line, prefix + std::string(k.str()),
                          "unknown key (allowed here: " + list + ")");
        }
    }
    return true;
}

inline bool get_number(const Reporter& r, const toml::node& n, const std::string& key, double* out) {
    if (!n.is_number())
        return r.fail(line_of(n), key, std::string("expected a number, got ") + type_name(n));
    const double v = n.value<double>().value_or(NAN);
    if (!std::isfinite(v)) return r.fail(line_of(n), key, "must be a finite number (got " + fmt_num(v) + ")");
    *out = v;
    return true;
}

inline bool get_vec3(const Reporter& r, const toml::node& n, const std::string& key, glm::dvec3* out) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) return r.fail(line_of(n), key, "expected an array of 3 numbers [x, y, z]");
    for (int i = 0; i < 3; ++i) {
        double v;
        if (!get_number(r, (*a)[static_cast<size_t>(i)], key + "[" + std::to_string(i) + "]", &v)) return false;
        (*out)[i] = v;
    }
    return true;
}

inline bool get_string(const Reporter& r, const toml::node& n, const std::string& key, std::string* out) {
    const toml::value<std::string>* s = n.as_string();
    if (!s) return r.fail(line_of(n), key, "expected a string");
    *out = s->get();
    return true;
}

} // namespace pl::tomlread
