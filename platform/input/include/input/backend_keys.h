// backend_keys.h: one table of keys per input backend (gpio, hid, evdev, mock): each key's name,
// the kind of value it takes with its range or choices, the field it sets and its doc line. Both
// readers of backend settings go through these tables: the `--input` spec string
// (parse_input_choice, input_spec.cpp) and the config file's [input.gpio] / [input.hid] /
// [input.evdev] / [input.mock] tables (config/config.cpp), which the config carries as the
// InputChoice below (InputConfig::choice). So a key is accepted, checked and
// described the same way in both, and a key added here is added to both. docs/input.md's key
// table is this table printed (tests/input/test_backend_keys.cpp checks that it is).
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "input/backend_config.h"

namespace pl {

// The kind of value a key takes; it fixes how each reader reads it.
enum class KeyType {
    text,    // spec: the text; TOML: a string. Non-empty, without ','.
    path,    // text that is an absolute path
    file,    // a file name, non-empty (',' allowed); the config file resolves a relative one against its folder
    line,    // a GPIO line: a name (TOML: a string) or an offset 0..1023 (TOML: an integer)
    integer, // spec: decimal or 0x hex; TOML: an integer. In [min, max]; `words`, when set, the only values
    word,    // one of `words`; TOML: a string
    flag,    // spec: 0 or 1; TOML: true or false
};

// A key's value once read, whichever reader read it.
struct KeyValue {
    std::string text;   // text, path, file, line and word keys
    int64_t number = 0; // integer keys
    bool flag = false;  // flag keys
};

// One backend and its typed settings: what a spec string or a config table names.
struct InputChoice {
    std::string backend; // "gpio", "hid", "evdev", "mock", "keyboard"; the run loop's "auto", "none"
    GpioConfig gpio;
    HidConfig hid;
    EvdevConfig evdev;
    std::string mock_file;
    bool operator==(const InputChoice&) const = default;
};

// The choice of a backend that takes no keys ("keyboard", "auto", "none"), all else at defaults.
inline InputChoice bare_input_choice(std::string backend) {
    InputChoice c;
    c.backend = std::move(backend);
    return c;
}

struct BackendKey {
    const char* name;
    KeyType type;
    const char* doc;                   // its line in docs/input.md
    const char* example;               // a valid value, spec-string form (the tests use it)
    void (*set)(InputChoice*, const KeyValue&);
    // The value in spec-string form, "" while it is the default (the canonical spec leaves it out).
    std::string (*get)(const InputChoice&);
    int64_t min = 0, max = 0;          // integer
    const char* words = nullptr;       // word: "a|b|c"; integer: the only values allowed, "4|2|1"
    const char* hint = nullptr;        // said after the allowed values: "(edges per detent)"
    bool hex = false;                  // integer shown as 0x%04x
};

// A required key that is missing, or keys that do not go together; key "" when all is well.
struct KeyProblem {
    std::string key;
    std::string reason; // "missing (the encoder's B line)"
};

struct BackendTable {
    const char* backend;               // "gpio"
    std::span<const BackendKey> keys;
    const char* bare_key;              // the key a bare spec item sets (evdev:/dev/input/event3), or null
    bool bare_is_rest;                 // mock:FILE: all after ':' is the bare value, ',' and '=' included
    const char* device_keys;           // "path|vid|pid|usage": the first one given names the device
    InputChoice (*defaults)();         // the settings before any key
    KeyProblem (*finish)(InputChoice*); // after the keys: required keys, combinations, derived fields
};

std::span<const BackendTable> backend_tables();
const BackendTable* find_backend_table(std::string_view backend);
const BackendKey* find_backend_key(const BackendTable& table, std::string_view name);
// "chip, a, b, sw, ..." for "unknown key (allowed here: ...)".
std::string backend_key_list(const BackendTable& table);

// What a key accepts, for messages: "must be 4, 2 or 1 (edges per detent)". Each reader puts the
// value in its own way (spec: "'3' must be ..."; config: "must be ..., got 3").
std::string key_allowed(const BackendKey& key);
// Checks a value (form, range, choices) and sets it in *choice; false with *reason otherwise.
bool apply_key_value(const BackendKey& key, const KeyValue& value, InputChoice* choice, std::string* reason);
// A spec string's text as a value of `key` (numbers and flags parsed); false with *reason.
bool key_value_from_text(const BackendKey& key, const std::string& text, KeyValue* out, std::string* reason);

// The canonical spec string of a choice, from the tables: "gpio:chip=c,a=1,b=2,steps=2" (only the
// keys that differ from the defaults). parse_input_choice() of it gives `choice` back.
std::string input_spec_string(const InputChoice& choice);
// Parses a whole spec string through the tables ("keyboard", "auto" and "none" take no keys).
// Errors name the item:
// "gpio spec: key 'steps': '3' must be 4, 2 or 1 (edges per detent)".
bool parse_input_choice(const std::string& spec, InputChoice* out, std::string* error);
// Opens the backend a choice names (open_input(spec) is parse_input_choice + this).
std::unique_ptr<InputBackend> open_input(const InputChoice& choice, const InputOptions& options, std::string* error);

} // namespace pl
