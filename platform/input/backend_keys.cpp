// backend_keys.cpp: the backends' key tables (backend_keys.h) and the spec-string reader and
// writer that go through them.
#include "input/backend_keys.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace pl {
namespace {

std::string num(int64_t v) { return std::to_string(v); }
std::string hex4(int64_t v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(v));
    return buf;
}
std::string bias_name(GpioBias b) {
    switch (b) {
    case GpioBias::pull_up: return "pull-up";
    case GpioBias::pull_down: return "pull-down";
    case GpioBias::disable: return "disable";
    case GpioBias::as_is: return "as-is";
    }
    return "as-is";
}
// `text` when it differs from the default, else "".
std::string unless(const std::string& text, const std::string& dflt) { return text == dflt ? std::string() : text; }

const EncoderConfig kEncoder{};

// ---- gpio (docs/input.md, "GPIO rotary encoder") ----
const BackendKey kGpioKeys[] = {
    {"chip", KeyType::text, "a path (`/dev/gpiochip0`), a chip label (`pinctrl-bcm2711`) or a chip name (`gpiochip0`); required",
     "gpio-sim.0-node0", [](InputChoice* c, const KeyValue& v) { c->gpio.chip = v.text; },
     [](const InputChoice& c) { return c.gpio.chip; }},
    {"a", KeyType::line, "the encoder's A line: a line name or an offset; required", "ENC_A",
     [](InputChoice* c, const KeyValue& v) { c->gpio.a = v.text; }, [](const InputChoice& c) { return c.gpio.a; }},
    {"b", KeyType::line, "the encoder's B line; required, not the same as `a`", "ENC_B",
     [](InputChoice* c, const KeyValue& v) { c->gpio.b = v.text; }, [](const InputChoice& c) { return c.gpio.b; }},
    {"sw", KeyType::line, "the push button's line (none: no button)", "ENC_SW",
     [](InputChoice* c, const KeyValue& v) { c->gpio.sw = v.text; }, [](const InputChoice& c) { return c.gpio.sw; }},
    {"steps", KeyType::integer, "state changes per detent: 4 full-step (default), 2 half-step, 1 quarter-step", "2",
     [](InputChoice* c, const KeyValue& v) { c->gpio.encoder.quadrature.edges_per_detent = int(v.number); },
     [](const InputChoice& c) {
         return unless(num(c.gpio.encoder.quadrature.edges_per_detent), num(kEncoder.quadrature.edges_per_detent));
     },
     1, 4, "4|2|1", "(edges per detent)"},
    {"rest", KeyType::word, "the A/B levels at a detent of a full-step encoder (default `11`)", "00",
     [](InputChoice* c, const KeyValue& v) { c->gpio.encoder.quadrature.rest_state = v.text == "00" ? 0 : 3; },
     [](const InputChoice& c) { return unless(c.gpio.encoder.quadrature.rest_state == 0 ? "00" : "11", "11"); },
     0, 0, "00|11", "(AB levels at a detent)"},
    {"debounce_us", KeyType::integer, "button debounce in microseconds (default 5000)", "3000",
     [](InputChoice* c, const KeyValue& v) { c->gpio.encoder.debounce_ns = v.number * 1000; },
     [](const InputChoice& c) { return unless(num(c.gpio.encoder.debounce_ns / 1000), num(kEncoder.debounce_ns / 1000)); },
     0, 1'000'000},
    {"sw_active", KeyType::word, "the button's pressed level (default `low`: a switch to ground with a pull-up)", "high",
     [](InputChoice* c, const KeyValue& v) { c->gpio.encoder.button_active_low = v.text == "low"; },
     [](const InputChoice& c) { return unless(c.gpio.encoder.button_active_low ? "low" : "high", "low"); }, 0, 0,
     "low|high"},
    {"reverse", KeyType::flag, "1: swap the direction (A and B wired the other way round)", "1",
     [](InputChoice* c, const KeyValue& v) { c->gpio.encoder.quadrature.reverse = v.flag; },
     [](const InputChoice& c) { return std::string(c.gpio.encoder.quadrature.reverse ? "1" : ""); }},
    {"bias", KeyType::word, "the GPIO controller's own resistors on A, B and SW (default `as-is`)", "pull-up",
     [](InputChoice* c, const KeyValue& v) {
         c->gpio.bias = v.text == "pull-up" ? GpioBias::pull_up : v.text == "pull-down" ? GpioBias::pull_down
                      : v.text == "disable" ? GpioBias::disable : GpioBias::as_is;
     },
     [](const InputChoice& c) { return unless(bias_name(c.gpio.bias), "as-is"); }, 0, 0,
     "pull-up|pull-down|disable|as-is"},
};

KeyProblem finish_gpio(InputChoice* c) {
    if (c->gpio.chip.empty()) return {"chip", "missing (a gpiochip label such as \"pinctrl-bcm2711\", or a /dev path)"};
    if (c->gpio.a.empty()) return {"a", "missing (the encoder's A line)"};
    if (c->gpio.b.empty()) return {"b", "missing (the encoder's B line)"};
    if (c->gpio.a == c->gpio.b) return {"b", "must differ from a"};
    if (!c->gpio.sw.empty() && (c->gpio.sw == c->gpio.a || c->gpio.sw == c->gpio.b))
        return {"sw", "must differ from a and b"};
    c->gpio.encoder.has_button = !c->gpio.sw.empty();
    return {};
}

