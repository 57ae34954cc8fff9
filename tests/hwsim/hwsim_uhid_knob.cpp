// hwsim_uhid_knob.cpp: a virtual USB knob for the hardware-simulation lane (docs/hwsim.md).
// It creates a HID device through /dev/uhid (hid-generic binds it, hidraw exposes it) with a
// real report descriptor, then plays actions: turns, presses, unplug and plug (hot-plug).
//
// The kernel drops input reports while no one has the device open, so every report waits for
// UHID_START and UHID_OPEN first. UHID_OPEN alone does not mean the app under test is reading:
// the kernel's own keyboard handler opens a consumer-control knob at once. So a plug also waits
// until another process has one of the device's nodes (/dev/hidrawN, /dev/input/eventN) open.
// Two knob types:
//   radial:   a Windows radial controller: Generic Desktop / System Multi-Axis Controller (0x0E),
//             Digitizer Puck, a 1-bit Button 1 and a 15-bit relative Dial (0x37). Report: 2 bytes,
//             bit 0 = button, bits 1..15 = dial delta (signed).
//   consumer: a Consumer Control (0x0C/0x01) volume knob: Volume Increment (0xE9), Volume
//             Decrement (0xEA) and Mute (0xE2) as 1-bit fields. Report: 1 byte. A detent is a
//             press and release of Increment or Decrement.
#include <fcntl.h>
#include <linux/uhid.h>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Radial controller, modelled on the descriptor class Windows documents for radial devices.
const uint8_t kRadialDescriptor[] = {
    0x05, 0x01,       // Usage Page (Generic Desktop)
    0x09, 0x0E,       // Usage (System Multi-Axis Controller)
    0xA1, 0x01,       // Collection (Application)
    0x05, 0x0D,       //   Usage Page (Digitizer)
    0x09, 0x21,       //   Usage (Puck)
    0xA1, 0x00,       //   Collection (Physical)
    0x05, 0x09,       //     Usage Page (Button)
    0x09, 0x01,       //     Usage (Button 1)
    0x15, 0x00,       //     Logical Minimum (0)
    0x25, 0x01,       //     Logical Maximum (1)
    0x75, 0x01,       //     Report Size (1)
    0x95, 0x01,       //     Report Count (1)
    0x81, 0x02,       //     Input (Data, Variable, Absolute)
    0x05, 0x01,       //     Usage Page (Generic Desktop)
    0x09, 0x37,       //     Usage (Dial)
    0x16, 0x01, 0xC0, //     Logical Minimum (-16383)
    0x26, 0xFF, 0x3F, //     Logical Maximum (16383)
    0x75, 0x0F,       //     Report Size (15)
    0x95, 0x01,       //     Report Count (1)
    0x81, 0x06,       //     Input (Data, Variable, Relative)
    0xC0,             //   End Collection
    0xC0,             // End Collection
};

const uint8_t kConsumerDescriptor[] = {
    0x05, 0x0C, // Usage Page (Consumer)
    0x09, 0x01, // Usage (Consumer Control)
    0xA1, 0x01, // Collection (Application)
    0x15, 0x00, //   Logical Minimum (0)
    0x25, 0x01, //   Logical Maximum (1)
    0x09, 0xE9, //   Usage (Volume Increment)
    0x09, 0xEA, //   Usage (Volume Decrement)
    0x09, 0xE2, //   Usage (Mute)
    0x75, 0x01, //   Report Size (1)
    0x95, 0x03, //   Report Count (3)
    0x81, 0x02, //   Input (Data, Variable, Absolute)
    0x95, 0x05, //   Report Count (5)
    0x81, 0x03, //   Input (Constant, Variable, Absolute): padding
    0xC0,       // End Collection
};

enum class KnobType { radial, consumer };

struct KnobOptions {
    KnobType type = KnobType::radial;
    std::string name = "panolight hwsim knob";
    uint32_t vendor = 0x1209; // pid.codes; not a VID that hid-core ignores (a PowerMate's is)
    uint32_t product = 0x0001;
    long per_detent = 1;     // radial: dial units per detent
    long detent_ms = 20;     // between detents of one turn, and press-to-release in a click
    long open_timeout_ms = 20000;
    bool wait_reader = true; // plug waits for another process to open a node of the device
};

// The /dev nodes of the uhid devices with these ids: hidraw and evdev.
std::vector<std::string> device_nodes(uint32_t vendor, uint32_t product) {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "0003:%04X:%04X.", vendor, product);
    std::vector<std::string> nodes;
    std::error_code ec;
    for (const auto& dev : fs::directory_iterator("/sys/devices/virtual/misc/uhid", ec)) {
        if (dev.path().filename().string().rfind(prefix, 0) != 0) continue;
        for (const auto& raw : fs::directory_iterator(dev.path() / "hidraw", ec))
            nodes.push_back("/dev/" + raw.path().filename().string());
        for (const auto& input : fs::directory_iterator(dev.path() / "input", ec))
            for (const auto& node : fs::directory_iterator(input.path(), ec))
                if (node.path().filename().string().rfind("event", 0) == 0)
                    nodes.push_back("/dev/input/" + node.path().filename().string());
    }
    return nodes;
}

