// test_evdev.cpp: evdev translation from constructed input_event fields: the rotary-encoder
// driver (REL_X and ABS_X with rollover), the PowerMate (REL_DIAL + BTN_0), volume-key knobs,
// SYN_DROPPED, long press and device loss.
#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <string>
#include <tuple>

#include "input/evdev_translate.h"

namespace pl {
namespace {


void feed(EvdevTranslator* tr, std::initializer_list<std::tuple<uint16_t, uint16_t, int32_t>> evs, int64_t t,
          std::vector<InputEvent>* out) {
    for (const auto& [type, code, value] : evs) tr->feed(type, code, value, t, out);
    tr->feed(EV_SYN, SYN_REPORT, 0, t, out);
}

TEST(Evdev, NoMatchErrorSaysWhatEachNodeWas) {
    EXPECT_EQ(evdev_no_match_error("rotary", {}), "evdev: no /dev/input/event* device");
    EXPECT_EQ(evdev_no_match_error("", {"/dev/input/event3: No such file or directory"}),
              "evdev: /dev/input/event3: No such file or directory");
    EXPECT_EQ(evdev_no_match_error("rotary", {"/dev/input/event0 'Power Button'", "/dev/input/event1: Permission denied"}),
              "evdev: no input device whose name contains 'rotary' (saw /dev/input/event0 'Power Button', "
              "/dev/input/event1: Permission denied)");
    EXPECT_EQ(evdev_no_match_error("", {"/dev/input/event0: not an evdev device", "/dev/input/event1: Permission denied"}),
              "evdev: no usable input device (saw /dev/input/event0: not an evdev device, /dev/input/event1: "
              "Permission denied)");
    std::vector<std::string> many;
    for (int i = 0; i < 9; ++i) many.push_back("/dev/input/event" + std::to_string(i) + " 'kbd'");
    const std::string e = evdev_no_match_error("knob", many);
    EXPECT_NE(e.find("event5 'kbd', and 3 more)"), std::string::npos) << e;
    EXPECT_EQ(e.find("event6"), std::string::npos) << e;
}

TEST(Evdev, PowerMateDialAndButton) {
    EvdevTranslator tr;
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_REL, REL_DIAL, 1}}, 100, &ev);
    feed(&tr, {{EV_REL, REL_DIAL, -3}}, 200, &ev);
    feed(&tr, {{EV_KEY, BTN_0, 1}}, 300, &ev);
    feed(&tr, {{EV_KEY, BTN_0, 0}}, 400, &ev);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[0].type, InputEventType::rotate);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[0].t_ns, 100);
    EXPECT_EQ(ev[1].detents, -3);
    EXPECT_EQ(ev[2].type, InputEventType::press);
    EXPECT_EQ(ev[2].t_ns, 300);
    EXPECT_EQ(ev[3].type, InputEventType::release);
}

TEST(Evdev, RotaryEncoderRelX) {
    EvdevTranslator tr;
    std::vector<InputEvent> ev;
    for (int k = 0; k < 5; ++k) feed(&tr, {{EV_REL, REL_X, 1}}, k, &ev);
    feed(&tr, {{EV_REL, REL_X, -1}}, 9, &ev);
    int sum = 0;
    for (const auto& e : ev) sum += e.detents;
    EXPECT_EQ(sum, 4);
    EXPECT_EQ(ev.size(), 6u);
}

TEST(Evdev, RotaryEncoderAbsWithRollover) {
    EvdevTranslator tr(800'000'000, EvdevAxisRange{true, 0, 23});
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_ABS, ABS_X, 22}}, 1, &ev); // baseline
    feed(&tr, {{EV_ABS, ABS_X, 23}}, 2, &ev);
    feed(&tr, {{EV_ABS, ABS_X, 0}}, 3, &ev);  // rolled over forwards
    feed(&tr, {{EV_ABS, ABS_X, 23}}, 4, &ev); // and back
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[1].detents, 1);
    EXPECT_EQ(ev[2].detents, -1);
}

TEST(Evdev, VolumeKeysAreDetentsAndMuteIsThePress) {
    EvdevTranslator tr;
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_KEY, KEY_VOLUMEUP, 1}}, 1, &ev);
    feed(&tr, {{EV_KEY, KEY_VOLUMEUP, 2}}, 2, &ev); // autorepeat: no detent
    feed(&tr, {{EV_KEY, KEY_VOLUMEUP, 0}}, 3, &ev);
    feed(&tr, {{EV_KEY, KEY_VOLUMEDOWN, 1}, {EV_KEY, KEY_VOLUMEDOWN, 0}}, 4, &ev);
    feed(&tr, {{EV_KEY, KEY_MUTE, 1}}, 5, &ev);
    feed(&tr, {{EV_KEY, KEY_MUTE, 0}}, 6, &ev);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[1].detents, -1);
    EXPECT_EQ(ev[2].type, InputEventType::press);
    EXPECT_EQ(ev[3].type, InputEventType::release);
}

TEST(Evdev, SynDroppedDiscardsThePartialFrame) {
    EvdevTranslator tr;
    std::vector<InputEvent> ev;
    tr.feed(EV_REL, REL_DIAL, 5, 1, &ev);
    tr.feed(EV_SYN, SYN_DROPPED, 0, 1, &ev);
    // libevdev's replay after the drop: the button is down now
    feed(&tr, {{EV_KEY, BTN_0, 1}}, 2, &ev);
    feed(&tr, {{EV_REL, REL_DIAL, 1}}, 3, &ev);
    EXPECT_EQ(tr.lost_events(), 1u);
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0].type, InputEventType::press);
    EXPECT_EQ(ev[1].detents, 1);
}

TEST(Evdev, LongPressAndLoss) {
    EvdevTranslator tr(500);
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_KEY, BTN_0, 1}}, 1000, &ev);
    EXPECT_EQ(tr.next_deadline(), 1500);
    tr.poll(1600, &ev);
    tr.lose(2000, &ev); // unplugged while held: released
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[1].type, InputEventType::long_press);
    EXPECT_EQ(ev[2].type, InputEventType::release);
    EXPECT_EQ(ev[2].t_ns, 2000);
    EXPECT_FALSE(tr.pressed());
}

TEST(Evdev, ShuttleJogCounterThroughTheKernel) {
    // hid-input passes the ShuttleXpress jog byte on as REL_DIAL values 0..255.
    EvdevTranslator tr(800'000'000, {}, true);
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_REL, REL_DIAL, 254}}, 1, &ev); // baseline
    feed(&tr, {{EV_REL, REL_DIAL, 255}, {EV_REL, REL_WHEEL, 3}}, 2, &ev);
    feed(&tr, {{EV_REL, REL_DIAL, 1}}, 3, &ev);
    feed(&tr, {{EV_REL, REL_DIAL, 250}}, 4, &ev);
    feed(&tr, {{EV_KEY, BTN_5, 1}}, 5, &ev);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[1].detents, 2);
    EXPECT_EQ(ev[2].detents, -7);
    EXPECT_EQ(ev[3].type, InputEventType::press);
}

TEST(Evdev, UnrelatedEventsAndEmptyFrames) {
    EvdevTranslator tr;
    std::vector<InputEvent> ev;
    feed(&tr, {{EV_MSC, MSC_SCAN, 42}, {EV_KEY, KEY_A, 1}, {EV_REL, REL_Y, 3}}, 1, &ev);
    EXPECT_TRUE(ev.empty());
    EXPECT_EQ(tr.frames_ignored(), 1u);
}

} // namespace
} // namespace pl
