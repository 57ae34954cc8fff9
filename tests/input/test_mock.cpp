// test_mock.cpp: the mock backend on a simulated clock: time mapping, raw gpio lines through
// the quadrature decoder, hid reports through the HID decoder, evdev lines, hot-plug in the
// middle of a turn (no spurious steps), long press, and parse errors with line numbers.
#include <gtest/gtest.h>

#include <fstream>

#include "input/input.h"
#include "input/mock_script.h"

namespace pl {
namespace {

constexpr int64_t kSec = 1'000'000'000;

std::string write_script(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

std::unique_ptr<InputBackend> open_script(const std::string& name, const std::string& text, int64_t origin = 0) {
    InputOptions o;
    o.time_origin_ns = origin;
    std::string e;
    auto b = open_input("mock:" + write_script(name, text), o, &e);
    EXPECT_TRUE(b) << e;
    return b;
}

std::vector<InputEvent> run_all(InputBackend* b, int64_t until) {
    std::vector<InputEvent> ev;
    // step along the deadlines like the run loop does with a simulated clock
    for (int guard = 0; guard < 100000; ++guard) {
        const int64_t d = b->next_deadline_ns();
        if (d < 0 || d > until) break;
        b->dispatch(d, &ev);
    }
    b->dispatch(until, &ev);
    return ev;
}

int sum(const std::vector<InputEvent>& ev) {
    int s = 0;
    for (const auto& e : ev)
        if (e.type == InputEventType::rotate) s += e.detents;
    return s;
}

TEST(Mock, TimesMapOntoTheRunClock) {
    auto b = open_script("times.txt", "# shorthand\n0.50 turn 3\n0.50 turn -2\n1.00 press\n1.20 release\n", 10 * kSec);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->fd(), -1);
    EXPECT_EQ(b->next_deadline_ns(), 10 * kSec + kSec / 2);
    std::vector<InputEvent> ev;
    b->dispatch(10 * kSec + kSec / 2 - 1, &ev);
    EXPECT_TRUE(ev.empty());
    b->dispatch(10 * kSec + kSec / 2, &ev);
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0].detents, 3);
    EXPECT_EQ(ev[1].detents, -2);
    EXPECT_EQ(ev[0].t_ns, 10 * kSec + kSec / 2);
    EXPECT_FALSE(b->finished());
    b->dispatch(20 * kSec, &ev);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[2].type, InputEventType::press);
    EXPECT_EQ(ev[3].type, InputEventType::release);
    EXPECT_EQ(ev[3].t_ns, 11 * kSec + kSec / 5);
    EXPECT_TRUE(b->finished());
    EXPECT_EQ(b->next_deadline_ns(), -1);
}

TEST(Mock, LongPressIsTimedOnTheSameClock) {
    auto b = open_script("long.txt", "1.0 press\n2.5 release\n");
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), 3 * kSec);
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[1].type, InputEventType::long_press);
    EXPECT_EQ(ev[1].t_ns, kSec + 800'000'000);
}

// Clockwise detents from rest 11 as raw line levels: 11 -> 01 -> 00 -> 10 -> 11.
std::string gpio_detents(double* t, int n, int dir, double dt = 0.001) {
    static const char* cw[4][2] = {{"A", "0"}, {"B", "0"}, {"A", "1"}, {"B", "1"}};
    static const char* ccw[4][2] = {{"B", "0"}, {"A", "0"}, {"B", "1"}, {"A", "1"}};
    std::string s;
    char buf[64];
    for (int k = 0; k < n; ++k)
        for (const auto& e : dir > 0 ? cw : ccw) {
            *t += dt;
            std::snprintf(buf, sizeof buf, "%.6f gpio %s %s\n", *t, e[0], e[1]);
            s += buf;
        }
    return s;
}

