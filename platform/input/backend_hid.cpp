// backend_hid.cpp: HID knobs through hidapi's hidraw backend: Windows radial controllers
// (Surface Dial class), Consumer-page volume knobs and the Contour ShuttleXpress. The report
// descriptor is read from the kernel and parsed (hid_descriptor.cpp); reports are decoded
// from the parsed field layout.
//
// Readiness: hidapi has no fd API, so the backend opens the same /dev/hidrawN a second time,
// read-only and non-blocking, as a doorbell for poll(). hidraw gives every open file its own
// report queue, so the doorbell gets a copy of each report: dispatch() first drains the
// doorbell, then calls hid_read() until it returns 0. hidapi thus does the real reads (its
// report-ID handling and its error paths are what run), and the order - drain, then read -
// means a report that arrives in between still rings the doorbell: no lost wake-up, and the
// doorbell never stays readable, so the loop never spins.
#include <fcntl.h>
#include <linux/hidraw.h>
#include <sys/epoll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <hidapi.h>

#include "base/log.h"
#include "input/backend_config.h"
#include "input/reopener.h"

namespace pl {

// The report descriptor of /dev/hidrawN: sysfs first (no open needed), then HIDIOCGRDESC.
// hid_get_report_descriptor() only exists from hidapi 0.14 on (Debian 12 ships 0.13.1).
bool read_hidraw_descriptor(const std::string& dev_path, std::vector<uint8_t>* out, std::string* error) {
    const size_t slash = dev_path.rfind('/');
    const std::string node = dev_path.substr(slash == std::string::npos ? 0 : slash + 1);
    std::ifstream sysfs("/sys/class/hidraw/" + node + "/device/report_descriptor", std::ios::binary);
    if (sysfs) {
        out->assign(std::istreambuf_iterator<char>(sysfs), std::istreambuf_iterator<char>());
        if (!out->empty()) return true;
    }
    const int fd = ::open(dev_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        *error = "hid: cannot open " + dev_path + ": " + std::strerror(errno);
        return false;
    }
    int size = 0;
    hidraw_report_descriptor rd{};
    bool ok = ioctl(fd, HIDIOCGRDESCSIZE, &size) == 0 && size > 0 && size <= HID_MAX_DESCRIPTOR_SIZE;
    if (ok) {
        rd.size = static_cast<uint32_t>(size);
        ok = ioctl(fd, HIDIOCGRDESC, &rd) == 0;
    }
    const int saved = errno;
    ::close(fd);
    if (!ok) {
        *error = "hid: cannot read the report descriptor of " + dev_path + ": " + std::strerror(saved);
        return false;
    }
    out->assign(rd.value, rd.value + rd.size);
    return true;
}

namespace {

bool matches(const hid_device_info* d, const HidConfig& c) {
    if (!c.path.empty() && c.path != d->path) return false;
    if (c.vid >= 0 && d->vendor_id != c.vid) return false;
    if (c.pid >= 0 && d->product_id != c.pid) return false;
    switch (c.kind) {
    case HidKnobKind::radial: return d->usage_page == 0x01 && d->usage == 0x0E;
    case HidKnobKind::consumer: return d->usage_page == 0x0C && d->usage == 0x01;
    case HidKnobKind::shuttle:
        return c.vid >= 0 || (d->vendor_id == kShuttleXpressVid && d->product_id == kShuttleXpressPid);
    case HidKnobKind::automatic: return true;
    }
    return false;
}

// The first hidraw node that matches, or "".
std::string find_device(const HidConfig& c, HidKnobKind* kind) {
    std::string path;
    hid_device_info* list = hid_enumerate(c.vid >= 0 ? uint16_t(c.vid) : 0, c.pid >= 0 ? uint16_t(c.pid) : 0);
    for (hid_device_info* d = list; d; d = d->next) {
        if (!d->path || !matches(d, c)) continue;
        path = d->path;
        *kind = c.kind;
        if (*kind == HidKnobKind::automatic && d->vendor_id == kShuttleXpressVid && d->product_id == kShuttleXpressPid)
            *kind = HidKnobKind::shuttle;
        break;
    }
    hid_free_enumeration(list);
    return path;
}

class HidInput final : public InputBackend {
public:
    HidInput(const HidConfig& config, const InputOptions& options, int epfd)
        : config_(config), options_(options), epfd_(epfd), buttons_(int64_t(options.long_press_ms) * 1'000'000),
          reopen_(make_reopener(options.reopen_interval_ms)) {}
    ~HidInput() override {
        close_device();
        ::close(epfd_);
    }
    bool open_device(std::string* error) {
        HidKnobKind kind = HidKnobKind::automatic;
        const std::string path = find_device(config_, &kind);
        if (path.empty()) {
            *error = "hid: no matching device (is it plugged in, and may this user read /dev/hidraw*?)";
            return false;
        }
        std::vector<uint8_t> descriptor;
        HidReportLayout layout;
        std::string e;
        if (!read_hidraw_descriptor(path, &descriptor, &e) ||
            !parse_hid_descriptor(descriptor.data(), descriptor.size(), &layout, &e) ||
            !decoder_.configure(layout, kind, config_.per_detent, &e)) {
            *error = path + ": " + e;
            return false;
        }
        device_ = hid_open_path(path.c_str());
        if (!device_) {
            *error = "hid: hid_open_path(" + path + ") failed: " + std::strerror(errno);
            return false;
        }
        hid_set_nonblocking(device_, 1);
        doorbell_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        epoll_event ev{};
        ev.events = EPOLLIN;
        if (doorbell_ < 0 || epoll_ctl(epfd_, EPOLL_CTL_ADD, doorbell_, &ev) != 0) {
            *error = "hid: cannot watch " + path + ": " + std::strerror(errno);
            close_device();
            return false;
        }
        path_ = path;
        return true;
    }
    const char* name() const override { return "hid"; }
    int fd() const override { return epfd_; }
    int64_t next_deadline_ns() const override { return device_ ? buttons_.next_deadline() : reopen_deadline(reopen_); }
    void dispatch(int64_t now_ns, std::vector<InputEvent>* out) override {
        if (!device_) {
            if (!reopen_due(reopen_, now_ns)) return;
            std::string error;
            if (!reopen_result(reopen_, open_device(&error), now_ns, out)) return;
            PL_INFO("input: hid knob back on %s", path_.c_str());
        }
        uint8_t buf[256];
        for (;;) { // drain the doorbell first (see the top of this file)
            const ssize_t n = ::read(doorbell_, buf, sizeof buf);
            if (n > 0) continue;
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
            lose(now_ns, out); // 0 or an error such as ENODEV: the device went away
            return;
        }
        for (;;) {
            const int n = hid_read(device_, buf, sizeof buf);
            if (n == 0) break;
            if (n < 0) {
                lose(now_ns, out);
                return;
            }
            const int64_t t = monotonic_now_ns(); // hidraw reports carry no timestamp
            if (decoder_.decode(buf, size_t(n), t, out)) buttons_.set(decoder_.pressed(), t, out);
        }
        buttons_.poll(now_ns, out);
    }
    InputHealth health() const override {
        InputHealth h;
        h.reconnects = reopen_.reconnects;
        h.reports_rejected = decoder_.counters().reports_rejected;
        return h;
    }
    bool connected() const override { return device_ != nullptr; }
    const HidKnobDecoder& decoder() const { return decoder_; }
    const std::string& path() const { return path_; }

private:
    void close_device() {
        if (doorbell_ >= 0) {
            epoll_ctl(epfd_, EPOLL_CTL_DEL, doorbell_, nullptr);
            ::close(doorbell_);
        }
        doorbell_ = -1;
        if (device_) hid_close(device_);
        device_ = nullptr;
    }
    void lose(int64_t now_ns, std::vector<InputEvent>* out) {
        PL_WARN("input: hid knob %s lost; looking for it every %d ms", path_.c_str(), options_.reopen_interval_ms);
        close_device();
        buttons_.lose(now_ns, out);
        decoder_.reset();
        reopen_lost(reopen_, now_ns, out);
    }
    HidConfig config_;
    InputOptions options_;
    int epfd_;
    hid_device* device_ = nullptr;
    int doorbell_ = -1;
    std::string path_;
    HidKnobDecoder decoder_;
    ButtonTracker buttons_;
    Reopener reopen_;
};

} // namespace

std::unique_ptr<InputBackend> open_hid_input(const HidConfig& config, const InputOptions& options, std::string* error) {
    static const bool initialised = hid_init() == 0;
    if (!initialised) {
        *error = "hid: hid_init failed";
        return nullptr;
    }
    const int epfd = epoll_create1(EPOLL_CLOEXEC);
    if (epfd < 0) {
        *error = std::string("hid: epoll_create1: ") + std::strerror(errno);
        return nullptr;
    }
    auto backend = std::make_unique<HidInput>(config, options, epfd);
    if (!backend->open_device(error)) return nullptr;
    PL_INFO("input: hid knob %s: %s", backend->path().c_str(), backend->decoder().describe().c_str());
    return backend;
}

} // namespace pl
