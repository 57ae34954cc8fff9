// mock_script.cpp: parses mock input scripts; every error names FILE:LINE.
#include "input/mock_script.h"

#include <linux/input-event-codes.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "input/backend_config.h"

namespace pl {

bool evdev_code_from_name(const std::string& name, uint16_t* type, uint16_t* code) {
    struct Name {
        const char* name;
        uint16_t type, code;
    };
    static const Name names[] = {
        {"REL_X", EV_REL, REL_X},           {"REL_DIAL", EV_REL, REL_DIAL},
        {"REL_WHEEL", EV_REL, REL_WHEEL},   {"ABS_X", EV_ABS, ABS_X},
        {"BTN_0", EV_KEY, BTN_0},           {"BTN_LEFT", EV_KEY, BTN_LEFT},
        {"KEY_VOLUMEUP", EV_KEY, KEY_VOLUMEUP}, {"KEY_VOLUMEDOWN", EV_KEY, KEY_VOLUMEDOWN},
        {"KEY_MUTE", EV_KEY, KEY_MUTE},     {"KEY_PLAYPAUSE", EV_KEY, KEY_PLAYPAUSE},
        {"SYN_REPORT", EV_SYN, SYN_REPORT}, {"SYN_DROPPED", EV_SYN, SYN_DROPPED},
    };
    for (const Name& n : names)
        if (name == n.name) {
            *type = n.type;
            *code = n.code;
            return true;
        }
    return false;
}

namespace {

std::vector<std::string> split_words(const std::string& s) {
    std::vector<std::string> words;
    std::istringstream in(s);
    std::string w;
    while (in >> w) words.push_back(w);
    return words;
}

bool parse_seconds(const std::string& text, int64_t* ns) {
    // digits [. digits]: parsed exactly, no floating point rounding surprises
    size_t i = 0;
    int64_t whole = 0;
    if (text.empty()) return false;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
        whole = whole * 10 + (text[i] - '0');
        if (whole > 1'000'000'000) return false;
        ++i;
    }
    if (i == 0) return false;
    int64_t frac = 0, scale = 1'000'000'000;
    if (i < text.size() && text[i] == '.') {
        ++i;
        size_t digits = 0;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
            if (digits < 9) {
                scale /= 10;
                frac += (text[i] - '0') * scale;
            }
            ++digits;
            ++i;
        }
    }
    if (i != text.size()) return false;
    *ns = whole * 1'000'000'000 + frac;
    return true;
}

bool parse_long(const std::string& text, long min, long max, long* out) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0 || v < min || v > max) return false;
    *out = v;
    return true;
}

} // namespace

