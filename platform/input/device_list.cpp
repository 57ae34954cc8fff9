// device_list.cpp: the knob listers of device_list.h, over a directory tree laid out like /.
// Only files are read here (sysfs attributes, the HID report descriptor); opening nodes and the
// GPIO ioctls go through the DeviceProbe, so that a fake tree tests all of this.
#include "input/device_list.h"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include "input/hid_descriptor.h"

namespace pl {
namespace fs = std::filesystem;
namespace {

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return {};
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
std::string trim(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return s.substr(i);
}
std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// Entries of `dir` whose names are PREFIX followed by a number, sorted by that number.
std::vector<std::pair<int, std::string>> numbered(const fs::path& dir, const std::string& prefix) {
    std::vector<std::pair<int, std::string>> out;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string n = it->path().filename().string();
        if (n.size() <= prefix.size() || n.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = n.substr(prefix.size());
        if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            continue;
        out.push_back({static_cast<int>(std::strtol(digits.c_str(), nullptr, 10)), n});
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string physical_of(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::canonical(p, ec);
    return ec ? std::string() : c.string();
}

std::string hex4(unsigned v) {
    char b[8];
    std::snprintf(b, sizeof b, "%04x", v & 0xffff);
    return b;
}

// --- GPIO ---

struct EncoderLines {
    std::string a, b, sw;
};

// Lines named as an encoder's: PREFIX + A/B (ENC_A, ROT_B, KNOB1_A) with PREFIX naming an encoder,
// or a KY-040's CLK/DT; the button PREFIX + SW/BTN/BUTTON/PUSH (or SW).
bool find_encoder_lines(const std::vector<GpioLineInfo>& lines, EncoderLines* out) {
    std::map<std::string, std::string> by_upper;
    for (const GpioLineInfo& l : lines)
        if (!l.name.empty()) by_upper.emplace(upper(l.name), l.name);
    auto has = [&](const std::string& u) { return by_upper.count(u) ? by_upper[u] : std::string(); };
    for (const auto& [u, name] : by_upper) {
        if (u.size() < 2 || u.back() != 'A') continue;
        const std::string prefix = u.substr(0, u.size() - 1);
        if (prefix.find("ENC") == std::string::npos && prefix.find("ROT") == std::string::npos &&
            prefix.find("KNOB") == std::string::npos && prefix.find("DIAL") == std::string::npos)
            continue;
        const std::string b = has(prefix + "B");
        if (b.empty()) continue;
        out->a = name;
        out->b = b;
        for (const char* s : {"SW", "BTN", "BUTTON", "PUSH"})
            if (out->sw.empty()) out->sw = has(prefix + s);
        return true;
    }
    if (!has("CLK").empty() && !has("DT").empty()) {
        *out = {has("CLK"), has("DT"), has("SW")};
        return true;
    }
    return false;
}

std::string line_summary(const GpioChipInfo& chip) {
    std::string s;
    int unnamed = 0;
    for (const GpioLineInfo& l : chip.lines) {
        if (l.name.empty() && !l.used) {
            ++unnamed;
            continue;
        }
        s += (s.empty() ? "" : ", ") + std::to_string(l.offset) + " " + (l.name.empty() ? "(unnamed)" : l.name);
        if (l.used) s += " [in use by '" + (l.consumer.empty() ? std::string("?") : l.consumer) + "']";
    }
    if (unnamed) s += (s.empty() ? "" : ", ") + std::to_string(unnamed) + " unnamed and free";
    return "lines: " + s;
}

} // namespace

const char* knob_rank_name(KnobRank r) {
    switch (r) {
    case KnobRank::hid_radial: return "HID radial controller";
    case KnobRank::evdev_dial: return "dial (REL_DIAL)";
    case KnobRank::hid_shuttle: return "ShuttleXpress jog";
    case KnobRank::gpio_encoder: return "GPIO encoder";
    case KnobRank::evdev_rotary: return "rotary encoder (REL_X/ABS_X)";
    case KnobRank::evdev_wheel: return "wheel (REL_WHEEL)";
    case KnobRank::hid_consumer: return "HID volume knob (consumer control)";
    case KnobRank::evdev_volume: return "volume keys (KEY_VOLUMEUP/DOWN)";
    case KnobRank::none: return "not a knob";
    }
    return "?";
}

std::vector<FoundDevice> list_gpio_chips(const std::string& root, const DeviceProbe& probe) {
    std::vector<FoundDevice> out;
    for (const auto& [n, name] : numbered(fs::path(root) / "dev", "gpiochip")) {
        FoundDevice d;
        d.kind = "gpio";
        d.node = "/dev/" + name;
        d.name = name;
        GpioChipInfo chip;
        std::string why;
        if (!probe.gpio_chip || !probe.gpio_chip((fs::path(root) / "dev" / name).string(), &chip, &why)) {
            d.access = why.empty() ? "cannot be read" : why;
            d.spec = "gpio:chip=" + d.node + ",a=OFFSET,b=OFFSET,sw=OFFSET";
            out.push_back(d);
            continue;
        }
        d.name = chip.label.empty() ? chip.name : chip.label;
        d.physical = physical_of(fs::path(root) / "sys/bus/gpio/devices" / name);
        d.details.push_back(std::to_string(chip.lines.size()) + " lines; " + line_summary(chip));
        EncoderLines enc;
        const std::string chip_key = chip.label.empty() ? d.node : chip.label;
        if (find_encoder_lines(chip.lines, &enc)) {
            d.rank = KnobRank::gpio_encoder;
            d.spec = "gpio:chip=" + chip_key + ",a=" + enc.a + ",b=" + enc.b + (enc.sw.empty() ? "" : ",sw=" + enc.sw);
            for (const GpioLineInfo& l : chip.lines)
                if (l.used && (l.name == enc.a || l.name == enc.b || (!enc.sw.empty() && l.name == enc.sw)))
                    d.access = "in use: line " + l.name + " is held by '" + l.consumer + "'";
        } else {
            d.spec = "gpio:chip=" + chip_key + ",a=OFFSET,b=OFFSET,sw=OFFSET";
            d.details.push_back("no lines named as an encoder's (ENC_A/ENC_B, CLK/DT): give the offsets it is wired to");
        }
        out.push_back(d);
    }
    return out;
}

std::vector<FoundDevice> list_hidraw(const std::string& root, const DeviceProbe& probe) {
    std::vector<FoundDevice> out;
    const fs::path cls = fs::path(root) / "sys/class/hidraw";
    for (const auto& [n, name] : numbered(cls, "hidraw")) {
        FoundDevice d;
        d.kind = "hid";
        d.node = "/dev/" + name;
        const fs::path dev = cls / name / "device";
        d.physical = physical_of(dev);
        unsigned bus = 0, vid = 0, pid = 0;
        std::istringstream uevent(read_file(dev / "uevent"));
        for (std::string line; std::getline(uevent, line);) {
            if (line.rfind("HID_ID=", 0) == 0) std::sscanf(line.c_str() + 7, "%x:%x:%x", &bus, &vid, &pid);
            if (line.rfind("HID_NAME=", 0) == 0) d.name = trim(line.substr(9));
        }
        d.id = hex4(vid) + ":" + hex4(pid);
        const std::string desc = read_file(dev / "report_descriptor");
        HidReportLayout layout;
        HidKnobDecoder decoder;
        std::string err;
        const bool shuttle = vid == kShuttleXpressVid && pid == kShuttleXpressPid;
        if (!desc.empty() && parse_hid_descriptor(reinterpret_cast<const uint8_t*>(desc.data()), desc.size(), &layout, &err) &&
            decoder.configure(layout, shuttle ? HidKnobKind::shuttle : HidKnobKind::automatic, 0, &err)) {
            const HidKnobKind k = decoder.kind();
            d.rank = k == HidKnobKind::radial ? KnobRank::hid_radial
                     : k == HidKnobKind::shuttle ? KnobRank::hid_shuttle
                                                 : KnobRank::hid_consumer;
            d.details.push_back(std::string("knob: ") + hid_knob_kind_name(k) + " (" + decoder.describe() + ")");
            d.spec = "hid:vid=0x" + hex4(vid) + ",pid=0x" + hex4(pid) + ",usage=" + hid_knob_kind_name(k);
        } else {
            d.details.push_back("not a knob: " + (desc.empty() ? std::string("no report descriptor in sysfs") : err));
        }
        if (probe.access) d.access = probe.access((fs::path(root) / "dev" / name).string());
        out.push_back(d);
    }
    return out;
}

namespace {

// A sysfs capability bitmap: hex words, the most significant first, each a kernel long.
bool has_bit(const std::string& text, int bit, int bits_per_long) {
    std::istringstream s(text);
    std::vector<std::string> words;
    for (std::string w; s >> w;) words.push_back(w);
    const size_t word = static_cast<size_t>(bit / bits_per_long);
    if (word >= words.size()) return false;
    const unsigned long long v = std::strtoull(words[words.size() - 1 - word].c_str(), nullptr, 16); // junk: 0
    return (v >> (bit % bits_per_long)) & 1ULL;
}

// Linux input-event-codes.h numbers (stable ABI).
constexpr int kRelX = 0, kRelY = 1, kRelDial = 7, kRelWheel = 8, kAbsX = 0, kAbsY = 1;
constexpr int kKeyVolumeDown = 114, kKeyVolumeUp = 115;

} // namespace

std::vector<FoundDevice> list_evdev_knobs(const std::string& root, const DeviceProbe& probe) {
    std::vector<FoundDevice> out;
    const fs::path cls = fs::path(root) / "sys/class/input";
    for (const auto& [n, name] : numbered(cls, "event")) {
        const fs::path dev = cls / name / "device";
        const std::string rel = read_file(dev / "capabilities/rel"), abs = read_file(dev / "capabilities/abs");
        const std::string key = read_file(dev / "capabilities/key");
        const int w = probe.bits_per_long;
        const bool rx = has_bit(rel, kRelX, w), ry = has_bit(rel, kRelY, w);
        FoundDevice d;
        std::vector<std::string> axes;
        if (has_bit(rel, kRelDial, w)) {
            d.rank = KnobRank::evdev_dial;
            axes.push_back("REL_DIAL");
        }
        if (has_bit(rel, kRelWheel, w)) axes.push_back("REL_WHEEL");
        if (rx && !ry) axes.push_back("REL_X");
        if (has_bit(abs, kAbsX, w) && !has_bit(abs, kAbsY, w)) axes.push_back("ABS_X");
        if (d.rank == KnobRank::none && ((rx && !ry) || (has_bit(abs, kAbsX, w) && !has_bit(abs, kAbsY, w))))
            d.rank = KnobRank::evdev_rotary;
        if (d.rank == KnobRank::none && has_bit(rel, kRelWheel, w) && !rx && !ry) d.rank = KnobRank::evdev_wheel;
        if (d.rank == KnobRank::none && has_bit(key, kKeyVolumeUp, w) && has_bit(key, kKeyVolumeDown, w) && !rx && !ry) {
            d.rank = KnobRank::evdev_volume;
            axes.push_back("KEY_VOLUMEUP/DOWN");
        }
        if (d.rank == KnobRank::none) continue; // a mouse, a keyboard, a power button: not a knob
        d.kind = "evdev";
        d.node = "/dev/input/" + name;
        d.name = trim(read_file(dev / "name"));
        d.id = hex4(static_cast<unsigned>(std::strtoul(read_file(dev / "id/vendor").c_str(), nullptr, 16))) + ":" +
               hex4(static_cast<unsigned>(std::strtoul(read_file(dev / "id/product").c_str(), nullptr, 16)));
        d.physical = physical_of(dev / "device");
        std::string list;
        for (const std::string& a : axes) list += (list.empty() ? "" : ", ") + a;
        d.details.push_back("axes: " + list);
        const bool plain_name = !d.name.empty() && d.name.find_first_of(",=") == std::string::npos;
        d.spec = plain_name ? "evdev:name=" + d.name : "evdev:" + d.node;
        if (probe.access) d.access = probe.access((fs::path(root) / "dev/input" / name).string());
        out.push_back(d);
    }
    return out;
}

std::vector<FoundDevice> list_input_devices(const std::string& root, const DeviceProbe& probe) {
    std::vector<FoundDevice> out = list_gpio_chips(root, probe);
    const std::vector<FoundDevice> hid = list_hidraw(root, probe);
    std::vector<FoundDevice> ev = list_evdev_knobs(root, probe);
    for (FoundDevice& e : ev)
        for (const FoundDevice& h : hid)
            if (!e.physical.empty() && e.physical == h.physical) e.same_as = h.node;
    out.insert(out.end(), hid.begin(), hid.end());
    out.insert(out.end(), ev.begin(), ev.end());
    return out;
}

AutoChoice choose_auto_input(const std::vector<FoundDevice>& devices) {
    std::vector<const FoundDevice*> knobs;
    for (const FoundDevice& d : devices)
        if (d.rank != KnobRank::none && d.same_as.empty()) knobs.push_back(&d);
    // Listers give each kind in node order; stable_sort keeps it within a rank.
    std::stable_sort(knobs.begin(), knobs.end(), [](const FoundDevice* a, const FoundDevice* b) {
        if (a->access.empty() != b->access.empty()) return a->access.empty();
        return a->rank < b->rank;
    });
    auto label = [](const FoundDevice& d) {
        return d.node + " (" + (d.name.empty() ? d.kind : d.name) + ", " + knob_rank_name(d.rank) +
               (d.access.empty() ? "" : ", " + d.access) + ")";
    };
    AutoChoice c;
    if (knobs.empty()) {
        int gpio = 0, hid = 0, ev = 0;
        for (const FoundDevice& d : devices) (d.kind == "gpio" ? gpio : d.kind == "hid" ? hid : ev) += 1;
        c.message = "input auto: no knob found (" + std::to_string(gpio) + " GPIO chips, " + std::to_string(hid) +
                    " hidraw devices, " + std::to_string(ev) +
                    " evdev devices with rotary axes; `panolight devices` lists them)";
        return c;
    }
    const FoundDevice& best = *knobs.front();
    if (!best.access.empty()) {
        c.message = "input auto: no knob can be opened: " + label(best) +
                    (knobs.size() > 1 ? " and " + std::to_string(knobs.size() - 1) + " more" : "");
        return c;
    }
    std::string error;
    if (!parse_input_choice(best.spec, &c.choice, &error)) { // a lister's spec the key tables refuse: a bug here
        c.choice = InputChoice();
        c.message = "input auto: " + label(best) + ": its spec '" + best.spec + "' is refused: " + error;
        return c;
    }
    c.message = "input auto: took " + best.spec + ", " + label(best);
    if (knobs.size() == 1) {
        c.message += ": the only knob found";
        return c;
    }
    std::string why;
    const FoundDevice& second = *knobs[1];
    if (!second.access.empty()) why = "the others cannot be opened";
    else if (second.rank != best.rank) why = std::string("a ") + knob_rank_name(best.rank) + " ranks before a " +
                                             knob_rank_name(second.rank);
    else why = "the first of " + std::string(knob_rank_name(best.rank)) + "s by device number";
    c.message += ": of " + std::to_string(knobs.size()) + " knobs, " + why + "; also found:";
    for (size_t i = 1; i < knobs.size(); ++i) c.message += (i > 1 ? "," : "") + std::string(" ") + label(*knobs[i]);
    return c;
}

} // namespace pl
