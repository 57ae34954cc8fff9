// toml_kit.h: the one TOML-checking kit every loader here shares (scene files, fit points files,
// the config file): toml++ parses, this names what is wrong. Every message is one line
//   "FILE:LINE: key 'a.b': reason"      (a key's value is wrong, missing or unknown)
//   "FILE:LINE: TOML syntax error: ..." (the file is not TOML)
// with the same wording for the same mistake wherever it is made ("must be a number, not a
// string", "unknown key (allowed here: ...)"). A loader that stops at the first problem (the
// scene) takes first_error(); one that lists them all (the config) takes flush().
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>
#include <glm/glm.hpp>
#include <toml++/toml.h>

namespace pl::tomlkit {

// "a string", "an integer", "a float", ... for "must be X, not Y".
const char* type_name(const toml::node& n);
// %g: 1, 0.5, 1e+06, nan, inf.
std::string fmt_num(double v);
// "(x, y, z)". One snprintf, not a chain of std::string operator+: GCC 12 at -O3 raises a false
// -Wrestrict inside the inlined operator+ (GCC bug 105651), which -Werror would turn into an error.
std::string fmt_vec(const glm::dvec3& v);
inline unsigned line_of(const toml::node& n) { return n.source().begin.line; }

// One file's findings. Errors and warnings are kept with their lines and handed over in line
// order (a loader finds them table by table); each is made one line whatever the file held (a
// multi-line TOML string quoted in a message must not split it).
class TomlCheck {
public:
    explicit TomlCheck(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }
    int error_count() const { return static_cast<int>(errors_.size()); }

    // An error about `key`; always returns false so that a reader can `return r.fail(...)`.
    // Line 0 (toml++ knows no line) is written as line 1.
    bool fail(unsigned line, const std::string& key, const std::string& reason);
    bool fail(const toml::node& n, const std::string& key, const std::string& reason) {
        return fail(line_of(n), key, reason);
    }
    void error(const toml::source_region& where, const std::string& key, const std::string& reason) {
        fail(where.begin.line, key, reason);
    }
    // No "warning:" word: whoever prints it adds the level (PL_WARN).
    void warn(const toml::source_region& where, const std::string& key, const std::string& reason);
    void syntax_error(const toml::parse_error& e);

    // The first error found ("" when none): for loaders that stop at the first.
    std::string first_error() const;
    // Appends the errors and warnings in line order and forgets them. Either may be null.
    void flush(std::vector<std::string>* errors, std::vector<std::string>* warnings);

    // Table-based readers (the config file). Each returns false when the key is absent or its
    // value is wrong (then the error is recorded), true with *out set otherwise.
    const toml::table* table(const toml::table& t, const std::string& prefix, const char* name);
    bool check_keys(const toml::table& t, const std::string& prefix, std::initializer_list<std::string_view> known);
    bool number(const toml::table& t, const std::string& prefix, const char* name, double* out, double lo, double hi);
    bool integer(const toml::table& t, const std::string& prefix, const char* name, int64_t* out, int64_t lo,
                 int64_t hi);
    bool boolean(const toml::table& t, const std::string& prefix, const char* name, bool* out);
    bool string(const toml::table& t, const std::string& prefix, const char* name, std::string* out);
    bool choice(const toml::table& t, const std::string& prefix, const char* name,
                std::initializer_list<const char*> choices, std::string* out);
    // "must be WANT, not TYPE" for a value of the wrong type; returns false.
    bool type_error(const toml::node& n, const std::string& key, const char* want);

private:
    struct Found {
        unsigned line;
        std::string text;
    };
    std::string at(unsigned line, const std::string& key, const std::string& reason) const;
    std::string file_;
    std::vector<Found> errors_, warnings_;
};

// Node-based readers (the scene and fit loaders walk nodes they already hold).
// Rejects every key of `table` that is not in `allowed`: "unknown key (allowed here: a, b)".
bool check_keys(TomlCheck& r, const toml::table& table, const std::string& prefix,
                std::initializer_list<std::string_view> allowed);
// A number (an integer is taken as one), finite.
bool get_number(TomlCheck& r, const toml::node& n, const std::string& key, double* out);
bool get_string(TomlCheck& r, const toml::node& n, const std::string& key, std::string* out);
// [x, y, z] of numbers.
bool get_vec3(TomlCheck& r, const toml::node& n, const std::string& key, glm::dvec3* out);

} // namespace pl::tomlkit