bool parse_mock_script(const std::string& text, const std::string& file_name, MockScript* out, std::string* error) {
    *out = MockScript{};
    out->file = file_name;
    out->encoder.has_button = true; // the mock always has an SW line
    std::istringstream in(text);
    std::string raw;
    int line_no = 0;
    int64_t last_t = 0;
    bool seen_step = false;
    bool plugged = true;
    bool descriptor_lines = false;
    int hid_line = 0; // the first 'device hid' or 'hid-descriptor' line, named by descriptor errors
    auto fail = [&](const std::string& why) {
        *error = file_name + ":" + std::to_string(line_no) + ": " + why;
        return false;
    };
    while (std::getline(in, raw)) {
        ++line_no;
        const size_t hash = raw.find('#');
        const std::vector<std::string> w = split_words(hash == std::string::npos ? raw : raw.substr(0, hash));
        if (w.empty()) continue;
        if (w[0] == "device" || w[0] == "hid-descriptor") {
            if (seen_step) return fail("'" + w[0] + "' must come before the first timed line");
            if (w[0] == "hid-descriptor") {
                std::string hex;
                for (size_t k = 1; k < w.size(); ++k) hex += w[k] + " ";
                std::string e;
                if (!parse_hex_bytes(hex, &out->hid_descriptor, &e)) return fail(e);
                out->has_hid = true;
                descriptor_lines = true;
                if (hid_line == 0) hid_line = line_no;
                continue;
            }
            if (w.size() < 2) return fail("'device' needs a kind: encoder, hid or evdev");
            if (w[1] == "encoder") {
                for (size_t k = 2; k < w.size(); ++k) {
                    const size_t eq = w[k].find('=');
                    if (eq == std::string::npos) return fail("'" + w[k] + "' is not key=value");
                    bool known = false;
                    std::string e;
                    if (!apply_encoder_option(w[k].substr(0, eq), w[k].substr(eq + 1), &out->encoder, &known, &e))
                        return fail(e);
                    if (!known) return fail("unknown encoder key '" + w[k].substr(0, eq) + "'");
                }
                out->encoder.has_button = true;
            } else if (w[1] == "hid") {
                if (w.size() < 3) return fail("'device hid' needs radial, consumer, shuttle or auto");
                if (!parse_hid_knob_kind(w[2], &out->hid_kind)) return fail("unknown hid knob '" + w[2] + "'");
                if (out->hid_kind != HidKnobKind::automatic) {
                    if (descriptor_lines) return fail("'device hid " + w[2] + "' and hid-descriptor lines exclude each other");
                    out->hid_descriptor = builtin_hid_descriptor(out->hid_kind);
                }
                for (size_t k = 3; k < w.size(); ++k) {
                    long v = 0;
                    if (w[k].rfind("per_detent=", 0) != 0 || !parse_long(w[k].substr(11), 1, 1'000'000, &v))
                        return fail("'" + w[k] + "': expected per_detent=N");
                    out->hid_per_detent = int(v);
                }
                out->has_hid = true;
                if (hid_line == 0) hid_line = line_no;
            } else if (w[1] == "evdev") {
                for (size_t k = 2; k < w.size(); ++k) {
                    const std::string& opt = w[k];
                    const size_t dots = opt.find("..");
                    long lo = 0, hi = 0;
                    if (opt.rfind("abs_x=", 0) != 0 || dots == std::string::npos ||
                        !parse_long(opt.substr(6, dots - 6), -1'000'000, 1'000'000, &lo) ||
                        !parse_long(opt.substr(dots + 2), -1'000'000, 1'000'000, &hi) || hi <= lo)
                        return fail("'" + opt + "': expected abs_x=MIN..MAX");
                    out->has_evdev_abs_x = true;
                    out->abs_min = int32_t(lo);
                    out->abs_max = int32_t(hi);
                }
            } else {
                return fail("unknown device kind '" + w[1] + "' (encoder, hid, evdev)");
            }
            continue;
        }
        MockStep step;
        step.source_line = line_no;
        if (!parse_seconds(w[0], &step.t_ns)) return fail("'" + w[0] + "' is not a time in seconds (e.g. 0.50)");
        if (step.t_ns < last_t) return fail("time " + w[0] + " is before the previous line's time");
        last_t = step.t_ns;
        if (w.size() < 2) return fail("missing event after the time");
        const std::string& ev = w[1];
        const size_t nargs = w.size() - 2;
        long v = 0;
        if (ev == "turn") {
            if (nargs != 1 || !parse_long(w[2], -100000, 100000, &v) || v == 0)
                return fail("'turn' needs a non-zero detent count, e.g. 'turn 3' or 'turn -2'");
            step.kind = MockStep::turn;
            step.value = int(v);
        } else if (ev == "press" || ev == "release" || ev == "unplug" || ev == "plug") {
            if (nargs != 0) return fail("'" + ev + "' takes no arguments");
            step.kind = ev == "press" ? MockStep::press : ev == "release" ? MockStep::release
                      : ev == "unplug" ? MockStep::unplug : MockStep::plug;
            if (step.kind == MockStep::unplug) {
                if (!plugged) return fail("'unplug' while already unplugged");
                plugged = false;
            } else if (step.kind == MockStep::plug) {
                if (plugged) return fail("'plug' while already plugged in");
                plugged = true;
            }
        } else if (ev == "gpio") {
            if (nargs != 2) return fail("'gpio' needs a line and a level, e.g. 'gpio A 1'");
            if (w[2] == "A") step.line = EncoderLine::a;
            else if (w[2] == "B") step.line = EncoderLine::b;
            else if (w[2] == "SW") step.line = EncoderLine::sw;
            else return fail("gpio line '" + w[2] + "' must be A, B or SW");
            if (w[3] != "0" && w[3] != "1") return fail("gpio level '" + w[3] + "' must be 0 or 1");
            step.kind = MockStep::gpio;
            step.value = w[3] == "1";
        } else if (ev == "hid") {
            if (!out->has_hid) return fail("'hid' report before any 'device hid' or 'hid-descriptor' line");
            if (nargs == 0) return fail("'hid' needs report bytes in hex, e.g. 'hid 01 ff 00'");
            std::string hex;
            for (size_t k = 2; k < w.size(); ++k) hex += w[k] + " ";
            std::string e;
            if (!parse_hex_bytes(hex, &step.bytes, &e)) return fail(e);
            step.kind = MockStep::hid;
        } else if (ev == "evdev") {
            if (nargs < 1 || nargs > 2) return fail("'evdev' needs a code and a value, e.g. 'evdev REL_DIAL 1'");
            if (!evdev_code_from_name(w[2], &step.ev_type, &step.ev_code))
                return fail("unknown evdev code '" + w[2] + "'");
            if (nargs == 2 && !parse_long(w[3], -1'000'000, 1'000'000, &v))
                return fail("evdev value '" + w[3] + "' is not an integer");
            if (nargs == 1 && step.ev_type != EV_SYN) return fail("'evdev " + w[2] + "' needs a value");
            step.kind = MockStep::evdev;
            step.value = int(v);
        } else {
            return fail("unknown event '" + ev + "' (turn, press, release, gpio, hid, evdev, unplug, plug)");
        }
        seen_step = true;
        out->steps.push_back(std::move(step));
    }
    if (out->has_hid && out->hid_descriptor.empty())
        return fail("'device hid auto' needs hid-descriptor lines");
    if (out->has_hid) {
        // The descriptor is checked here, as the backend will use it, so that its error names
        // the line that gave it (the backend only knows the file).
        HidReportLayout layout;
        HidKnobDecoder decoder;
        std::string e;
        line_no = hid_line;
        if (!parse_hid_descriptor(out->hid_descriptor.data(), out->hid_descriptor.size(), &layout, &e) ||
            !decoder.configure(layout, out->hid_kind, out->hid_per_detent, &e))
            return fail(e);
    }
    return true;
}

bool load_mock_script(const std::string& path, MockScript* out, std::string* error) {
    std::ifstream f(path);
    if (!f) {
        *error = path + ": cannot open mock script";
        return false;
    }
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_mock_script(ss.str(), path, out, error);
}

} // namespace pl
