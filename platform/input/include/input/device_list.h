// device_list.h: what knobs a booth has, for `panolight devices` and `--input auto`. The listing
// reads a directory tree laid out like / (sysfs under ROOT/sys, nodes under ROOT/dev), so tests
// run it on a fake tree; what sysfs cannot tell (a GPIO chip's label and line names, whether a node
// opens) comes from a DeviceProbe, whose real one makes the kernel calls.
#pragma once
#include <functional>
#include <string>
#include <vector>
#include "input/backend_keys.h"

namespace pl {

struct GpioLineInfo {
    unsigned offset = 0;
    std::string name;     // "" when the line has none
    std::string consumer; // who holds it, "" when free
    bool used = false;
};
struct GpioChipInfo {
    std::string name, label; // "gpiochip0", "pinctrl-bcm2711"
    std::vector<GpioLineInfo> lines;
};

struct DeviceProbe {
    // Opens `path` read-only (read-write for DRM) as the player would; "" when that works, else
    // why not: "permission denied (...)", "in use (...)", "no such device".
    std::function<std::string(const std::string& path)> access;
    // The chip behind a /dev/gpiochipN node (GPIO_GET_CHIPINFO / LINEINFO). False with *why set.
    std::function<bool(const std::string& path, GpioChipInfo* out, std::string* why)> gpio_chip;
    int bits_per_long = 64; // sysfs capability bitmaps are printed in kernel longs
};
// The real probe: open(2), the GPIO character device's ioctls, the kernel's word size (uname).
DeviceProbe real_device_probe();

// How good a knob is for `--input auto`: lower is better; -1 not a knob.
enum class KnobRank {
    hid_radial = 0,   // a radial controller (Surface Dial): made for this
    evdev_dial = 1,   // REL_DIAL (Griffin PowerMate)
    hid_shuttle = 2,  // Contour ShuttleXpress jog
    gpio_encoder = 3, // a chip with lines named as an encoder's (ENC_A/ENC_B, CLK/DT)
    evdev_rotary = 4, // REL_X or ABS_X without Y (the kernel's rotary-encoder driver)
    evdev_wheel = 5,  // REL_WHEEL without X/Y (a wheel that is no mouse)
    hid_consumer = 6, // volume up/down: also what every keyboard's media keys are
    evdev_volume = 7, // KEY_VOLUMEUP/DOWN through the kernel, as hid_consumer
    none = 99,
};
const char* knob_rank_name(KnobRank r);

struct FoundDevice {
    std::string kind;                 // "gpio", "hid", "evdev"
    std::string node;                 // "/dev/hidraw0" (without the root)
    std::string name;                 // label, product name
    std::string id;                   // "045e:091b" (hid, evdev), "" else
    std::vector<std::string> details; // more lines: line names, axes, descriptor summary
    std::string spec;                 // a ready --input spec; "" when none can be written
    KnobRank rank = KnobRank::none;
    std::string access;               // "" when it opens; else why not
    std::string physical;             // the physical device's sysfs path, to pair hidraw with evdev
    std::string same_as;              // evdev: the hidraw node of the same device, if any
};

// Each lister returns what it found, sorted by node number. A folder that is missing is no error
// (a kernel without that subsystem): the list is empty.
std::vector<FoundDevice> list_gpio_chips(const std::string& root, const DeviceProbe& probe);
std::vector<FoundDevice> list_hidraw(const std::string& root, const DeviceProbe& probe);
std::vector<FoundDevice> list_evdev_knobs(const std::string& root, const DeviceProbe& probe);
// All three; evdev entries of a HID device that is listed as hidraw get `same_as`.
std::vector<FoundDevice> list_input_devices(const std::string& root, const DeviceProbe& probe);

struct AutoChoice {
    InputChoice choice;  // the knob's backend and settings; backend "" when there is no knob
    std::string message; // one line: which one and why (or why none)
};
// Picks the knob for `--input auto`: usable ones (they open) before others, then by KnobRank,
// then by node; an evdev device that is the same as a listed hidraw one counts once. The choice
// is the knob's spec (what `panolight devices` prints) read through the key tables of --input.
AutoChoice choose_auto_input(const std::vector<FoundDevice>& devices);

} // namespace pl