TEST(Mock, RawGpioGoesThroughTheQuadratureDecoderWithBounce) {
    std::string s = "device encoder steps=4 rest=11 debounce_us=2000\n";
    double t = 0;
    s += gpio_detents(&t, 3, +1);
    // a bouncing A edge: 1 -> 0 -> 1 -> 0 then the rest of the detent, counter-clockwise
    s += "0.100 gpio B 0\n0.1001 gpio B 1\n0.1002 gpio B 0\n0.101 gpio A 0\n0.102 gpio B 1\n0.103 gpio A 1\n";
    // button with chatter
    s += "0.200 gpio SW 0\n0.2002 gpio SW 1\n0.2004 gpio SW 0\n0.400 gpio SW 1\n";
    auto b = open_script("gpio.txt", s);
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec);
    EXPECT_EQ(sum(ev), 3 - 1);
    int presses = 0, releases = 0;
    for (const auto& e : ev) {
        presses += e.type == InputEventType::press;
        releases += e.type == InputEventType::release;
    }
    EXPECT_EQ(presses, 1);
    EXPECT_EQ(releases, 1);
    EXPECT_GE(b->health().bounces_rejected, 3u);
    EXPECT_EQ(b->health().invalid_transitions, 0u);
}

TEST(Mock, HotPlugMidTurnMakesNoSpuriousSteps) {
    std::string s = "device encoder steps=4 rest=11\n";
    double t = 0;
    s += gpio_detents(&t, 2, +1);             // 2 detents while connected
    s += "0.100 gpio A 0\n0.101 gpio B 0\n";  // half a detent...
    s += "0.110 unplug\n";
    s += "0.120 gpio A 1\n0.121 gpio B 1\n";  // ...finished while unplugged (unseen)
    s += gpio_detents(&t, 0, +1);
    t = 0.200;
    s += gpio_detents(&t, 1, -1);             // a whole detent back while unplugged
    s += "0.300 gpio A 0\n";                  // a quarter into the next one...
    s += "0.310 plug\n";                      // ...when it comes back
    s += "0.320 gpio B 0\n0.321 gpio A 1\n0.322 gpio B 1\n"; // the rest of that detent: not counted
    t = 0.400;
    s += gpio_detents(&t, 3, +1);             // 3 whole detents after the return
    auto b = open_script("hotplug.txt", s);
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec);
    int rot_before = 0, rot_after = 0, lost = 0, connected = 0;
    bool after = false;
    for (const auto& e : ev) {
        if (e.type == InputEventType::lost) ++lost;
        if (e.type == InputEventType::connected) {
            ++connected;
            after = true;
        }
        if (e.type == InputEventType::rotate) {
            EXPECT_GT(e.detents, 0) << "no step backwards was ever made while connected";
            (after ? rot_after : rot_before) += e.detents;
        }
    }
    EXPECT_EQ(lost, 1);
    EXPECT_EQ(connected, 1);
    EXPECT_EQ(rot_before, 2);
    EXPECT_EQ(rot_after, 3);
    EXPECT_EQ(b->health().reconnects, 1u);
    EXPECT_EQ(b->health().invalid_transitions, 0u);
}

TEST(Mock, UnplugReleasesAHeldButton) {
    auto b = open_script("unplug_press.txt", "0.1 press\n0.2 unplug\n0.3 release\n0.4 plug\n0.5 turn 1\n");
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec);
    ASSERT_EQ(ev.size(), 5u);
    EXPECT_EQ(ev[0].type, InputEventType::press);
    EXPECT_EQ(ev[1].type, InputEventType::release);
    EXPECT_EQ(ev[2].type, InputEventType::lost);
    EXPECT_EQ(ev[3].type, InputEventType::connected);
    EXPECT_EQ(ev[4].type, InputEventType::rotate);
}

TEST(Mock, HidReportsGoThroughTheHidDecoder) {
    auto b = open_script("hid.txt",
                         "device hid radial\n"
                         "0.1 hid 01 00 64 00 00 00 00 00 00\n"   // +100 = one detent
                         "0.2 hid 01 01 38 ff 00 00 00 00 00\n"   // -200 and button down
                         "0.3 hid 01 00 00 00 00 00 00 00 00\n"
                         "0.4 hid 07 00\n");                      // no such report: rejected
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[1].detents, -2);
    EXPECT_EQ(ev[2].type, InputEventType::press);
    EXPECT_EQ(ev[3].type, InputEventType::release);
    EXPECT_EQ(b->health().reports_rejected, 1u);
}