// True if a process other than this one has one of `nodes` open (a /proc/PID/fd scan).
bool opened_by_another_process(const std::vector<std::string>& nodes) {
    if (nodes.empty()) return false;
    const std::string self = std::to_string(::getpid());
    std::error_code ec;
    for (const auto& proc : fs::directory_iterator("/proc", ec)) {
        const std::string pid = proc.path().filename().string();
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid == self)
            continue;
        std::error_code fd_ec;
        for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
            std::error_code link_ec;
            const std::string target = fs::read_symlink(fd.path(), link_ec).string();
            for (const auto& node : nodes)
                if (target == node) return true;
        }
    }
    return false;
}

int64_t now_ns() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

int64_t now_ms() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000 + ts.tv_nsec / 1000000;
}

class UhidKnob {
public:
    explicit UhidKnob(const KnobOptions& options) : options_(options) {}
    ~UhidKnob() { if (fd_ >= 0) ::close(fd_); }
    UhidKnob(const UhidKnob&) = delete;
    UhidKnob& operator=(const UhidKnob&) = delete;

    bool open_uhid(std::string* error) {
        fd_ = ::open("/dev/uhid", O_RDWR | O_CLOEXEC | O_NONBLOCK);
        if (fd_ < 0) {
            *error = std::string("/dev/uhid: ") + std::strerror(errno) + " (is the uhid module loaded?)";
            return false;
        }
        return true;
    }

    bool plug(std::string* error) {
        if (created_) return true;
        uhid_event ev{};
        ev.type = UHID_CREATE2;
        std::snprintf(reinterpret_cast<char*>(ev.u.create2.name), sizeof ev.u.create2.name, "%s",
                      options_.name.c_str());
        std::snprintf(reinterpret_cast<char*>(ev.u.create2.phys), sizeof ev.u.create2.phys,
                      "hwsim/uhid0");
        const uint8_t* rd = options_.type == KnobType::radial ? kRadialDescriptor : kConsumerDescriptor;
        const size_t rd_size = options_.type == KnobType::radial ? sizeof kRadialDescriptor
                                                                 : sizeof kConsumerDescriptor;
        std::memcpy(ev.u.create2.rd_data, rd, rd_size);
        ev.u.create2.rd_size = static_cast<uint16_t>(rd_size);
        ev.u.create2.bus = 0x03; // BUS_USB
        ev.u.create2.vendor = options_.vendor;
        ev.u.create2.product = options_.product;
        ev.u.create2.version = 1;
        if (!send(ev, error)) return false;
        // The plug instant on CLOCK_MONOTONIC, for tests that time the reader's reconnect.
        std::printf("plug t_ns=%lld\n", static_cast<long long>(now_ns()));
        std::fflush(stdout);
        created_ = true;
        started_ = opened_ = false;
        ++plugs_;
        if (!wait_open(error)) return false;
        const int64_t end = now_ms() + options_.open_timeout_ms;
        while (options_.wait_reader &&
               !opened_by_another_process(device_nodes(options_.vendor, options_.product))) {
            if (now_ms() >= end) {
                *error = "no other process opened the knob's hidraw or event node within the timeout";
                return false;
            }
            if (!service(20, error)) return false;
        }
        return true;
    }

    bool unplug(std::string* error) {
        if (!created_) return true;
        uhid_event ev{};
        ev.type = UHID_DESTROY;
        if (!send(ev, error)) return false;
        std::printf("unplug t_ns=%lld\n", static_cast<long long>(now_ns()));
        std::fflush(stdout);
        created_ = started_ = opened_ = false;
        return true;
    }

    bool turn(long detents, std::string* error) {
        const long step = detents >= 0 ? 1 : -1;
        for (long i = 0; i < (detents >= 0 ? detents : -detents); ++i) {
            if (i > 0 && !pause_ms(options_.detent_ms, error)) return false;
            if (options_.type == KnobType::radial) {
                if (!report(static_cast<int>(step * options_.per_detent), error)) return false;
            } else {
                const uint8_t bit = step > 0 ? 0x01 : 0x02;
                if (!consumer_report(bit, error) || !pause_ms(2, error) || !consumer_report(0, error))
                    return false;
            }
            ++detents_;
        }
        return true;
    }