// ---- hid (docs/input.md, "HID knobs") ----
const BackendKey kHidKeys[] = {
    {"vid", KeyType::integer, "USB vendor id", "0x045e", [](InputChoice* c, const KeyValue& v) { c->hid.vid = int(v.number); },
     [](const InputChoice& c) { return c.hid.vid < 0 ? std::string() : hex4(c.hid.vid); }, 0, 0xffff, nullptr, nullptr,
     true},
    {"pid", KeyType::integer, "USB product id", "0x091b", [](InputChoice* c, const KeyValue& v) { c->hid.pid = int(v.number); },
     [](const InputChoice& c) { return c.hid.pid < 0 ? std::string() : hex4(c.hid.pid); }, 0, 0xffff, nullptr, nullptr,
     true},
    {"usage", KeyType::word, "the knob type, by its top-level collection (`shuttle`: VID 0x0b33 PID 0x0020)", "radial",
     [](InputChoice* c, const KeyValue& v) { parse_hid_knob_kind(v.text, &c->hid.kind); },
     [](const InputChoice& c) {
         // A ShuttleXpress named by its ids is a shuttle anyway (finish_hid): not written twice.
         const bool implied = c.hid.vid == kShuttleXpressVid && c.hid.pid == kShuttleXpressPid;
         if (c.hid.kind == HidKnobKind::automatic || (implied && c.hid.kind == HidKnobKind::shuttle)) return std::string();
         return std::string(hid_knob_kind_name(c.hid.kind));
     },
     0, 0, "radial|consumer|shuttle"},
    {"path", KeyType::text, "the hidraw node (`/dev/hidrawN`)", "/dev/hidraw3",
     [](InputChoice* c, const KeyValue& v) { c->hid.path = v.text; }, [](const InputChoice& c) { return c.hid.path; }},
    {"per_detent", KeyType::integer, "dial units per detent (default: from the descriptor)", "10",
     [](InputChoice* c, const KeyValue& v) { c->hid.per_detent = int(v.number); },
     [](const InputChoice& c) { return c.hid.per_detent > 0 ? num(c.hid.per_detent) : std::string(); }, 1, 1'000'000},
};

KeyProblem finish_hid(InputChoice* c) {
    HidConfig& h = c->hid;
    if (h.vid < 0 && h.pid < 0 && h.kind == HidKnobKind::automatic && h.path.empty())
        return {"vid", "missing: give vid/pid, usage or path"};
    if (h.kind == HidKnobKind::automatic && h.vid == kShuttleXpressVid && h.pid == kShuttleXpressPid)
        h.kind = HidKnobKind::shuttle;
    return {};
}

// ---- evdev (docs/input.md, "Kernel input devices") ----
const BackendKey kEvdevKeys[] = {
    {"device", KeyType::path, "the event node (`/dev/input/eventN`, better `/dev/input/by-id/...`); in a spec also bare: `evdev:PATH`",
     "/dev/input/event3", [](InputChoice* c, const KeyValue& v) { c->evdev.path = v.text; },
     [](const InputChoice& c) { return c.evdev.path; }, 0, 0, nullptr, "such as /dev/input/by-id/...-event-mouse"},
    {"name", KeyType::text, "or a part of the device's name (`PowerMate`): the first device whose name has it",
     "PowerMate", [](InputChoice* c, const KeyValue& v) { c->evdev.name = v.text; },
     [](const InputChoice& c) { return c.evdev.name; }},
    {"grab", KeyType::flag, "1 (default): EVIOCGRAB, so nothing else reacts to the knob; 0: share it", "0",
     [](InputChoice* c, const KeyValue& v) { c->evdev.grab = v.flag; },
     [](const InputChoice& c) { return std::string(c.evdev.grab ? "" : "0"); }},
};

KeyProblem finish_evdev(InputChoice* c) {
    if (!c->evdev.path.empty() && !c->evdev.name.empty()) return {"name", "give either device or name, not both"};
    if (c->evdev.path.empty() && c->evdev.name.empty())
        return {"device", "missing: give device (a path) or name (part of the device's name)"};
    return {};
}

// ---- mock (docs/mock-format.md) ----
const BackendKey kMockKeys[] = {
    {"file", KeyType::file, "the mock script; in a spec bare and whole: `mock:FILE` (',' and '=' are part of the name)",
     "knob.txt", [](InputChoice* c, const KeyValue& v) { c->mock_file = v.text; },
     [](const InputChoice& c) { return c.mock_file; }},
};

KeyProblem finish_mock(InputChoice* c) {
    if (c->mock_file.empty()) return {"file", "missing (the mock script)"};
    return {};
}

