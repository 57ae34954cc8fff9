// input_spec.cpp: spec-string parsing ("gpio:chip=...,a=...") and each backend's settings, the
// CLOCK_MONOTONIC helper, input_event_name(), and open_input()'s dispatch to the backends.
#include <cerrno>
#include <cstdlib>
#include <ctime>

#include "input/backend_config.h"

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

bool parse_int(const std::string& text, long min, long max, long* out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 0); // 0x.. accepted
    if (errno != 0 || *end != '\0' || v < min || v > max) return false;
    *out = v;
    return true;
}

} // namespace

bool apply_encoder_option(const std::string& key, const std::string& value, EncoderConfig* c, bool* known,
                          std::string* error) {
    *known = true;
    long v = 0;
    if (key == "steps") {
        if (!parse_int(value, 1, 4, &v) || v == 3) {
            *error = "key 'steps': '" + value + "' must be 4, 2 or 1 (edges per detent)";
            return false;
        }
        c->quadrature.edges_per_detent = int(v);
    } else if (key == "rest") {
        if (value != "00" && value != "11") {
            *error = "key 'rest': '" + value + "' must be 00 or 11 (AB levels at a detent)";
            return false;
        }
        c->quadrature.rest_state = value == "00" ? 0 : 3;
    } else if (key == "debounce_us") {
        if (!parse_int(value, 0, 1'000'000, &v)) {
            *error = "key 'debounce_us': '" + value + "' must be 0..1000000";
            return false;
        }
        c->debounce_ns = int64_t(v) * 1000;
    } else if (key == "sw_active") {
        if (value != "low" && value != "high") {
            *error = "key 'sw_active': '" + value + "' must be low or high";
            return false;
        }
        c->button_active_low = value == "low";
    } else if (key == "reverse") {
        if (value != "0" && value != "1") {
            *error = "key 'reverse': '" + value + "' must be 0 or 1";
            return false;
        }
        c->quadrature.reverse = value == "1";
    } else {
        *known = false;
    }
    return true;
}

bool parse_gpio_config(const InputSpec& spec, const InputOptions& options, GpioConfig* out, std::string* error) {
    *out = GpioConfig{};
    out->encoder.long_press_ns = int64_t(options.long_press_ms) * 1'000'000;
    if (!spec.arg.empty()) {
        *error = "gpio spec: '" + spec.arg + "' is not key=value";
        return false;
    }
    for (const auto& [key, value] : spec.params) {
        bool known = false;
        std::string e;
        if (!apply_encoder_option(key, value, &out->encoder, &known, &e)) {
            *error = "gpio spec: " + e;
            return false;
        }
        if (known) continue;
        if (value.empty()) {
            *error = "gpio spec: key '" + key + "' has no value";
            return false;
        }
        if (key == "chip") out->chip = value;
        else if (key == "a") out->a = value;
        else if (key == "b") out->b = value;
        else if (key == "sw") out->sw = value;
        else if (key == "bias") {
            if (value == "pull-up") out->bias = GpioBias::pull_up;
            else if (value == "pull-down") out->bias = GpioBias::pull_down;
            else if (value == "disable") out->bias = GpioBias::disable;
            else if (value == "as-is") out->bias = GpioBias::as_is;
            else {
                *error = "gpio spec: key 'bias': '" + value + "' must be pull-up, pull-down, disable or as-is";
                return false;
            }
        } else {
            *error = "gpio spec: unknown key '" + key +
                     "' (chip, a, b, sw, steps, rest, debounce_us, sw_active, reverse, bias)";
            return false;
        }
    }
    for (const char* need : {"chip", "a", "b"}) {
        if (!spec.find(need)) {
            *error = std::string("gpio spec: key '") + need + "' is required";
            return false;
        }
    }
    out->encoder.has_button = !out->sw.empty();
    return true;
}

