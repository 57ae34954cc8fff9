// test_hid.cpp: the HID report-descriptor parser and the knob decoder for each knob type:
// the Surface Dial's published descriptor, a DIY radial controller with 15-bit dial, consumer
// volume knobs (bitfield and array styles) and the ShuttleXpress layout with its wrapping jog.
#include <gtest/gtest.h>

#include "input/hid_descriptor.h"

namespace pl {
namespace {

std::vector<uint8_t> hex(const std::string& s) {
    std::vector<uint8_t> out;
    std::string e;
    EXPECT_TRUE(parse_hex_bytes(s, &out, &e)) << e;
    return out;
}

HidReportLayout parse(const std::vector<uint8_t>& d) {
    HidReportLayout layout;
    std::string e;
    EXPECT_TRUE(parse_hid_descriptor(d.data(), d.size(), &layout, &e)) << e;
    return layout;
}

int sum_rotation(const std::vector<InputEvent>& ev) {
    int s = 0;
    for (const auto& e : ev)
        if (e.type == InputEventType::rotate) s += e.detents;
    return s;
}

const HidField* find_field(const HidReportLayout& l, uint32_t usage) {
    for (const auto& f : l.inputs)
        if (f.variable && f.usage == usage) return &f;
    return nullptr;
}

TEST(HidDescriptor, SurfaceDialLayout) {
    const auto d = builtin_hid_descriptor(HidKnobKind::radial);
    EXPECT_EQ(d.size(), 277u);
    const HidReportLayout l = parse(d);
    EXPECT_TRUE(l.uses_report_ids);
    EXPECT_EQ(l.bits_for(1), 64u); // button, touch, 6 pad, dial 16, X 16, Y 16, width 8
    EXPECT_FALSE(l.has_input_report(2)); // report 2 is feature only
    const HidField* dial = find_field(l, hid_usage(0x01, 0x37));
    ASSERT_NE(dial, nullptr);
    EXPECT_EQ(dial->report_id, 1);
    EXPECT_EQ(dial->bit_offset, 8u);
    EXPECT_EQ(dial->bit_size, 16u);
    EXPECT_TRUE(dial->relative);
    EXPECT_EQ(dial->logical_min, -32767);
    EXPECT_EQ(dial->logical_max, 32767);
    ASSERT_FALSE(dial->collections.empty());
    EXPECT_EQ(dial->collections.front(), hid_usage(0x01, 0x0E));
    const HidField* button = find_field(l, hid_usage(0x09, 0x01));
    ASSERT_NE(button, nullptr);
    EXPECT_EQ(button->bit_offset, 0u);
    const HidField* x = find_field(l, hid_usage(0x01, 0x30));
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->bit_offset, 24u);
}

TEST(HidKnob, SurfaceDialTurnsAndPresses) {
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(parse(builtin_hid_descriptor(HidKnobKind::radial)), HidKnobKind::automatic, 0, &e)) << e;
    EXPECT_EQ(dec.kind(), HidKnobKind::radial);
    EXPECT_EQ(dec.per_detent(), 100); // tenths of a degree, 10 degrees per detent
    std::vector<InputEvent> ev;
    auto report = [&](uint8_t buttons, int16_t dial) {
        const uint16_t u = uint16_t(dial);
        const std::vector<uint8_t> r = {0x01, buttons, uint8_t(u & 0xFF), uint8_t(u >> 8), 0, 0, 0, 0, 0};
        return dec.decode(r.data(), r.size(), 1, &ev);
    };
    ASSERT_TRUE(report(0, 60));
    EXPECT_EQ(sum_rotation(ev), 0); // 6 degrees: not yet a detent
    ASSERT_TRUE(report(0, 60));
    EXPECT_EQ(sum_rotation(ev), 1);  // 12 degrees: one, 2 degrees kept
    ASSERT_TRUE(report(0, -320));
    EXPECT_EQ(sum_rotation(ev), -2); // -32 degrees from the 2 kept: -30 -> three back (sum 1 - 3)
    ASSERT_TRUE(report(1, 0));
    EXPECT_TRUE(dec.pressed());
    ASSERT_TRUE(report(0, 0));
    EXPECT_FALSE(dec.pressed());
    // a report ID the device never sends, and a short report, are rejected and counted
    const std::vector<uint8_t> wrong_id = {0x05, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_FALSE(dec.decode(wrong_id.data(), wrong_id.size(), 1, &ev));
    const std::vector<uint8_t> short_report = {0x01, 0, 0x10};
    EXPECT_FALSE(dec.decode(short_report.data(), short_report.size(), 1, &ev));
    EXPECT_EQ(dec.counters().reports_rejected, 2u);
}

TEST(HidKnob, DiyRadialControllerWith15BitDial) {
    // Radial controller as the OpenDial project describes it: report 1, 1-bit button, 15-bit
    // relative dial, -3600..3600 tenths of a degree.
    const auto d = hex("05 01 09 0e a1 01 85 01 05 0d 09 21 a1 00 05 09 09 01 95 01 75 01 15 00 25 01 81 02 "
                       "05 01 09 37 95 01 75 0f 55 0f 65 14 36 f0 f1 46 10 0e 16 f0 f1 26 10 0e 81 06 c0 c0");
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(parse(d), HidKnobKind::radial, 0, &e)) << e;
    EXPECT_EQ(dec.per_detent(), 100);
    std::vector<InputEvent> ev;
    // dial -250 in 15 bits after the button bit: value << 1 | button
    const uint16_t v = uint16_t((uint16_t(int16_t(-250)) & 0x7FFF) << 1 | 1);
    const std::vector<uint8_t> r = {0x01, uint8_t(v & 0xFF), uint8_t(v >> 8)};
    ASSERT_TRUE(dec.decode(r.data(), r.size(), 7, &ev));
    EXPECT_EQ(sum_rotation(ev), -2);
    EXPECT_TRUE(dec.pressed());
    ASSERT_FALSE(ev.empty());
    EXPECT_EQ(ev.back().t_ns, 7);
}

