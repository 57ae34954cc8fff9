// input_spec.cpp: spec-string parsing ("gpio:chip=...,a=...") through the backends' key tables
// (backend_keys.h), the CLOCK_MONOTONIC helper, input_event_name(), and open_input()'s dispatch to
// the backends.
#include <ctime>

#include "input/backend_config.h"
#include "input/backend_keys.h"

namespace pl {

const char* input_event_name(InputEventType type) {
    switch (type) {
    case InputEventType::rotate: return "rotate";
    case InputEventType::press: return "press";
    case InputEventType::release: return "release";
    case InputEventType::long_press: return "long_press";
    case InputEventType::connected: return "connected";
    case InputEventType::lost: return "lost";
    }
    return "?";
}

int64_t monotonic_now_ns() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

const std::string* InputSpec::find(const std::string& key) const {
    for (const auto& [k, v] : params)
        if (k == key) return &v;
    return nullptr;
}

bool parse_input_spec(const std::string& spec, InputSpec* out, std::string* error) {
    *out = InputSpec{};
    const size_t colon = spec.find(':');
    out->kind = spec.substr(0, colon);
    if (out->kind.empty()) {
        *error = "input spec '" + spec + "': missing backend (gpio, hid, evdev, keyboard, mock)";
        return false;
    }
    if (colon == std::string::npos) return true;
    const std::string rest = spec.substr(colon + 1);
    if (out->kind == "mock") { // a file name may contain ',' or '='
        out->arg = rest;
        return true;
    }
    size_t i = 0;
    while (i <= rest.size()) {
        size_t j = rest.find(',', i);
        if (j == std::string::npos) j = rest.size();
        const std::string item = rest.substr(i, j - i);
        if (item.empty()) {
            *error = "input spec '" + spec + "': empty item";
            return false;
        }
        const size_t eq = item.find('=');
        if (eq == std::string::npos) {
            if (!out->arg.empty()) {
                *error = "input spec '" + spec + "': '" + item + "' is not key=value";
                return false;
            }
            out->arg = item;
        } else {
            const std::string key = item.substr(0, eq);
            if (out->find(key)) {
                *error = "input spec '" + spec + "': key '" + key + "' given twice";
                return false;
            }
            out->params.push_back({key, item.substr(eq + 1)});
        }
        i = j + 1;
    }
    return true;
}

namespace {

// One backend's keys from a split spec string, through its table (backend_keys.h). Errors name
// the item: "gpio spec: key 'steps': '3' must be 4, 2 or 1 (edges per detent)".
bool parse_backend(const BackendTable& table, const InputSpec& spec, InputChoice* out, std::string* error) {
    *out = table.defaults();
    const std::string label = std::string(table.backend) + " spec: ";
    auto apply = [&](const BackendKey& key, const std::string& text) {
        KeyValue value;
        std::string why;
        if (key_value_from_text(key, text, &value, &why) && apply_key_value(key, value, out, &why)) return true;
        *error = label + "key '" + key.name + "': '" + text + "' " + why;
        return false;
    };
    if (!spec.arg.empty()) {
        if (!table.bare_key) {
            *error = label + "'" + spec.arg + "' is not key=value";
            return false;
        }
        if (spec.find(table.bare_key)) {
            *error = label + "key '" + table.bare_key + "' given twice ('" + spec.arg + "' is one)";
            return false;
        }
        if (!apply(*find_backend_key(table, table.bare_key), spec.arg)) return false;
    }
    for (const auto& [name, text] : spec.params) {
        const BackendKey* key = find_backend_key(table, name);
        if (!key) {
            *error = label + "unknown key '" + name + "' (allowed here: " + backend_key_list(table) + ")";
            return false;
        }
        if (!apply(*key, text)) return false;
    }
    const KeyProblem problem = table.finish(out);
    if (problem.key.empty()) return true;
    *error = label + "key '" + problem.key + "': " + problem.reason;
    return false;
}

bool parse_kind(const char* kind, const InputSpec& spec, InputChoice* out, std::string* error) {
    return parse_backend(*find_backend_table(kind), spec, out, error);
}

} // namespace

bool parse_input_choice(const std::string& spec_text, InputChoice* out, std::string* error) {
    InputSpec spec;
    if (!parse_input_spec(spec_text, &spec, error)) return false;
    // keyboard, and the run loop's words: auto (the one knob found) and none (no input).
    if (spec.kind == "keyboard" || spec.kind == "auto" || spec.kind == "none") {
        if (!spec.arg.empty() || !spec.params.empty()) {
            *error = "input spec '" + spec_text + "': " + spec.kind + " takes no options";
            return false;
        }
        *out = bare_input_choice(spec.kind);
        return true;
    }
    const BackendTable* table = find_backend_table(spec.kind);
    if (!table) {
        *error = "input spec '" + spec_text + "': unknown backend '" + spec.kind + "' (gpio, hid, evdev, keyboard, mock)";
        return false;
    }
    return parse_backend(*table, spec, out, error);
}

bool apply_encoder_option(const std::string& key, const std::string& value, EncoderConfig* c, bool* known,
                          std::string* error) {
    // The encoder's own keys of the gpio table (the mock script's `device encoder` line takes them).
    *known = key == "steps" || key == "rest" || key == "debounce_us" || key == "sw_active" || key == "reverse";
    if (!*known) return true;
    const BackendKey& k = *find_backend_key(*find_backend_table("gpio"), key);
    InputChoice choice;
    choice.gpio.encoder = *c;
    KeyValue v;
    std::string why;
    if (!key_value_from_text(k, value, &v, &why) || !apply_key_value(k, v, &choice, &why)) {
        *error = "key '" + key + "': '" + value + "' " + why;
        return false;
    }
    *c = choice.gpio.encoder;
    return true;
}

bool parse_gpio_config(const InputSpec& spec, const InputOptions& options, GpioConfig* out, std::string* error) {
    InputChoice c;
    if (!parse_kind("gpio", spec, &c, error)) return false;
    *out = c.gpio;
    out->encoder.long_press_ns = int64_t(options.long_press_ms) * 1'000'000;
    return true;
}

bool parse_hid_config(const InputSpec& spec, HidConfig* out, std::string* error) {
    InputChoice c;
    if (!parse_kind("hid", spec, &c, error)) return false;
    *out = c.hid;
    return true;
}

bool parse_evdev_config(const InputSpec& spec, EvdevConfig* out, std::string* error) {
    InputChoice c;
    if (!parse_kind("evdev", spec, &c, error)) return false;
    *out = c.evdev;
    return true;
}

std::unique_ptr<InputBackend> open_input(const InputChoice& choice, const InputOptions& options, std::string* error) {
    if (options.reopen_interval_ms <= 0 || options.reopen_interval_ms > 1000) {
        *error = "input: reopen interval must be 1..1000 ms";
        return nullptr;
    }
    if (choice.backend == "gpio") {
        GpioConfig config = choice.gpio;
        config.encoder.long_press_ns = int64_t(options.long_press_ms) * 1'000'000;
        return open_gpio_input(config, options, error);
    }
    if (choice.backend == "hid") return open_hid_input(choice.hid, options, error);
    if (choice.backend == "evdev") {
        InputOptions o = options;
        o.grab = options.grab && choice.evdev.grab; // the spec's grab=0 turns it off for this device
        return open_evdev_input(choice.evdev, o, error);
    }
    if (choice.backend == "keyboard") return open_keyboard_input(options);
    if (choice.backend == "mock") return open_mock_input(choice.mock_file, options, error);
    *error = "input: unknown backend '" + choice.backend + "' (gpio, hid, evdev, keyboard, mock)";
    return nullptr;
}

std::unique_ptr<InputBackend> open_input(const std::string& spec_text, const InputOptions& options, std::string* error) {
    InputChoice choice;
    if (!parse_input_choice(spec_text, &choice, error)) return nullptr;
    return open_input(choice, options, error);
}

} // namespace pl
