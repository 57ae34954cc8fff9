// toml_kit.cpp: the shared TOML checks (toml_kit.h).
#include "scene/toml_kit.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include "base/log.h" // one_line

namespace pl::tomlkit {

const char* type_name(const toml::node& n) {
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

std::string fmt_num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string fmt_vec(const glm::dvec3& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

std::string TomlCheck::at(unsigned line, const std::string& key, const std::string& reason) const {
    return one_line(file_ + ":" + std::to_string(line ? line : 1) + ": key '" + key + "': " + reason);
}

bool TomlCheck::fail(unsigned line, const std::string& key, const std::string& reason) {
    errors_.push_back({line ? line : 1, at(line, key, reason)});
    return false;
}

void TomlCheck::warn(const toml::source_region& where, const std::string& key, const std::string& reason) {
    const unsigned line = where.begin.line;
    warnings_.push_back({line ? line : 1, at(line, key, reason)});
}

void TomlCheck::syntax_error(const toml::parse_error& e) {
    const unsigned line = e.source().begin.line ? e.source().begin.line : 1;
    errors_.push_back(
        {line, one_line(file_ + ":" + std::to_string(line) + ": TOML syntax error: " + std::string(e.description()))});
}

std::string TomlCheck::first_error() const { return errors_.empty() ? std::string() : errors_.front().text; }

void TomlCheck::flush(std::vector<std::string>* errors, std::vector<std::string>* warnings) {
    auto put = [](std::vector<Found>& found, std::vector<std::string>* to) {
        std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.line < b.line; });
        if (to)
            for (Found& f : found) to->push_back(std::move(f.text));
        found.clear();
    };
    put(errors_, errors);
    put(warnings_, warnings);
}

bool TomlCheck::type_error(const toml::node& n, const std::string& key, const char* want) {
    return fail(n, key, std::string("must be ") + want + ", not " + type_name(n));
}

const toml::table* TomlCheck::table(const toml::table& t, const std::string& prefix, const char* name) {
    const toml::node* n = t.get(name);
    if (!n) return nullptr;
    if (!n->is_table()) {
        type_error(*n, prefix + name, "a table");
        return nullptr;
    }
    return n->as_table();
}

bool TomlCheck::check_keys(const toml::table& t, const std::string& prefix,
                           std::initializer_list<std::string_view> known) {
    return tomlkit::check_keys(*this, t, prefix, known);
}

bool TomlCheck::number(const toml::table& t, const std::string& prefix, const char* name, double* out, double lo,
                       double hi) {
    const toml::node* n = t.get(name);
    double v = 0.0;
    if (!n || !get_number(*this, *n, prefix + name, &v)) return false;
    if (v < lo || v > hi)
        return fail(*n, prefix + name, "must be in [" + fmt_num(lo) + ", " + fmt_num(hi) + "], got " + fmt_num(v));
    *out = v;
    return true;
}

bool TomlCheck::integer(const toml::table& t, const std::string& prefix, const char* name, int64_t* out, int64_t lo,
                        int64_t hi) {
    const toml::node* n = t.get(name);
    if (!n) return false;
    if (!n->is_integer()) return type_error(*n, prefix + name, "an integer");
    const int64_t v = n->as_integer()->get();
    if (v < lo || v > hi)
        return fail(*n, prefix + name,
                    "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    *out = v;
    return true;
}

bool TomlCheck::boolean(const toml::table& t, const std::string& prefix, const char* name, bool* out) {
    const toml::node* n = t.get(name);
    if (!n) return false;
    if (!n->is_boolean()) return type_error(*n, prefix + name, "true or false");
    *out = n->as_boolean()->get();
    return true;
}

bool TomlCheck::string(const toml::table& t, const std::string& prefix, const char* name, std::string* out) {
    const toml::node* n = t.get(name);
    return n && get_string(*this, *n, prefix + name, out);
}

bool TomlCheck::choice(const toml::table& t, const std::string& prefix, const char* name,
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
    return fail(*t.get(name), prefix + name, "must be one of " + list + ", got \"" + v + "\"");
}

bool check_keys(TomlCheck& r, const toml::table& table, const std::string& prefix,
                std::initializer_list<std::string_view> allowed) {
    bool ok = true;
    for (auto&& [k, v] : table) {
        bool known = false;
        for (std::string_view a : allowed) known = known || k.str() == a;
        if (known) continue;
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        const unsigned line = k.source().begin.line ? k.source().begin.line : line_of(v);
        ok = r.fail(line, prefix + std::string(k.str()), "unknown key (allowed here: " + list + ")");
    }
    return ok;
}

bool get_number(TomlCheck& r, const toml::node& n, const std::string& key, double* out) {
    if (!n.is_number()) return r.type_error(n, key, "a number");
    const double v = n.value<double>().value_or(NAN);
    if (!std::isfinite(v)) return r.fail(n, key, "must be a finite number, not " + fmt_num(v));
    *out = v;
    return true;
}

bool get_string(TomlCheck& r, const toml::node& n, const std::string& key, std::string* out) {
    const toml::value<std::string>* s = n.as_string();
    if (!s) return r.type_error(n, key, "a string");
    *out = s->get();
    return true;
}

bool get_vec3(TomlCheck& r, const toml::node& n, const std::string& key, glm::dvec3* out) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) return r.fail(n, key, "expected an array of 3 numbers [x, y, z]");
    for (int i = 0; i < 3; ++i) {
        double v;
        if (!get_number(r, (*a)[static_cast<size_t>(i)], key + "[" + std::to_string(i) + "]", &v)) return false;
        (*out)[i] = v;
    }
    return true;
}

} // namespace pl::tomlkit