TEST(HidKnob, ConsumerBitfieldKnob) {
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(parse(builtin_hid_descriptor(HidKnobKind::consumer)), HidKnobKind::automatic, 0, &e)) << e;
    EXPECT_EQ(dec.kind(), HidKnobKind::consumer);
    std::vector<InputEvent> ev;
    auto send = [&](uint8_t bits) {
        const std::vector<uint8_t> r = {0x02, bits};
        return dec.decode(r.data(), r.size(), 0, &ev);
    };
    // three clicks up (press+release reports), two down; a held Vol+ is one detent
    for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(send(0x01));
        ASSERT_TRUE(send(0x00));
    }
    ASSERT_TRUE(send(0x02));
    ASSERT_TRUE(send(0x00));
    ASSERT_TRUE(send(0x02));
    ASSERT_TRUE(send(0x02));
    ASSERT_TRUE(send(0x00));
    EXPECT_EQ(sum_rotation(ev), 1);
    ASSERT_TRUE(send(0x04)); // mute = press
    EXPECT_TRUE(dec.pressed());
    ASSERT_TRUE(send(0x00));
    EXPECT_FALSE(dec.pressed());
    ASSERT_TRUE(send(0x08)); // play/pause = press too
    EXPECT_TRUE(dec.pressed());
}

TEST(HidKnob, ConsumerArrayKnob) {
    // Consumer Control with one 16-bit array slot over usages 0..0x3ff (keyboard media keys style).
    const auto d = hex("05 0c 09 01 a1 01 15 00 26 ff 03 19 00 2a ff 03 75 10 95 01 81 00 c0");
    const HidReportLayout l = parse(d);
    ASSERT_EQ(l.inputs.size(), 1u);
    EXPECT_FALSE(l.inputs[0].variable);
    EXPECT_EQ(l.inputs[0].usages.size(), 0x400u);
    EXPECT_FALSE(l.uses_report_ids);
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(l, HidKnobKind::automatic, 0, &e)) << e;
    EXPECT_EQ(dec.kind(), HidKnobKind::consumer);
    std::vector<InputEvent> ev;
    for (int usage : {0xE9, 0x00, 0xE9, 0x00, 0xEA, 0x00, 0xE9, 0x00}) {
        const std::vector<uint8_t> r = {uint8_t(usage & 0xFF), uint8_t(usage >> 8)};
        ASSERT_TRUE(dec.decode(r.data(), r.size(), 0, &ev));
    }
    EXPECT_EQ(sum_rotation(ev), 2);
    EXPECT_EQ(ev.size(), 4u);
    const std::vector<uint8_t> mute = {0xE2, 0x00};
    ASSERT_TRUE(dec.decode(mute.data(), mute.size(), 0, &ev));
    EXPECT_TRUE(dec.pressed());
}

