// mock_script.h: the mock input script (docs/mock-format.md): timed low-level events that go
// into the same decoders as the real backends. Parsing is pure; errors read "FILE:LINE: reason".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "input/hid_descriptor.h"
#include "input/quadrature.h"

namespace pl {

struct MockStep {
    enum Kind { turn, press, release, gpio, hid, evdev, unplug, plug };
    Kind kind = turn;
    int64_t t_ns = 0;          // script time
    int source_line = 0;
    int value = 0;             // turn: detents; gpio: level; evdev: value
    EncoderLine line = EncoderLine::a; // gpio
    uint16_t ev_type = 0, ev_code = 0; // evdev
    std::vector<uint8_t> bytes;        // hid report
};

struct MockScript {
    std::string file;
    EncoderConfig encoder;              // `device encoder ...` (defaults as the gpio backend)
    bool has_hid = false;
    std::vector<uint8_t> hid_descriptor; // `device hid KIND` or `hid-descriptor HEX...`
    HidKnobKind hid_kind = HidKnobKind::automatic;
    int hid_per_detent = 0;
    bool has_evdev_abs_x = false;       // `device evdev abs_x=MIN..MAX`
    int32_t abs_min = 0, abs_max = 0;
    std::vector<MockStep> steps;
};

bool parse_mock_script(const std::string& text, const std::string& file_name, MockScript* out, std::string* error);
bool load_mock_script(const std::string& path, MockScript* out, std::string* error);

// evdev names the mock accepts ("REL_DIAL", "KEY_VOLUMEUP", "SYN_REPORT", ...).
bool evdev_code_from_name(const std::string& name, uint16_t* type, uint16_t* code);

} // namespace pl