TEST(Mock, HidDescriptorLinesAndShuttleUnplug) {
    auto b = open_script("shuttle.txt",
                         "device hid shuttle\n"
                         "0.1 hid 00 10 00 00 00\n0.2 hid 00 12 00 00 00\n"
                         "0.3 unplug\n0.4 plug\n"
                         "0.5 hid 00 80 00 00 00\n"  // the jog moved while away: baseline only
                         "0.6 hid 00 7f 00 00 00\n");
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec);
    EXPECT_EQ(sum(ev), 2 - 1);
    auto c = open_script("custom.txt",
                         "hid-descriptor 05 0c 09 01 a1 01 15 00 25 01 75 01 95 02\n"
                         "hid-descriptor 09 e9 09 ea 81 02 95 06 81 03 c0\n"
                         "device hid auto\n"
                         "0.1 hid 01\n0.2 hid 00\n0.3 hid 01\n0.4 hid 00\n");
    ASSERT_TRUE(c);
    EXPECT_EQ(sum(run_all(c.get(), kSec)), 2);
}

TEST(Mock, EvdevLines) {
    auto b = open_script("evdev.txt",
                         "0.1 evdev REL_DIAL 2\n0.1 evdev SYN_REPORT\n"
                         "0.2 evdev BTN_0 1\n0.2 evdev SYN_REPORT 0\n"
                         "0.3 evdev KEY_VOLUMEDOWN 1\n0.3 evdev SYN_REPORT\n");
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), kSec / 2); // before the long press would be due
    ASSERT_EQ(ev.size(), 3u);
    EXPECT_EQ(ev[0].detents, 2);
    EXPECT_EQ(ev[1].type, InputEventType::press);
    EXPECT_EQ(ev[2].detents, -1);
}

TEST(Mock, TheExampleInDocsMockFormat) {
    // Keep in step with the example at the end of docs/mock-format.md.
    auto b = open_script("doc_example.txt",
                         "# a visitor: three detents, a bouncing half turn back, a press, a pulled cable\n"
                         "device encoder steps=4 rest=11 debounce_us=2000\n"
                         "0.50 turn 3\n"
                         "1.000 gpio B 0     # counter-clockwise from 11: B first\n"
                         "1.0002 gpio B 1    # bounce\n"
                         "1.0004 gpio B 0\n"
                         "1.010 gpio A 0\n"
                         "1.020 gpio B 1\n"
                         "1.030 gpio A 1     # back at 11: one detent counter-clockwise\n"
                         "2.00 press\n"
                         "2.30 release\n"
                         "3.0 unplug\n"
                         "4.0 plug\n"
                         "4.5 turn -2\n");
    ASSERT_TRUE(b);
    const auto ev = run_all(b.get(), 5 * kSec);
    std::string kinds;
    for (const auto& e : ev) kinds += std::string(input_event_name(e.type)) + (e.type == InputEventType::rotate ? std::to_string(e.detents) : "") + " ";
    EXPECT_EQ(kinds, "rotate3 rotate-1 press release lost connected rotate-2 ");
}