TEST(HidKnob, ShuttleJogWrapsAndButtonsPress) {
    const HidReportLayout l = parse(builtin_hid_descriptor(HidKnobKind::shuttle));
    EXPECT_EQ(l.bits_for(0), 40u); // the ShuttleXpress's 5-byte report
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(l, HidKnobKind::shuttle, 0, &e)) << e;
    std::vector<InputEvent> ev;
    auto send = [&](int8_t ring, uint8_t jog, uint8_t b3, uint8_t b4) {
        const std::vector<uint8_t> r = {uint8_t(ring), jog, 0, b3, b4};
        return dec.decode(r.data(), r.size(), 0, &ev);
    };
    ASSERT_TRUE(send(0, 253, 0, 0)); // first report: a baseline only
    EXPECT_EQ(sum_rotation(ev), 0);
    ASSERT_TRUE(send(0, 254, 0, 0));
    ASSERT_TRUE(send(0, 255, 0, 0));
    ASSERT_TRUE(send(0, 0, 0, 0)); // wraps forwards
    ASSERT_TRUE(send(3, 2, 0, 0)); // two at once; the shuttle ring does not turn the knob
    EXPECT_EQ(sum_rotation(ev), 5);
    ASSERT_TRUE(send(0, 250, 0, 0)); // wraps backwards: 2 -> 250 is -8
    EXPECT_EQ(sum_rotation(ev), -3);
    ASSERT_TRUE(send(0, 250, 0x10, 0)); // button 1 of the Xpress (bit 4 of byte 3)
    EXPECT_TRUE(dec.pressed());
    ASSERT_TRUE(send(0, 250, 0, 0x01)); // button 5 (bit 0 of byte 4)
    EXPECT_TRUE(dec.pressed());
    ASSERT_TRUE(send(0, 250, 0, 0));
    EXPECT_FALSE(dec.pressed());
    dec.reset(); // reconnect: the jog byte may have moved while away; no jump is decoded
    ev.clear();
    ASSERT_TRUE(send(0, 100, 0, 0));
    EXPECT_EQ(sum_rotation(ev), 0);
}

TEST(HidKnob, ShuttleWithAVendorDescriptorUsesTheDocumentedLayout) {
    // Five vendor-defined bytes: nothing names the jog, so the documented layout is used.
    const auto d = hex("06 00 ff 09 01 a1 01 15 00 26 ff 00 75 08 95 05 09 01 81 02 c0");
    HidKnobDecoder dec;
    std::string e;
    ASSERT_TRUE(dec.configure(parse(d), HidKnobKind::shuttle, 0, &e)) << e;
    std::vector<InputEvent> ev;
    const std::vector<uint8_t> r1 = {0, 10, 0, 0, 0}, r2 = {0, 13, 0, 0, 0};
    ASSERT_TRUE(dec.decode(r1.data(), r1.size(), 0, &ev));
    ASSERT_TRUE(dec.decode(r2.data(), r2.size(), 0, &ev));
    EXPECT_EQ(sum_rotation(ev), 3);
}

