// fuzz_hid.cpp: libFuzzer target for the HID report-descriptor parser and the knob decoder.
// Input layout: byte 0 = descriptor length N (0..255), byte 1 = knob kind and per_detent, then
// N descriptor bytes, then reports, each one length byte followed by that many bytes (the last
// report takes what is left). Properties: never crashes; errors name the byte offset; a parsed
// layout's fields can be read from any payload without reading past it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "input/hid_descriptor.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) return 0;
    const size_t desc_len = data[0] < size - 2 ? data[0] : size - 2;
    const pl::HidKnobKind kind = static_cast<pl::HidKnobKind>(data[1] & 3);
    const int per_detent = (data[1] >> 2) & 0x1f; // 0 = automatic
    const uint8_t* desc = data + 2;
    pl::HidReportLayout layout;
    std::string error;
    if (!pl::parse_hid_descriptor(desc, desc_len, &layout, &error)) {
        if (error.compare(0, 20, "hid descriptor byte ") != 0 || error.find('\n') != std::string::npos)
            pl::fuzz::fail("descriptor error does not name the byte offset", error);
        return 0;
    }
    // Split the rest into reports.
    std::vector<std::vector<uint8_t>> reports;
    for (size_t at = 2 + desc_len; at < size;) {
        const size_t n = data[at] < size - at - 1 ? data[at] : size - at - 1;
        reports.emplace_back(data + at + 1, data + at + 1 + n);
        at += 1 + n;
    }
    // Every field read from every report, on exactly-sized copies so ASan sees an overread.
    for (const auto& r : reports) {
        const std::vector<uint8_t> payload(r.begin(), r.end());
        for (const pl::HidField& f : layout.inputs) {
            int32_t value = 0;
            (void)pl::hid_field_value(f, payload.data(), payload.size(), &value);
        }
    }
    pl::HidKnobDecoder decoder;
    if (!decoder.configure(layout, kind, per_detent, &error)) return 0;
    (void)decoder.describe();
    std::vector<pl::InputEvent> events;
    int64_t t = 0;
    for (const auto& r : reports) {
        const std::vector<uint8_t> report(r.begin(), r.end());
        (void)decoder.decode(report.data(), report.size(), t, &events);
        t += 1'000'000;
    }
    for (const pl::InputEvent& e : events)
        if (e.type == pl::InputEventType::rotate && e.detents == 0) pl::fuzz::fail("rotate event of 0 detents", "");
    decoder.reset();
    return 0;
}