TEST(MockScript, ErrorsNameTheLine) {
    struct Case {
        const char* text;
        const char* error;
    };
    const Case cases[] = {
        {"0.5 turn 1\n0.4 turn 1\n", "s.txt:2: time 0.4 is before the previous line's time"},
        {"# c\n\nabc turn 1\n", "s.txt:3: 'abc' is not a time in seconds (e.g. 0.50)"},
        {"1.0 spin 3\n", "s.txt:1: unknown event 'spin' (turn, press, release, gpio, hid, evdev, unplug, plug)"},
        {"1.0 turn\n", "s.txt:1: 'turn' needs a non-zero detent count, e.g. 'turn 3' or 'turn -2'"},
        {"1.0 turn 0\n", "s.txt:1: 'turn' needs a non-zero detent count, e.g. 'turn 3' or 'turn -2'"},
        {"1.0 gpio C 1\n", "s.txt:1: gpio line 'C' must be A, B or SW"},
        {"1.0 gpio A 2\n", "s.txt:1: gpio level '2' must be 0 or 1"},
        {"1.0 hid 01 02\n", "s.txt:1: 'hid' report before any 'device hid' or 'hid-descriptor' line"},
        {"device hid radial\n1.0 hid 01 zz\n", "s.txt:2: bad hex byte 'zz'"},
        {"1.0 unplug\n2.0 unplug\n", "s.txt:2: 'unplug' while already unplugged"},
        {"1.0 plug\n", "s.txt:1: 'plug' while already plugged in"},
        {"1.0 press\ndevice encoder steps=4\n", "s.txt:2: 'device' must come before the first timed line"},
        {"device encoder steps=3\n", "s.txt:1: key 'steps': '3' must be 4, 2 or 1 (edges per detent)"},
        {"device encoder wobble=1\n", "s.txt:1: unknown encoder key 'wobble'"},
        {"device hid knob\n", "s.txt:1: unknown hid knob 'knob'"},
        {"1.0 evdev REL_FOO 1\n", "s.txt:1: unknown evdev code 'REL_FOO'"},
        {"1.0 evdev REL_DIAL\n", "s.txt:1: 'evdev REL_DIAL' needs a value"},
        {"1.0 press now\n", "s.txt:1: 'press' takes no arguments"},
        {"1.0\n", "s.txt:1: missing event after the time"},
    };
    for (const Case& c : cases) {
        MockScript s;
        std::string e;
        EXPECT_FALSE(parse_mock_script(c.text, "s.txt", &s, &e)) << c.text;
        EXPECT_EQ(e, c.error) << c.text;
    }
}

TEST(MockScript, OpenInputFailsOnABadScript) {
    InputOptions o;
    std::string e;
    const std::string path = write_script("bad.txt", "0.1 turn 1\n0.2 twist\n");
    EXPECT_EQ(open_input("mock:" + path, o, &e), nullptr);
    EXPECT_EQ(e, path + ":2: unknown event 'twist' (turn, press, release, gpio, hid, evdev, unplug, plug)");
    EXPECT_EQ(open_input("mock:/nonexistent/x.txt", o, &e), nullptr);
    EXPECT_EQ(e, "/nonexistent/x.txt: cannot open mock script");
    // a descriptor that is no knob
    const std::string kb = write_script("kb.txt", "hid-descriptor 05 01 09 06 a1 01 05 07 19 e0 29 e7 15 00 25 01 75 01 95 08 81 02 c0\n");
    EXPECT_EQ(open_input("mock:" + kb, o, &e), nullptr);
    EXPECT_NE(e.find("no Dial"), std::string::npos) << e;
}

TEST(Keyboard, ArrowsAndSpace) {
    InputOptions o;
    std::string e;
    auto b = open_input("keyboard", o, &e);
    ASSERT_TRUE(b) << e;
    b->feed_keys({{KeyEvent::right, true, 1}, {KeyEvent::right, false, 2}, {KeyEvent::up, true, 3},
                  {KeyEvent::left, true, 4}, {KeyEvent::space, true, 5}, {KeyEvent::space, true, 6},
                  {KeyEvent::space, false, 7}, {KeyEvent::escape, true, 8}});
    std::vector<InputEvent> ev;
    b->dispatch(10, &ev);
    ASSERT_EQ(ev.size(), 5u);
    EXPECT_EQ(ev[0].detents, 1);
    EXPECT_EQ(ev[1].detents, 1);
    EXPECT_EQ(ev[2].detents, -1);
    EXPECT_EQ(ev[3].type, InputEventType::press);
    EXPECT_EQ(ev[4].type, InputEventType::release);
    EXPECT_EQ(ev[4].t_ns, 7);
}

} // namespace
} // namespace pl
