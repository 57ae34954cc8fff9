// test_spec.cpp: spec-string parsing and each backend's settings, including the errors.
#include <gtest/gtest.h>

#include "input/backend_config.h"

namespace pl {
namespace {

InputSpec spec(const std::string& s) {
    InputSpec out;
    std::string e;
    EXPECT_TRUE(parse_input_spec(s, &out, &e)) << e;
    return out;
}

TEST(InputSpec, Gpio) {
    GpioConfig c;
    std::string e;
    ASSERT_TRUE(parse_gpio_config(spec("gpio:chip=gpio-sim.0-node0,a=ENC_A,b=ENC_B,sw=ENC_SW,steps=2,rest=00,"
                                       "debounce_us=3000,sw_active=high"),
                                  InputOptions{}, &c, &e)) << e;
    EXPECT_EQ(c.chip, "gpio-sim.0-node0");
    EXPECT_EQ(c.a, "ENC_A");
    EXPECT_EQ(c.sw, "ENC_SW");
    EXPECT_TRUE(c.encoder.has_button);
    EXPECT_EQ(c.encoder.quadrature.edges_per_detent, 2);
    EXPECT_EQ(c.encoder.quadrature.rest_state, 0);
    EXPECT_EQ(c.encoder.debounce_ns, 3'000'000);
    EXPECT_FALSE(c.encoder.button_active_low);
    ASSERT_TRUE(parse_gpio_config(spec("gpio:chip=/dev/gpiochip0,a=17,b=18"), InputOptions{}, &c, &e)) << e;
    EXPECT_FALSE(c.encoder.has_button);
    EXPECT_EQ(c.encoder.quadrature.edges_per_detent, 4);
    EXPECT_EQ(c.encoder.quadrature.rest_state, 3);
    EXPECT_TRUE(c.encoder.button_active_low);

    EXPECT_FALSE(parse_gpio_config(spec("gpio:chip=x,a=1"), InputOptions{}, &c, &e));
    EXPECT_EQ(e, "gpio spec: key 'b': missing (the encoder's B line)");
    EXPECT_FALSE(parse_gpio_config(spec("gpio:chip=x,a=1,b=2,steps=3"), InputOptions{}, &c, &e));
    EXPECT_EQ(e, "gpio spec: key 'steps': '3' must be 4, 2 or 1 (edges per detent)");
    EXPECT_FALSE(parse_gpio_config(spec("gpio:chip=x,a=1,b=2,colour=red"), InputOptions{}, &c, &e));
    EXPECT_NE(e.find("unknown key 'colour'"), std::string::npos);
    EXPECT_FALSE(parse_gpio_config(spec("gpio:chip=x,a=1,b=2,debounce_us=-1"), InputOptions{}, &c, &e));
    ASSERT_TRUE(parse_gpio_config(spec("gpio:chip=x,a=1,b=2,bias=pull-up"), InputOptions{}, &c, &e)) << e;
    EXPECT_EQ(c.bias, GpioBias::pull_up);
    EXPECT_FALSE(parse_gpio_config(spec("gpio:chip=x,a=1,b=2,bias=strong"), InputOptions{}, &c, &e));
    EXPECT_EQ(e, "gpio spec: key 'bias': 'strong' must be pull-up, pull-down, disable or as-is");
}

TEST(InputSpec, Hid) {
    HidConfig c;
    std::string e;
    ASSERT_TRUE(parse_hid_config(spec("hid:vid=0x045e,pid=0x091b"), &c, &e)) << e;
    EXPECT_EQ(c.vid, 0x045e);
    EXPECT_EQ(c.pid, 0x091b);
    EXPECT_EQ(c.kind, HidKnobKind::automatic);
    ASSERT_TRUE(parse_hid_config(spec("hid:vid=0x0b33,pid=0x0020"), &c, &e)) << e;
    EXPECT_EQ(c.kind, HidKnobKind::shuttle);
    ASSERT_TRUE(parse_hid_config(spec("hid:usage=consumer,per_detent=2"), &c, &e)) << e;
    EXPECT_EQ(c.kind, HidKnobKind::consumer);
    EXPECT_EQ(c.per_detent, 2);
    ASSERT_TRUE(parse_hid_config(spec("hid:path=/dev/hidraw3"), &c, &e)) << e;
    EXPECT_EQ(c.path, "/dev/hidraw3");
    EXPECT_FALSE(parse_hid_config(spec("hid:usage=joystick"), &c, &e));
    EXPECT_EQ(e, "hid spec: key 'usage': 'joystick' must be radial, consumer or shuttle");
    EXPECT_FALSE(parse_hid_config(spec("hid:vid=0x10000"), &c, &e));
    EXPECT_FALSE(parse_hid_config(spec("hid"), &c, &e));
    EXPECT_EQ(e, "hid spec: key 'vid': missing: give vid/pid, usage or path");
}

TEST(InputSpec, EvdevAndGeneral) {
    EvdevConfig c;
    std::string e;
    ASSERT_TRUE(parse_evdev_config(spec("evdev:/dev/input/event3"), &c, &e)) << e;
    EXPECT_EQ(c.path, "/dev/input/event3");
    ASSERT_TRUE(parse_evdev_config(spec("evdev:name=PowerMate"), &c, &e)) << e;
    EXPECT_EQ(c.name, "PowerMate");
    EXPECT_FALSE(parse_evdev_config(spec("evdev"), &c, &e));

    InputSpec s;
    EXPECT_FALSE(parse_input_spec("gpio:a=1,,b=2", &s, &e));
    EXPECT_FALSE(parse_input_spec("gpio:a=1,a=2", &s, &e));
    EXPECT_EQ(e, "input spec 'gpio:a=1,a=2': key 'a' given twice");
    EXPECT_FALSE(parse_input_spec(":x", &s, &e));
    ASSERT_TRUE(parse_input_spec("mock:/tmp/a,b=c.txt", &s, &e));
    EXPECT_EQ(s.arg, "/tmp/a,b=c.txt");

    InputOptions o;
    EXPECT_EQ(open_input("joystick:1", o, &e), nullptr);
    EXPECT_EQ(e, "input spec 'joystick:1': unknown backend 'joystick' (gpio, hid, evdev, keyboard, mock)");
    EXPECT_EQ(open_input("keyboard:fast", o, &e), nullptr);
    EXPECT_EQ(open_input("mock", o, &e), nullptr);
    // devices absent here: opening fails with a message, never crashes
    EXPECT_EQ(open_input("gpio:chip=no-such-chip,a=0,b=1", o, &e), nullptr);
    EXPECT_FALSE(e.empty());
    EXPECT_EQ(open_input("evdev:/dev/input/event999", o, &e), nullptr);
    EXPECT_FALSE(e.empty());
    EXPECT_EQ(open_input("hid:vid=0x1234,pid=0x5678", o, &e), nullptr);
    EXPECT_FALSE(e.empty());
    o.reopen_interval_ms = 5000;
    EXPECT_EQ(open_input("keyboard", o, &e), nullptr);
    EXPECT_EQ(e, "input: reopen interval must be 1..1000 ms");
}

TEST(InputEvent, Names) {
    EXPECT_STREQ(input_event_name(InputEventType::rotate), "rotate");
    EXPECT_STREQ(input_event_name(InputEventType::long_press), "long_press");
    EXPECT_STREQ(input_event_name(InputEventType::lost), "lost");
}

} // namespace
} // namespace pl