bool parse_hid_config(const InputSpec& spec, HidConfig* out, std::string* error) {
    *out = HidConfig{};
    if (!spec.arg.empty()) {
        *error = "hid spec: '" + spec.arg + "' is not key=value";
        return false;
    }
    for (const auto& [key, value] : spec.params) {
        long v = 0;
        if (key == "vid" || key == "pid") {
            if (!parse_int(value, 0, 0xFFFF, &v)) {
                *error = "hid spec: key '" + key + "': '" + value + "' must be 0x0000..0xffff";
                return false;
            }
            (key == "vid" ? out->vid : out->pid) = int(v);
        } else if (key == "usage") {
            if (!parse_hid_knob_kind(value, &out->kind) || out->kind == HidKnobKind::automatic) {
                *error = "hid spec: key 'usage': '" + value + "' must be radial, consumer or shuttle";
                return false;
            }
        } else if (key == "path") {
            out->path = value;
        } else if (key == "per_detent") {
            if (!parse_int(value, 1, 1'000'000, &v)) {
                *error = "hid spec: key 'per_detent': '" + value + "' must be 1..1000000";
                return false;
            }
            out->per_detent = int(v);
        } else {
            *error = "hid spec: unknown key '" + key + "' (vid, pid, usage, path, per_detent)";
            return false;
        }
    }
    if (out->vid < 0 && out->pid < 0 && out->kind == HidKnobKind::automatic && out->path.empty()) {
        *error = "hid spec: give vid=/pid=, usage= or path=";
        return false;
    }
    if (out->kind == HidKnobKind::automatic && out->vid == kShuttleXpressVid && out->pid == kShuttleXpressPid)
        out->kind = HidKnobKind::shuttle;
    return true;
}

bool parse_evdev_config(const InputSpec& spec, EvdevConfig* out, std::string* error) {
    *out = EvdevConfig{};
    out->path = spec.arg;
    for (const auto& [key, value] : spec.params) {
        if (key == "name" && !value.empty()) out->name = value;
        else if (key == "path" && !value.empty()) out->path = value;
        else {
            *error = "evdev spec: unknown or empty key '" + key + "' (a /dev/input/eventN path or name=SUBSTRING)";
            return false;
        }
    }
    if (out->path.empty() == out->name.empty()) {
        *error = "evdev spec: give either a /dev/input/eventN path or name=SUBSTRING";
        return false;
    }
    return true;
}

std::unique_ptr<InputBackend> open_input(const std::string& spec_text, const InputOptions& options, std::string* error) {
    InputSpec spec;
    if (!parse_input_spec(spec_text, &spec, error)) return nullptr;
    if (options.reopen_interval_ms <= 0 || options.reopen_interval_ms > 1000) {
        *error = "input: reopen interval must be 1..1000 ms";
        return nullptr;
    }
    if (spec.kind == "gpio") {
        GpioConfig config;
        if (!parse_gpio_config(spec, options, &config, error)) return nullptr;
        return open_gpio_input(config, options, error);
    }
    if (spec.kind == "hid") {
        HidConfig config;
        if (!parse_hid_config(spec, &config, error)) return nullptr;
        return open_hid_input(config, options, error);
    }
    if (spec.kind == "evdev") {
        EvdevConfig config;
        if (!parse_evdev_config(spec, &config, error)) return nullptr;
        return open_evdev_input(config, options, error);
    }
    if (spec.kind == "keyboard") {
        if (!spec.arg.empty() || !spec.params.empty()) {
            *error = "input spec '" + spec_text + "': keyboard takes no options";
            return nullptr;
        }
        return open_keyboard_input(options);
    }
    if (spec.kind == "mock") {
        if (spec.arg.empty()) {
            *error = "input spec '" + spec_text + "': mock needs a file (mock:FILE)";
            return nullptr;
        }
        return open_mock_input(spec.arg, options, error);
    }
    *error = "input spec '" + spec_text + "': unknown backend '" + spec.kind + "' (gpio, hid, evdev, keyboard, mock)";
    return nullptr;
}

} // namespace pl