template <const char* Name>
InputChoice defaults_of() {
    InputChoice c;
    c.backend = Name;
    return c;
}
constexpr char kGpio[] = "gpio", kHid[] = "hid", kEvdev[] = "evdev", kMock[] = "mock";

const BackendTable kTables[] = {
    {kGpio, kGpioKeys, nullptr, false, "chip", defaults_of<kGpio>, finish_gpio},
    {kHid, kHidKeys, nullptr, false, "path|vid|pid|usage", defaults_of<kHid>, finish_hid},
    {kEvdev, kEvdevKeys, "device", false, "device|name", defaults_of<kEvdev>, finish_evdev},
    {kMock, kMockKeys, "file", true, "file", defaults_of<kMock>, finish_mock},
};

// "4, 2 or 1" from "4|2|1".
std::string word_list(const char* words) {
    std::string s(words), out;
    size_t i = 0;
    while (true) {
        const size_t j = s.find('|', i);
        const std::string w = s.substr(i, j == std::string::npos ? std::string::npos : j - i);
        if (!out.empty()) out += j == std::string::npos ? " or " : ", ";
        out += w;
        if (j == std::string::npos) return out;
        i = j + 1;
    }
}

bool is_word(const char* words, const std::string& w) {
    const std::string s = std::string("|") + words + "|";
    return !w.empty() && w.find('|') == std::string::npos && s.find("|" + w + "|") != std::string::npos;
}

bool parse_int(const std::string& text, int base, int64_t* out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, base);
    if (errno != 0 || *end != '\0') return false;
    *out = v;
    return true;
}

} // namespace

std::span<const BackendTable> backend_tables() { return kTables; }

const BackendTable* find_backend_table(std::string_view backend) {
    for (const BackendTable& t : kTables)
        if (backend == t.backend) return &t;
    return nullptr;
}

const BackendKey* find_backend_key(const BackendTable& table, std::string_view name) {
    for (const BackendKey& k : table.keys)
        if (name == k.name) return &k;
    return nullptr;
}

std::string backend_key_list(const BackendTable& table) {
    std::string s;
    for (const BackendKey& k : table.keys) s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}

std::string key_allowed(const BackendKey& key) {
    std::string s;
    switch (key.type) {
    case KeyType::text: s = "must be non-empty without ','"; break;
    case KeyType::file: s = "must not be empty"; break;
    case KeyType::path: s = "must be an absolute path"; break;
    case KeyType::line: s = "must be a line name (non-empty, without ',') or a line offset in [0, 1023]"; break;
    case KeyType::integer:
        if (key.words) s = "must be " + word_list(key.words);
        else if (key.hex) s = "must be in [" + hex4(key.min) + ", " + hex4(key.max) + "]";
        else s = "must be in [" + num(key.min) + ", " + num(key.max) + "]";
        break;
    case KeyType::word: s = "must be " + word_list(key.words); break;
    case KeyType::flag: s = "must be 0 or 1"; break;
    }
    return key.hint ? s + " " + key.hint : s;
}

bool apply_key_value(const BackendKey& key, const KeyValue& value, InputChoice* choice, std::string* reason) {
    bool ok = true;
    int64_t offset = 0;
    switch (key.type) {
    case KeyType::text: ok = !value.text.empty() && value.text.find(',') == std::string::npos; break;
    case KeyType::file: ok = !value.text.empty(); break;
    case KeyType::path: ok = !value.text.empty() && value.text[0] == '/' && value.text.find(',') == std::string::npos; break;
    case KeyType::line:
        ok = !value.text.empty() && value.text.find(',') == std::string::npos &&
             (!parse_int(value.text, 10, &offset) || (offset >= 0 && offset <= 1023));
        break;
    case KeyType::integer:
        ok = value.number >= key.min && value.number <= key.max && (!key.words || is_word(key.words, num(value.number)));
        break;
    case KeyType::word: ok = is_word(key.words, value.text); break;
    case KeyType::flag: break;
    }
    if (!ok) {
        *reason = key_allowed(key);
        return false;
    }
    key.set(choice, value);
    return true;
}

bool key_value_from_text(const BackendKey& key, const std::string& text, KeyValue* out, std::string* reason) {
    *out = KeyValue{};
    out->text = text;
    if (key.type == KeyType::integer && !parse_int(text, 0, &out->number)) {
        *reason = key_allowed(key);
        return false;
    }
    if (key.type == KeyType::flag) {
        if (text != "0" && text != "1") {
            *reason = key_allowed(key);
            return false;
        }
        out->flag = text == "1";
    }
    return true;
}

std::string input_spec_string(const InputChoice& choice) {
    const BackendTable* table = find_backend_table(choice.backend);
    if (!table) return choice.backend; // keyboard (and auto, none: the run loop's words)
    std::string spec = choice.backend + ":";
    std::string sep;
    for (const BackendKey& k : table->keys) {
        const std::string v = k.get(choice);
        if (v.empty()) continue;
        spec += sep + (table->bare_key && std::string_view(k.name) == table->bare_key ? v : k.name + ("=" + v));
        sep = ",";
    }
    return spec;
}

} // namespace pl