TEST(HidDescriptor, Errors) {
    HidReportLayout l;
    std::string e;
    const auto truncated = hex("05 01 09 0e a1 01 26 ff");
    EXPECT_FALSE(parse_hid_descriptor(truncated.data(), truncated.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 6: item runs past the end of the descriptor");
    const auto extra_end = hex("05 01 09 37 75 08 95 01 81 06 c0");
    EXPECT_FALSE(parse_hid_descriptor(extra_end.data(), extra_end.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 10: End Collection without Collection");
    const auto pop = hex("b4");
    EXPECT_FALSE(parse_hid_descriptor(pop.data(), pop.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 0: Pop without Push");
    const auto no_inputs = hex("05 01 09 0e a1 01 c0");
    EXPECT_FALSE(parse_hid_descriptor(no_inputs.data(), no_inputs.size(), &l, &e));
    const auto big_size = hex("75 21");
    EXPECT_FALSE(parse_hid_descriptor(big_size.data(), big_size.size(), &l, &e));
    EXPECT_NE(e.find("report size"), std::string::npos);
    // a keyboard is no knob
    const auto keyboard = hex("05 01 09 06 a1 01 05 07 19 e0 29 e7 15 00 25 01 75 01 95 08 81 02 c0");
    ASSERT_TRUE(parse_hid_descriptor(keyboard.data(), keyboard.size(), &l, &e)) << e;
    HidKnobDecoder dec;
    EXPECT_FALSE(dec.configure(l, HidKnobKind::automatic, 0, &e));
    EXPECT_NE(e.find("no Dial"), std::string::npos);
}

// Two findings of fuzz_hid: a 14-byte descriptor that asked for a gigabyte of fields, and an
// absolute Dial whose logical range (2^32 values) wrapped to 0 and divided by zero.
TEST(HidDescriptor, CapsFieldsAndRejectsAZeroRangeCounter) {
    HidReportLayout l;
    std::string e;
    const auto huge_array = hex("05 09 19 00 2a ff ff 75 08 96 00 10 81 00");
    EXPECT_FALSE(parse_hid_descriptor(huge_array.data(), huge_array.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 12: more than 65536 array usages in all");
    const auto many = hex("05 09 09 01 75 01 96 00 10 81 02 81 02");
    EXPECT_FALSE(parse_hid_descriptor(many.data(), many.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 11: more than 4096 input fields");

    const auto wrapping_range = hex("05 09 1b 00 00 00 00 2b ff ff ff ff 75 01 95 01 81 00"); // 2^32 usages
    EXPECT_FALSE(parse_hid_descriptor(wrapping_range.data(), wrapping_range.size(), &l, &e));
    EXPECT_EQ(e, "hid descriptor byte 16: usage range too large");

    const auto full_range = hex("05 01 09 0e a1 01 09 37 17 00 00 00 80 27 ff ff ff 7f 75 20 95 01 81 02 c0");
    ASSERT_TRUE(parse_hid_descriptor(full_range.data(), full_range.size(), &l, &e)) << e;
    HidKnobDecoder dec;
    ASSERT_TRUE(dec.configure(l, HidKnobKind::radial, 0, &e)) << e; // 2^32 values is a fine counter
    std::vector<InputEvent> ev;
    const uint8_t r1[] = {0xff, 0xff, 0xff, 0x7f}, r2[] = {0x02, 0x00, 0x00, 0x80};
    dec.decode(r1, sizeof r1, 0, &ev);
    dec.decode(r2, sizeof r2, 1, &ev);
    EXPECT_EQ(sum_rotation(ev), 3); // INT32_MAX to INT32_MIN + 2: three steps across the wrap

    const auto one_value = hex("05 01 09 0e a1 01 09 37 15 05 25 05 75 08 95 01 81 02 c0");
    ASSERT_TRUE(parse_hid_descriptor(one_value.data(), one_value.size(), &l, &e)) << e;
    EXPECT_FALSE(dec.configure(l, HidKnobKind::radial, 0, &e));
    EXPECT_EQ(e, "hid descriptor: the Dial's logical range 5..5 is too small for a position counter");
}

TEST(HidDescriptor, PushPopAndExtendedUsages) {
    // Push/Pop restores report size; a 4-byte usage carries its own page.
    const auto d = hex("05 09 75 01 95 01 15 00 25 01 a4 75 08 0b 37 00 01 00 15 81 25 7f 81 06 b4 09 01 81 02");
    const HidReportLayout l = parse(d);
    ASSERT_EQ(l.inputs.size(), 2u);
    EXPECT_EQ(l.inputs[0].usage, hid_usage(0x01, 0x37));
    EXPECT_EQ(l.inputs[0].bit_size, 8u);
    EXPECT_EQ(l.inputs[1].usage, hid_usage(0x09, 0x01));
    EXPECT_EQ(l.inputs[1].bit_size, 1u);
    EXPECT_EQ(l.inputs[1].bit_offset, 8u);
    int32_t v = 0;
    const uint8_t payload[] = {0xFE, 0x01};
    ASSERT_TRUE(hid_field_value(l.inputs[0], payload, 2, &v));
    EXPECT_EQ(v, -2);
    ASSERT_TRUE(hid_field_value(l.inputs[1], payload, 2, &v));
    EXPECT_EQ(v, 1);
}

TEST(HexBytes, BadToken) {
    std::vector<uint8_t> out;
    std::string e;
    EXPECT_FALSE(parse_hex_bytes("01 zz", &out, &e));
    EXPECT_EQ(e, "bad hex byte 'zz'");
    EXPECT_FALSE(parse_hex_bytes("123", &out, &e));
}

} // namespace
} // namespace pl