    bool button(bool pressed, std::string* error) {
        button_ = pressed;
        if (options_.type == KnobType::radial) {
            if (!report(0, error)) return false;
        } else if (!consumer_report(pressed ? 0x04 : 0, error)) {
            return false;
        }
        pressed ? ++presses_ : ++releases_;
        return true;
    }

    // Waits, answering the kernel's requests meanwhile.
    bool pause_ms(long ms, std::string* error) {
        const int64_t end = now_ms() + ms;
        for (int64_t left = ms; left > 0; left = end - now_ms())
            if (!service(static_cast<int>(left), error)) return false;
        return service(0, error);
    }

    void summary() const {
        std::printf("plugs=%ld detents=%ld presses=%ld releases=%ld\n", plugs_, detents_, presses_,
                    releases_);
    }

private:
    bool report(int dial, std::string* error) {
        const unsigned bits = (button_ ? 1u : 0u) | ((static_cast<unsigned>(dial) & 0x7FFFu) << 1);
        const uint8_t data[2] = {static_cast<uint8_t>(bits & 0xFFu), static_cast<uint8_t>(bits >> 8)};
        return input(data, sizeof data, error);
    }
    bool consumer_report(uint8_t bits, std::string* error) { return input(&bits, 1, error); }

    bool input(const uint8_t* data, size_t size, std::string* error) {
        if (!created_) {
            *error = "the knob is unplugged";
            return false;
        }
        if (!wait_open(error)) return false;
        uhid_event ev{};
        ev.type = UHID_INPUT2;
        ev.u.input2.size = static_cast<uint16_t>(size);
        std::memcpy(ev.u.input2.data, data, size);
        return send(ev, error);
    }

    bool wait_open(std::string* error) {
        const int64_t end = now_ms() + options_.open_timeout_ms;
        while (!(started_ && opened_)) {
            const int64_t left = end - now_ms();
            if (left <= 0) {
                *error = started_ ? "no one opened the knob (no UHID_OPEN) within the timeout"
                                  : "the kernel did not start the knob (no UHID_START)";
                return false;
            }
            if (!service(static_cast<int>(left), error)) return false;
        }
        return true;
    }

    // Reads what the kernel sent within timeout_ms: START/STOP/OPEN/CLOSE and requests.
    bool service(int timeout_ms, std::string* error) {
        pollfd p{fd_, POLLIN, 0};
        const int n = ::poll(&p, 1, timeout_ms);
        if (n < 0 && errno != EINTR) {
            *error = std::string("poll /dev/uhid: ") + std::strerror(errno);
            return false;
        }
        if (n <= 0) return true;
        for (;;) {
            uhid_event ev{};
            const ssize_t got = ::read(fd_, &ev, sizeof ev);
            if (got < 0 && (errno == EAGAIN || errno == EINTR)) return true;
            if (got < 0) {
                *error = std::string("read /dev/uhid: ") + std::strerror(errno);
                return false;
            }
            switch (ev.type) {
            case UHID_START: started_ = true; break;
            case UHID_STOP: started_ = false; break;
            case UHID_OPEN: opened_ = true; break;
            case UHID_CLOSE: opened_ = false; break;
            case UHID_GET_REPORT: {
                uhid_event reply{};
                reply.type = UHID_GET_REPORT_REPLY;
                reply.u.get_report_reply.id = ev.u.get_report.id;
                reply.u.get_report_reply.err = EIO; // no feature reports on this knob
                if (!send(reply, error)) return false;
                break;
            }
            case UHID_SET_REPORT: {
                uhid_event reply{};
                reply.type = UHID_SET_REPORT_REPLY;
                reply.u.set_report_reply.id = ev.u.set_report.id;
                reply.u.set_report_reply.err = EIO;
                if (!send(reply, error)) return false;
                break;
            }
            default: break; // UHID_OUTPUT: no LEDs to light
            }
        }
    }

    bool send(const uhid_event& ev, std::string* error) {
        if (::write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) {
            *error = std::string("write /dev/uhid: ") + std::strerror(errno);
            return false;
        }
        return true;
    }

    KnobOptions options_;
    int fd_ = -1;
    bool created_ = false, started_ = false, opened_ = false, button_ = false;
    long plugs_ = 0, detents_ = 0, presses_ = 0, releases_ = 0;
};

