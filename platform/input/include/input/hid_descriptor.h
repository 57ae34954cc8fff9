// hid_descriptor.h: a HID report-descriptor parser (items, usage pages, report IDs, report
// size/count, logical min/max, relative vs absolute, arrays) and the knob decoder that turns
// input reports into InputEvents using the parsed field layout. Pure: no hidapi, no I/O.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "input/input_event.h"

namespace pl {

// A usage as page << 16 | id, as the HID spec writes extended usages.
constexpr uint32_t hid_usage(uint16_t page, uint16_t id) { return uint32_t(page) << 16 | id; }

// One element of an Input main item: report_count elements become report_count fields.
struct HidField {
    uint8_t report_id = 0;    // 0: the device uses no report IDs
    uint32_t bit_offset = 0;  // from the start of the report payload (after the ID byte)
    uint32_t bit_size = 0;
    int32_t logical_min = 0;
    int32_t logical_max = 0;
    bool constant = false;    // padding
    bool variable = false;    // false: an array (value selects a usage)
    bool relative = false;
    uint32_t usage = 0;               // variable fields
    std::vector<uint32_t> usages;     // array fields: usages[value - logical_min]
    std::vector<uint32_t> collections; // usages of the enclosing collections, outermost first
    int unit_exponent = 0;
    uint32_t unit = 0;
};

struct HidReportLayout {
    std::vector<HidField> inputs;
    bool uses_report_ids = false;
    std::vector<std::pair<uint8_t, uint32_t>> input_bits; // report id -> payload bits
    uint32_t bits_for(uint8_t report_id) const;
    bool has_input_report(uint8_t report_id) const;
};

// Parses a report descriptor. Errors name the byte offset: "hid descriptor byte 12: ...".
bool parse_hid_descriptor(const uint8_t* data, size_t size, HidReportLayout* out, std::string* error);
// Reads a field's value from a payload (report without its ID byte); sign-extends when
// logical_min < 0. False if the payload is too short.
bool hid_field_value(const HidField& field, const uint8_t* payload, size_t size, int32_t* value);

enum class HidKnobKind { automatic, radial, consumer, shuttle };
const char* hid_knob_kind_name(HidKnobKind kind);
bool parse_hid_knob_kind(const std::string& text, HidKnobKind* out);

// USB IDs of the Contour ShuttleXpress (its jog byte is a wrapping counter).
constexpr uint16_t kShuttleXpressVid = 0x0b33;
constexpr uint16_t kShuttleXpressPid = 0x0020;

struct HidKnobCounters {
    uint64_t reports_rejected = 0;
};

// Decodes knob reports. Rotation: the Dial (0x01:0x37; relative: summed, `per_detent` units per
// detent; absolute or ShuttleXpress: a wrapping counter, differences taken modulo its range), or
// Consumer Volume Increment/Decrement (0x0C:0xE9/0xEA, one detent per assertion edge). Press:
// Button 1 (radial), any button (shuttle), Mute 0xE2 or Play/Pause 0xCD (consumer).
class HidKnobDecoder {
public:
    // per_detent 0: automatic (a radial Dial with logical range >= 3600 is taken as tenths of a
    // degree, Windows' convention, and 100 units = 10 degrees make one detent; otherwise 1).
    bool configure(const HidReportLayout& layout, HidKnobKind kind, int per_detent, std::string* error);
    // One report as hidraw/hidapi deliver it: the ID byte first when the device uses IDs.
    // Returns false (and counts it) when the report matches no input report of the layout.
    bool decode(const uint8_t* report, size_t size, int64_t t_ns, std::vector<InputEvent>* out);
    // Device lost: forget counter baselines and partial detents; returns whether the button was
    // held (the caller releases it).
    void reset();
    bool pressed() const { return pressed_; }
    HidKnobKind kind() const { return kind_; }
    int per_detent() const { return per_detent_; }
    const HidKnobCounters& counters() const { return counters_; }
    std::string describe() const; // one line for the log: kind, fields, report ids

private:
    HidReportLayout layout_;
    HidKnobKind kind_ = HidKnobKind::automatic;
    int dial_ = -1;            // index into layout_.inputs, -1 none
    bool dial_is_counter_ = false;
    int64_t counter_range_ = 0; // values a wrapping counter takes (>= 2)
    std::vector<uint32_t> press_usages_;
    bool any_button_presses_ = false;
    int per_detent_ = 1;
    bool have_counter_ = false;
    int32_t last_counter_ = 0;
    int64_t accum_ = 0;
    bool inc_down_ = false, dec_down_ = false;
    bool pressed_ = false;
    HidKnobCounters counters_;
};

// Descriptors for tests, the mock (`device hid radial|consumer|shuttle`) and the hwsim uhid driver:
//  radial: the Surface Dial's Bluetooth descriptor (277 bytes, as published in
//          WOA-Project/documentation_surface_dial); report: 01 BB DD DD XX XX YY YY WW
//          (BB bit0 button; DDDD dial, signed little-endian).
//  consumer: a constructed knob: report ID 2, bits Vol+ Vol- Mute Play/Pause; report: 02 BB.
//  shuttle: constructed from the ShuttleXpress's documented 5-byte report (no ID): ring int8,
//           jog uint8 counter, pad, 13 button bits (the Xpress uses buttons 5..9), 3 pad bits.
std::vector<uint8_t> builtin_hid_descriptor(HidKnobKind kind);

// "05 01 09 0e" -> bytes. False on a bad token (names it in *error).
bool parse_hex_bytes(const std::string& text, std::vector<uint8_t>* out, std::string* error);

} // namespace pl
