// test_devices.cpp: `panolight devices` and `--input auto` on a fake tree laid out like / (sysfs
// attributes, HID report descriptors and device nodes as plain files, sysfs links as symlinks),
// with a probe that answers for the GPIO ioctls and for which nodes open; and the real probe on
// this machine's own /.
#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>
#include "display/drm_list.h"
#include "input/device_list.h"
#include "input/hid_descriptor.h"

namespace pl {
namespace {
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}
void link(const fs::path& target, const fs::path& at) {
    fs::create_directories(at.parent_path());
    fs::create_symlink(target, at);
}
std::string bytes(const std::vector<uint8_t>& v) { return std::string(v.begin(), v.end()); }

class FakeTree : public ::testing::Test {
protected:
    fs::path root;
    std::map<std::string, std::string> refuse; // node -> why it does not open
    void SetUp() override {
        root = fs::temp_directory_path() / ("pl_devices_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root);
        const fs::path hid = root / "sys/devices/usb1/1-1/0003:045E:091B.0001";
        write(hid / "uevent", "DRIVER=hid-generic\nHID_ID=0005:0000045E:0000091B\nHID_NAME=Surface Dial System Multi Axis\n");
        write(hid / "report_descriptor", bytes(builtin_hid_descriptor(HidKnobKind::radial)));
        link(hid, root / "sys/class/hidraw/hidraw0/device");
        // Its evdev side: the kernel's hid-input device, the same physical device.
        write(hid / "input/input5/name", "Surface Dial System Multi Axis\n");
        write(hid / "input/input5/capabilities/rel", "80\n"); // REL_DIAL
        write(hid / "input/input5/id/vendor", "045e\n");
        write(hid / "input/input5/id/product", "091b\n");
        link(hid, hid / "input/input5/device");
        link(hid / "input/input5", root / "sys/class/input/event0/device");
        // A keyboard's media keys: a consumer control, and it does not open.
        const fs::path kb = root / "sys/devices/usb1/1-2/0003:046D:C52B.0002";
        write(kb / "uevent", "HID_ID=0003:0000046D:0000C52B\nHID_NAME=Logitech USB Receiver\n");
        write(kb / "report_descriptor", bytes(builtin_hid_descriptor(HidKnobKind::consumer)));
        link(kb, root / "sys/class/hidraw/hidraw1/device");
        // A PowerMate (REL_DIAL), a mouse (not a knob), a rotary-encoder overlay (REL_X only).
        auto input = [&](const std::string& ev, const std::string& name, const std::string& rel, const std::string& key) {
            const fs::path d = root / "sys/devices/platform" / ev / "input";
            write(d / "name", name + "\n");
            write(d / "capabilities/rel", rel + "\n");
            write(d / "capabilities/key", key + "\n");
            write(d / "id/vendor", "077d\n");
            write(d / "id/product", "0410\n");
            link(d, root / "sys/class/input" / ev / "device");
            write(root / "dev/input" / ev, "");
        };
        input("event1", "Griffin PowerMate", "80", "0");
        input("event2", "USB Optical Mouse", "103", "0");
        input("event3", "rotary@4", "1", "0");
        input("event4", "Volume Knob", "0", "c000000000000 0"); // KEY_VOLUMEDOWN, KEY_VOLUMEUP
        write(root / "dev/input/event0", "");
        write(root / "dev/hidraw0", "");
        write(root / "dev/hidraw1", "");
        write(root / "dev/gpiochip0", "");
        write(root / "dev/gpiochip1", "");
        // DRM: one card, two connectors, a by-path link, a render node (not a card).
        const fs::path card = root / "sys/devices/pci0000:00/0000:00:02.0/drm/card0";
        link(root / "sys/bus/pci/drivers/bochs-drm", card.parent_path().parent_path() / "driver");
        link(card.parent_path().parent_path(), card / "device");
        link(card, root / "sys/class/drm/card0");
        write(root / "sys/class/drm/card0-Virtual-1/status", "connected\n");
        write(root / "sys/class/drm/card0-Virtual-1/modes", "1024x768\n800x600\n800x600\n640x480\n");
        write(root / "sys/class/drm/card0-HDMI-A-1/status", "disconnected\n");
        write(root / "sys/class/drm/card0-HDMI-A-1/modes", "");
        write(root / "sys/class/drm/renderD128/dev", "226:128\n");
        link("../card0", root / "dev/dri/by-path/pci-0000:00:02.0-card");
        write(root / "dev/dri/card0", "");
    }
    void TearDown() override { fs::remove_all(root); }

    DeviceProbe probe() {
        DeviceProbe p;
        p.access = [this](const std::string& path) {
            const std::string node = path.substr(root.string().size());
            return refuse.count(node) ? refuse[node] : std::string();
        };
        p.gpio_chip = [this](const std::string& path, GpioChipInfo* out, std::string* why) {
            if (path == (root / "dev/gpiochip1").string()) {
                *why = "permission denied";
                return false;
            }
            out->name = "gpiochip0";
            out->label = "gpio-sim.0-node0";
            out->lines = {{0, "ENC_A", "", false}, {1, "ENC_B", "", false}, {2, "ENC_SW", "", false},
                          {3, "", "", false}, {4, "LED", "leds", true}};
            return true;
        };
        p.bits_per_long = 64;
        return p;
    }
};

TEST_F(FakeTree, HidrawWithVidPidAndTheKnobKindOfItsDescriptor) {
    refuse["/dev/hidraw1"] = "permission denied (...)";
    const std::vector<FoundDevice> hid = list_hidraw(root.string(), probe());
    ASSERT_EQ(hid.size(), 2u);
    EXPECT_EQ(hid[0].node, "/dev/hidraw0");
    EXPECT_EQ(hid[0].id, "045e:091b");
    EXPECT_EQ(hid[0].name, "Surface Dial System Multi Axis");
    EXPECT_EQ(hid[0].rank, KnobRank::hid_radial);
    EXPECT_EQ(hid[0].spec, "hid:vid=0x045e,pid=0x091b,usage=radial");
    EXPECT_EQ(hid[0].access, "");
    EXPECT_EQ(hid[1].rank, KnobRank::hid_consumer);
    EXPECT_EQ(hid[1].spec, "hid:vid=0x046d,pid=0xc52b,usage=consumer");
    EXPECT_EQ(hid[1].access, "permission denied (...)");
}

TEST_F(FakeTree, EvdevWithRotaryAxesOnly) {
    const std::vector<FoundDevice> all = list_input_devices(root.string(), probe());
    std::vector<FoundDevice> ev;
    for (const FoundDevice& d : all)
        if (d.kind == "evdev") ev.push_back(d);
    ASSERT_EQ(ev.size(), 4u); // no mouse
    EXPECT_EQ(ev[0].node, "/dev/input/event0");
    EXPECT_EQ(ev[0].same_as, "/dev/hidraw0"); // the Dial's own evdev side
    EXPECT_EQ(ev[1].name, "Griffin PowerMate");
    EXPECT_EQ(ev[1].rank, KnobRank::evdev_dial);
    EXPECT_EQ(ev[1].spec, "evdev:name=Griffin PowerMate");
    EXPECT_EQ(ev[1].same_as, "");
    EXPECT_EQ(ev[2].node, "/dev/input/event3");
    EXPECT_EQ(ev[2].rank, KnobRank::evdev_rotary);
    EXPECT_EQ(ev[3].rank, KnobRank::evdev_volume);
    // A 32-bit kernel prints its bitmaps in 32-bit words.
    DeviceProbe p32 = probe();
    p32.bits_per_long = 32;
    write(root / "sys/devices/platform/event4/input/capabilities/key", "c0000 0 0 0\n");
    const std::vector<FoundDevice> ev32 = list_evdev_knobs(root.string(), p32);
    ASSERT_EQ(ev32.size(), 4u);
    EXPECT_EQ(ev32[3].rank, KnobRank::evdev_volume);
}

TEST_F(FakeTree, GpioChipsWithLabelsLineNamesAndASpec) {
    const std::vector<FoundDevice> gpio = list_gpio_chips(root.string(), probe());
    ASSERT_EQ(gpio.size(), 2u);
    EXPECT_EQ(gpio[0].name, "gpio-sim.0-node0");
    EXPECT_EQ(gpio[0].rank, KnobRank::gpio_encoder);
    EXPECT_EQ(gpio[0].spec, "gpio:chip=gpio-sim.0-node0,a=ENC_A,b=ENC_B,sw=ENC_SW");
    ASSERT_FALSE(gpio[0].details.empty());
    EXPECT_NE(gpio[0].details[0].find("4 LED [in use by 'leds']"), std::string::npos) << gpio[0].details[0];
    EXPECT_EQ(gpio[1].access, "permission denied");
    EXPECT_EQ(gpio[1].rank, KnobRank::none);
}

// The Surface Dial of the fake tree, as `--input hid:vid=0x045e,pid=0x091b,usage=radial` reads it.
InputChoice dial_choice() {
    InputChoice d = bare_input_choice("hid");
    d.hid.vid = 0x045e;
    d.hid.pid = 0x091b;
    d.hid.kind = HidKnobKind::radial;
    return d;
}

TEST_F(FakeTree, AutoTakesTheBestKnobAndSaysWhy) {
    const AutoChoice c = choose_auto_input(list_input_devices(root.string(), probe()));
    EXPECT_EQ(c.choice, dial_choice());
    EXPECT_EQ(input_spec_string(c.choice), "hid:vid=0x045e,pid=0x091b,usage=radial"); // the spec it names
    EXPECT_NE(c.message.find("input auto: took hid:vid=0x045e,pid=0x091b,usage=radial, /dev/hidraw0"), std::string::npos)
        << c.message;
    EXPECT_NE(c.message.find("of 6 knobs, a HID radial controller ranks before a dial (REL_DIAL)"), std::string::npos)
        << c.message;
    EXPECT_NE(c.message.find("Griffin PowerMate"), std::string::npos);
    EXPECT_EQ(c.message.find('\n'), std::string::npos);
    std::printf("%s\n", c.message.c_str());
    // The Dial refused: the PowerMate is next; the Dial is said to be unusable.
    refuse["/dev/hidraw0"] = "permission denied";
    const AutoChoice c2 = choose_auto_input(list_input_devices(root.string(), probe()));
    InputChoice powermate = bare_input_choice("evdev");
    powermate.evdev.name = "Griffin PowerMate";
    EXPECT_EQ(c2.choice, powermate);
    EXPECT_EQ(input_spec_string(c2.choice), "evdev:name=Griffin PowerMate");
    EXPECT_NE(c2.message.find("permission denied"), std::string::npos) << c2.message;
}

TEST_F(FakeTree, AutoWithExactlyOneKnob) {
    fs::remove_all(root / "sys/class/input");
    fs::remove_all(root / "dev/gpiochip0");
    fs::remove_all(root / "dev/gpiochip1");
    fs::remove_all(root / "sys/class/hidraw/hidraw1");
    const AutoChoice c = choose_auto_input(list_input_devices(root.string(), probe()));
    EXPECT_EQ(c.choice, dial_choice());
    EXPECT_NE(c.message.find(": the only knob found"), std::string::npos) << c.message;
    refuse["/dev/hidraw0"] = "in use";
    const AutoChoice none = choose_auto_input(list_input_devices(root.string(), probe()));
    EXPECT_EQ(none.choice, InputChoice());
    EXPECT_NE(none.message.find("no knob can be opened: /dev/hidraw0"), std::string::npos) << none.message;
    fs::remove_all(root / "sys/class/hidraw");
    const AutoChoice empty = choose_auto_input(list_input_devices(root.string(), probe()));
    EXPECT_EQ(empty.choice, InputChoice());
    EXPECT_NE(empty.message.find("no knob found"), std::string::npos);
}

TEST_F(FakeTree, DrmCardsConnectorsModesAndByPath) {
    const std::vector<DrmCardInfo> cards = list_drm_cards(root.string(), [](const std::string&) { return std::string(); });
    ASSERT_EQ(cards.size(), 1u);
    const DrmCardInfo& c = cards[0];
    EXPECT_EQ(c.node, "/dev/dri/card0");
    EXPECT_EQ(c.driver, "bochs-drm");
    ASSERT_EQ(c.by_path.size(), 1u);
    EXPECT_EQ(c.by_path[0], "/dev/dri/by-path/pci-0000:00:02.0-card");
    ASSERT_EQ(c.connectors.size(), 2u);
    EXPECT_EQ(c.connectors[0].name, "HDMI-A-1");
    EXPECT_EQ(c.connectors[1].status, "connected");
    EXPECT_EQ(c.connectors[1].modes, (std::vector<std::string>{"1024x768", "800x600", "640x480"}));
    EXPECT_EQ(c.config_lines(), (std::vector<std::string>{"[display]", "backend = \"kms\"",
                                                          "drm_device = \"/dev/dri/by-path/pci-0000:00:02.0-card\"",
                                                          "drm_connector = \"Virtual-1\"", "drm_mode = \"1024x768\""}));
}

// This machine, through the real probe: whatever it has, listing never fails or throws.
TEST(RealDevices, ListsThisMachine) {
    const DeviceProbe p = real_device_probe();
    EXPECT_TRUE(p.bits_per_long == 32 || p.bits_per_long == 64);
    const std::vector<FoundDevice> all = list_input_devices("/", p);
    for (const FoundDevice& d : all) EXPECT_FALSE(d.node.empty());
    const AutoChoice c = choose_auto_input(all);
    EXPECT_EQ(c.message.rfind("input auto: ", 0), 0u);
    for (const DrmCardInfo& card : list_drm_cards("/", drm_access)) EXPECT_FALSE(card.node.empty());
    // A node that does not exist says so.
    EXPECT_NE(p.access("/dev/no-such-node-panolight").find("no such device"), std::string::npos);
    GpioChipInfo chip;
    std::string why;
    EXPECT_FALSE(p.gpio_chip("/dev/null", &chip, &why));
    EXPECT_NE(why.find("not a GPIO chip"), std::string::npos) << why;
}

} // namespace
} // namespace pl
