// hwsim_hid_probe.cpp: the hwsim lane's stand-in HID reader (docs/hwsim.md). It proves the
// kernel path that panolight's hid backend relies on, with hidapi's hidraw backend exactly as
// the app uses it: enumeration by usage page/usage (libudev without udevd, over devtmpfs),
// hid_open_path, hid_read_timeout, and surviving a device that vanishes and comes back.
// It decodes the two fixed layouts of hwsim_uhid_knob (a probe, not the app's parser) and,
// when --duration-ms has passed or SIGTERM arrives, prints one JSON line: opens, reconnects,
// the longest reappear-to-reopen gap, reports, detents and presses.
#include <hidapi/hidapi.h>
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

volatile sig_atomic_t g_stop = 0;
void on_stop(int) { g_stop = 1; }

int64_t now_ms() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000 + ts.tv_nsec / 1000000;
}

struct ProbeResult {
    long opens = 0;
    long reconnects = 0;
    long max_reopen_ms = 0; // from the first enumeration that sees the device back to its open
    long max_lost_ms = 0;   // from the read error to the reopen
    long reports = 0;
    long detents = 0;
    long presses = 0;
    long releases = 0;
};

// The first hidraw path whose top-level usage matches, or "".
std::string find_device(unsigned short usage_page, unsigned short usage) {
    std::string path;
    hid_device_info* list = hid_enumerate(0, 0);
    for (hid_device_info* d = list; d; d = d->next) {
        if (d->usage_page == usage_page && d->usage == usage) {
            path = d->path;
            break;
        }
    }
    hid_free_enumeration(list);
    return path;
}

} // namespace

int main(int argc, char** argv) {
    std::string type = "radial";
    long duration_ms = 10000;
    long poll_ms = 100;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--type" && i + 1 < argc) type = argv[++i];
        else if (flag == "--duration-ms" && i + 1 < argc) duration_ms = std::atol(argv[++i]);
        else if (flag == "--poll-ms" && i + 1 < argc) poll_ms = std::atol(argv[++i]);
        else {
            std::fprintf(stderr, "usage: hwsim_hid_probe [--type radial|consumer] [--duration-ms N] "
                                 "[--poll-ms N]\n");
            return 2;
        }
    }
    if (type != "radial" && type != "consumer") {
        std::fprintf(stderr, "hwsim_hid_probe: --type must be radial or consumer\n");
        return 2;
    }
    const unsigned short usage_page = type == "radial" ? 0x01 : 0x0C;
    const unsigned short usage = type == "radial" ? 0x0E : 0x01;
    if (hid_init() != 0) {
        std::fprintf(stderr, "hwsim_hid_probe: hid_init failed\n");
        return 1;
    }

    // SIGTERM/SIGINT end the probe early, with its summary: tests stop it once the knob is done.
    struct sigaction stop{};
    stop.sa_handler = on_stop;
    ::sigaction(SIGTERM, &stop, nullptr);
    ::sigaction(SIGINT, &stop, nullptr);

    ProbeResult result;
    hid_device* dev = nullptr;
    int64_t lost_at = -1;   // when the open device failed
    int64_t seen_at = -1;   // when enumeration first saw it again
    bool button = false;
    uint8_t consumer_bits = 0;
    int64_t next_enum = 0;
    const int64_t end = now_ms() + duration_ms;
    while (now_ms() < end && !g_stop) {
        if (!dev) {
            const int64_t t = now_ms();
            if (t < next_enum) {
                timespec ts{0, static_cast<long>((next_enum - t) * 1000000)};
                ::nanosleep(&ts, nullptr);
                continue;
            }
            next_enum = t + poll_ms;
            const std::string path = find_device(usage_page, usage);
            if (path.empty()) continue;
            if (seen_at < 0) seen_at = now_ms();
            dev = hid_open_path(path.c_str());
            if (!dev) continue; // the node may not be there yet
            ++result.opens;
            if (lost_at >= 0) {
                ++result.reconnects;
                result.max_lost_ms = std::max(result.max_lost_ms, static_cast<long>(now_ms() - lost_at));
                result.max_reopen_ms = std::max(result.max_reopen_ms, static_cast<long>(now_ms() - seen_at));
            }
            std::fprintf(stderr, "hwsim_hid_probe: opened %s\n", path.c_str());
            seen_at = -1;
            continue;
        }
        uint8_t buf[64];
        const int n = hid_read_timeout(dev, buf, sizeof buf, 50);
        if (n < 0) {
            std::fprintf(stderr, "hwsim_hid_probe: read failed, device lost\n");
            hid_close(dev);
            dev = nullptr;
            lost_at = now_ms();
            seen_at = -1;
            next_enum = 0;
            button = false;
            consumer_bits = 0;
            continue;
        }
        if (n == 0) continue;
        ++result.reports;
        if (type == "radial" && n >= 2) {
            const unsigned bits = static_cast<unsigned>(buf[0]) | (static_cast<unsigned>(buf[1]) << 8);
            int dial = static_cast<int>((bits >> 1) & 0x7FFFu);
            if (dial & 0x4000) dial -= 0x8000;
            result.detents += dial;
            const bool now_pressed = bits & 1u;
            if (now_pressed != button) now_pressed ? ++result.presses : ++result.releases;
            button = now_pressed;
        } else if (type == "consumer" && n >= 1) {
            const uint8_t rising = static_cast<uint8_t>(buf[0] & ~consumer_bits);
            const uint8_t falling = static_cast<uint8_t>(consumer_bits & ~buf[0]);
            if (rising & 0x01) ++result.detents;
            if (rising & 0x02) --result.detents;
            if (rising & 0x04) ++result.presses;
            if (falling & 0x04) ++result.releases;
            consumer_bits = buf[0];
        }
    }
    if (dev) hid_close(dev);
    hid_exit();
    std::printf("{\"opens\": %ld, \"reconnects\": %ld, \"max_reopen_ms\": %ld, \"max_lost_ms\": %ld, "
                "\"reports\": %ld, \"detents\": %ld, \"presses\": %ld, \"releases\": %ld}\n",
                result.opens, result.reconnects, result.max_reopen_ms, result.max_lost_ms,
                result.reports, result.detents, result.presses, result.releases);
    return 0;
}
