// cmd_devices.cpp: `panolight devices` lists what a booth has: GPIO chips (labels, line names),
// hidraw devices (VID:PID, the knob kind their report descriptor gives), evdev devices with
// rotary axes, and DRM cards (by-path names, connectors, modes), each with the --input spec or
// the config lines that name it, and why it cannot be opened where it cannot. Ends with what
// `--input auto` would take.
//   panolight devices [--root DIR]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include "app/command.h"
#include "display/drm_list.h"
#include "input/device_list.h"

namespace pl {
namespace {

struct DevicesArgs {
    std::string root = "/";
};

void print_input(const char* title, const std::vector<FoundDevice>& all, const std::string& kind) {
    std::printf("%s\n", title);
    int n = 0;
    for (const FoundDevice& d : all) {
        if (d.kind != kind) continue;
        ++n;
        std::printf("  %s  %s%s%s\n", d.node.c_str(), d.id.empty() ? "" : (d.id + "  ").c_str(), d.name.c_str(),
                    d.rank == KnobRank::none ? "" : ("  [knob: " + std::string(knob_rank_name(d.rank)) + "]").c_str());
        for (const std::string& line : d.details) std::printf("      %s\n", line.c_str());
        if (!d.same_as.empty())
            std::printf("      the same device as %s (use that: the hid backend reads it directly)\n", d.same_as.c_str());
        if (!d.spec.empty()) std::printf("      --input %s\n", d.spec.c_str());
        if (!d.spec.empty()) std::printf("      config: [input] spec = \"%s\"\n", d.spec.c_str());
        if (!d.access.empty()) std::printf("      cannot open: %s\n", d.access.c_str());
    }
    if (!n) std::printf("  (none)\n");
}

int run_devices(const DevicesArgs& a) {
    const DeviceProbe probe = real_device_probe();
    const std::vector<FoundDevice> inputs = list_input_devices(a.root, probe);
    print_input("GPIO chips", inputs, "gpio");
    print_input("HID devices (hidraw)", inputs, "hid");
    print_input("evdev devices with rotary axes", inputs, "evdev");
    std::printf("Screens (DRM)\n");
    const std::vector<DrmCardInfo> cards = list_drm_cards(a.root, drm_access);
    for (const DrmCardInfo& c : cards) {
        std::string paths;
        for (const std::string& p : c.by_path) paths += "  " + p;
        std::printf("  %s  %s%s\n", c.node.c_str(), c.driver.empty() ? "(driver unknown)" : c.driver.c_str(),
                    paths.c_str());
        for (const DrmConnectorInfo& k : c.connectors) {
            std::string modes;
            for (const std::string& m : k.modes) modes += " " + m;
            std::printf("      connector %s: %s%s%s\n", k.name.c_str(), k.status.c_str(), modes.empty() ? "" : ", modes",
                        modes.c_str());
        }
        std::printf("      config:");
        for (const std::string& l : c.config_lines()) std::printf("  %s", l.c_str());
        std::printf("\n      --display kms\n");
        if (!c.access.empty()) std::printf("      cannot open: %s\n", c.access.c_str());
    }
    if (cards.empty()) std::printf("  (none)\n");
    std::printf("%s\n", choose_auto_input(inputs).message.c_str());
    return exit_ok;
}

CommandRun setup_devices(CLI::App& sub) {
    auto a = std::make_shared<DevicesArgs>();
    sub.add_option("--root", a->root, "Read ROOT/sys and ROOT/dev instead of / (a copied or fake tree)");
    return [a]() { return run_devices(*a); };
}

} // namespace
PL_COMMAND("devices", "List the GPIO chips, HID and evdev knobs and DRM screens, as --input specs and config lines",
           setup_devices);
} // namespace pl