void usage(FILE* out) {
    std::fprintf(out,
        "usage: hwsim_uhid_knob [options] ACTION...\n"
        "options:\n"
        "  --type radial|consumer  report descriptor (default radial)\n"
        "  --vid N --pid N         USB ids (default 0x1209 0x0001)\n"
        "  --name TEXT             device name\n"
        "  --per-detent N          radial: dial units per detent (default 1)\n"
        "  --detent-ms N           time between detents (default 20)\n"
        "  --open-timeout-ms N     how long a plug waits for a reader (default 20000)\n"
        "  --no-wait-reader        a plug waits for UHID_OPEN only, not for a reader process\n"
        "actions:\n"
        "  plug | unplug           create (and wait for UHID_START, UHID_OPEN, a reader) / destroy\n"
        "  turn N                  N detents, positive clockwise\n"
        "  press | release | click\n"
        "  wait MS                 (answering the kernel meanwhile)\n"
        "  wait-file PATH          wait until PATH exists (at most --open-timeout-ms)\n"
        "The device is plugged before the first action that needs it.\n");
}

bool parse_long(const char* text, long* out) {
    char* end = nullptr;
    errno = 0;
    *out = std::strtol(text, &end, 0);
    return errno == 0 && end != text && *end == '\0';
}

} // namespace

int main(int argc, char** argv) {
    KnobOptions options;
    int i = 1;
    auto number = [&](const char* flag) -> long {
        long n = 0;
        if (i + 1 >= argc || !parse_long(argv[i + 1], &n) || n < 0) {
            std::fprintf(stderr, "hwsim_uhid_knob: %s needs a number >= 0\n", flag);
            std::exit(2);
        }
        ++i;
        return n;
    };
    for (; i < argc && argv[i][0] == '-' && argv[i][1] == '-'; ++i) {
        const std::string flag = argv[i];
        if (flag == "--type" && i + 1 < argc) {
            const std::string type = argv[++i];
            if (type != "radial" && type != "consumer") {
                std::fprintf(stderr, "hwsim_uhid_knob: --type must be radial or consumer\n");
                return 2;
            }
            options.type = type == "radial" ? KnobType::radial : KnobType::consumer;
        } else if (flag == "--name" && i + 1 < argc) options.name = argv[++i];
        else if (flag == "--vid") options.vendor = static_cast<uint32_t>(number("--vid"));
        else if (flag == "--pid") options.product = static_cast<uint32_t>(number("--pid"));
        else if (flag == "--per-detent") options.per_detent = number("--per-detent");
        else if (flag == "--detent-ms") options.detent_ms = number("--detent-ms");
        else if (flag == "--open-timeout-ms") options.open_timeout_ms = number("--open-timeout-ms");
        else if (flag == "--no-wait-reader") options.wait_reader = false;
        else if (flag == "--help") { usage(stdout); return 0; }
        else {
            std::fprintf(stderr, "hwsim_uhid_knob: unknown option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (i >= argc) {
        usage(stderr);
        return 2;
    }
    if (options.per_detent < 1 || options.per_detent > 16383) {
        std::fprintf(stderr, "hwsim_uhid_knob: --per-detent must be 1..16383\n");
        return 2;
    }

    UhidKnob knob(options);
    std::string error;
    if (!knob.open_uhid(&error)) {
        std::fprintf(stderr, "hwsim_uhid_knob: %s\n", error.c_str());
        return 1;
    }
    for (; i < argc; ++i) {
        const std::string action = argv[i];
        long n = 0;
        bool ok = true;
        const bool needs_device = action == "turn" || action == "press" || action == "release" ||
                                  action == "click";
        if (needs_device && !knob.plug(&error)) ok = false;
        else if (action == "plug") ok = knob.plug(&error);
        else if (action == "unplug") ok = knob.unplug(&error);
        else if (action == "press") ok = knob.button(true, &error);
        else if (action == "release") ok = knob.button(false, &error);
        else if (action == "click")
            ok = knob.button(true, &error) && knob.pause_ms(options.detent_ms, &error) &&
                 knob.button(false, &error);
        else if (action == "wait-file" && i + 1 < argc) {
            // Lets a test script hold the knob (plugged, answering the kernel) until the app
            // under test is ready, e.g. has presented its first frames.
            const std::string path = argv[++i];
            const int64_t end = now_ms() + options.open_timeout_ms;
            while (ok && ::access(path.c_str(), F_OK) != 0) {
                if (now_ms() >= end) {
                    error = path + " did not appear within the timeout";
                    ok = false;
                } else {
                    ok = knob.pause_ms(20, &error);
                }
            }
        } else if ((action == "turn" || action == "wait") && i + 1 < argc && parse_long(argv[i + 1], &n)) {
            ++i;
            ok = action == "turn" ? knob.turn(n, &error) : knob.pause_ms(n, &error);
        } else {
            std::fprintf(stderr, "hwsim_uhid_knob: bad action '%s' (argument %d)\n", argv[i], i);
            return 2;
        }
        if (!ok) {
            std::fprintf(stderr, "hwsim_uhid_knob: %s: %s\n", action.c_str(), error.c_str());
            return 1;
        }
    }
    knob.summary();
    return 0;
}
