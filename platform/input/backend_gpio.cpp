// backend_gpio.cpp: a quadrature encoder (+ optional push button) on GPIO lines through
// libgpiod. One adapter, two implementations chosen at compile time from libgpiod's
// pkg-config version: v1 (1.6, Debian 12 / Raspberry Pi OS bookworm; one event fd per line)
// and v2 (2.x, Debian 13; one request, one fd, edge-event buffer, kernel debounce, seqnos).
// Everything above the system calls (decoding, debounce, v1 merge) lives in quadrature.cpp.
#include <dirent.h>
#include <fcntl.h>
#include <sys/epoll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <gpiod.h>

#include "base/log.h"
#include "input/backend_config.h"
#include "input/reopener.h"

namespace pl {

namespace {

// v1 only: an edge is fed once every line's queue has been read past its time, so edges of A
// and B read fd by fd still reach the decoder in timestamp order (see merge_line_edges).
constexpr int64_t kMergeWindowNs = 2'000'000;

bool parse_offset(const std::string& s, unsigned* out) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 6) return false;
    *out = unsigned(std::strtoul(s.c_str(), nullptr, 10));
    return true;
}

// /dev/gpiochip* in name order.
std::vector<std::string> list_gpiochips() {
    std::vector<std::string> paths;
    if (DIR* d = opendir("/dev")) {
        while (dirent* e = readdir(d))
            if (std::strncmp(e->d_name, "gpiochip", 8) == 0) paths.push_back(std::string("/dev/") + e->d_name);
        closedir(d);
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

struct LineIds {
    unsigned offset[3] = {0, 0, 0}; // a, b, sw
    int count = 2;
};

#if PL_GPIOD_V2
// ---------------------------------------------------------------- libgpiod v2
class GpioLines {
public:
    ~GpioLines() { close(-1); }
    bool open(const GpioConfig& c, const std::string& consumer, int epfd, std::string* error) {
        chip_ = open_chip(c.chip, error);
        if (!chip_) return false;
        LineIds ids;
        if (!find_line(c.a, &ids.offset[0], error) || !find_line(c.b, &ids.offset[1], error)) return fail();
        if (!c.sw.empty()) {
            if (!find_line(c.sw, &ids.offset[2], error)) return fail();
            ids.count = 3;
        }
        gpiod_line_settings* ab = gpiod_line_settings_new();
        gpiod_line_settings* sw = gpiod_line_settings_new();
        gpiod_line_config* lc = gpiod_line_config_new();
        gpiod_request_config* rc = gpiod_request_config_new();
        bool ok = ab && sw && lc && rc;
        if (ok) {
            for (gpiod_line_settings* s : {ab, sw}) {
                gpiod_line_settings_set_direction(s, GPIOD_LINE_DIRECTION_INPUT);
                gpiod_line_settings_set_edge_detection(s, GPIOD_LINE_EDGE_BOTH);
                gpiod_line_settings_set_event_clock(s, GPIOD_LINE_CLOCK_MONOTONIC);
                switch (c.bias) {
                case GpioBias::pull_up: gpiod_line_settings_set_bias(s, GPIOD_LINE_BIAS_PULL_UP); break;
                case GpioBias::pull_down: gpiod_line_settings_set_bias(s, GPIOD_LINE_BIAS_PULL_DOWN); break;
                case GpioBias::disable: gpiod_line_settings_set_bias(s, GPIOD_LINE_BIAS_DISABLED); break;
                case GpioBias::as_is: break;
                }
            }
            // The kernel debounces the button (in hardware where the chip can, else in
            // software); A and B stay raw because the quadrature table handles their bounce.
            gpiod_line_settings_set_debounce_period_us(sw, static_cast<unsigned long>(c.encoder.debounce_ns / 1000));
            ok = gpiod_line_config_add_line_settings(lc, ids.offset, 2, ab) == 0 &&
                 (ids.count < 3 || gpiod_line_config_add_line_settings(lc, &ids.offset[2], 1, sw) == 0);
            gpiod_request_config_set_consumer(rc, consumer.c_str());
            gpiod_request_config_set_event_buffer_size(rc, 1024);
            if (ok) request_ = gpiod_chip_request_lines(chip_, rc, lc);
            ok = ok && request_ != nullptr;
        }
        const int saved = errno;
        gpiod_request_config_free(rc);
        gpiod_line_config_free(lc);
        gpiod_line_settings_free(sw);
        gpiod_line_settings_free(ab);
        if (!ok) {
            *error = "gpio: cannot request lines on " + c.chip + ": " + std::strerror(saved);
            return fail();
        }
        buffer_ = gpiod_edge_event_buffer_new(64);
        if (!buffer_) {
            *error = "gpio: cannot allocate the edge event buffer";
            return fail();
        }
        ids_ = ids;
        const int fd = gpiod_line_request_get_fd(request_);
        fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
        epoll_event ev{};
        ev.events = EPOLLIN;
        ev.data.fd = fd;
        if (epoll_ctl(epfd, EPOLL_CTL_ADD, fd, &ev) != 0) {
            *error = std::string("gpio: epoll_ctl: ") + std::strerror(errno);
            return fail();
        }
        // The kernel numbers a request's events from 1 (global_seqno), so a loss is counted
        // from the very first event on.
        last_seqno_ = 0;
        return true;
    }
    void close(int epfd) {
        if (request_ && epfd >= 0) epoll_ctl(epfd, EPOLL_CTL_DEL, gpiod_line_request_get_fd(request_), nullptr);
        if (buffer_) gpiod_edge_event_buffer_free(buffer_);
        if (request_) gpiod_line_request_release(request_);
        if (chip_) gpiod_chip_close(chip_);
        buffer_ = nullptr;
        request_ = nullptr;
        chip_ = nullptr;
    }
    // The line's physical level (0/1; no active-low is configured), -1 if it cannot be read.
    int level(int index) const {
        if (index >= ids_.count) return -1;
        const gpiod_line_value v = gpiod_line_request_get_value(request_, ids_.offset[index]);
        if (v == GPIOD_LINE_VALUE_ERROR) return -1;
        return v == GPIOD_LINE_VALUE_ACTIVE ? 1 : 0;
    }
    // Reads every pending edge (already in kernel order). False: the device is gone.
    bool read(std::vector<LineEdge>* out, uint64_t* lost) {
        for (;;) {
            const int n = gpiod_line_request_read_edge_events(request_, buffer_, 64);
            if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
            for (int k = 0; k < n; ++k) {
                gpiod_edge_event* e = gpiod_edge_event_buffer_get_event(buffer_, static_cast<unsigned long>(k));
                const unsigned long seq = gpiod_edge_event_get_global_seqno(e);
                // The kernel's fifo overflowed: it dropped the oldest events (linereq_put_event).
                if (seq > last_seqno_ + 1) *lost += seq - last_seqno_ - 1;
                last_seqno_ = seq;
                const unsigned off = gpiod_edge_event_get_line_offset(e);
                LineEdge edge;
                edge.line = off == ids_.offset[0] ? EncoderLine::a : off == ids_.offset[1] ? EncoderLine::b : EncoderLine::sw;
                edge.level = gpiod_edge_event_get_event_type(e) == GPIOD_EDGE_EVENT_RISING_EDGE ? 1 : 0;
                edge.t_ns = static_cast<int64_t>(gpiod_edge_event_get_timestamp_ns(e));
                out->push_back(edge);
            }
            if (n < 64) return true;
        }
    }
    static constexpr bool needs_merge = false;
    const std::string& chip_path() const { return chip_path_; }

private:
    bool fail() {
        close(-1);
        return false;
    }
    gpiod_chip* open_chip(const std::string& name, std::string* error) {
        if (!name.empty() && name[0] == '/') {
            gpiod_chip* chip = gpiod_chip_open(name.c_str());
            if (!chip) {
                *error = "gpio: cannot open " + name + ": " + std::strerror(errno);
                return nullptr;
            }
            chip_path_ = name;
            gpiod_chip_info* info = gpiod_chip_get_info(chip);
            num_lines_ = info ? static_cast<unsigned>(gpiod_chip_info_get_num_lines(info)) : 0;
            if (info) gpiod_chip_info_free(info);
            return chip;
        }
        for (const std::string& path : list_gpiochips()) {
            gpiod_chip* chip = gpiod_chip_open(path.c_str());
            if (!chip) continue;
            gpiod_chip_info* info = gpiod_chip_get_info(chip);
            const bool match = info && (name == gpiod_chip_info_get_label(info) || name == gpiod_chip_info_get_name(info));
            if (info) {
                num_lines_ = static_cast<unsigned>(gpiod_chip_info_get_num_lines(info));
                gpiod_chip_info_free(info);
            }
            if (match) {
                chip_path_ = path;
                return chip;
            }
            gpiod_chip_close(chip);
        }
        *error = "gpio: no gpiochip with label '" + name + "'";
        return nullptr;
    }
    bool find_line(const std::string& name, unsigned* offset, std::string* error) {
        if (parse_offset(name, offset)) {
            if (*offset < num_lines_) return true;
            *error = "gpio: no line " + name + " on " + chip_path_ + " (" + std::to_string(num_lines_) + " lines)";
            return false;
        }
        const int off = gpiod_chip_get_line_offset_from_name(chip_, name.c_str());
        if (off < 0) {
            *error = "gpio: no line named '" + name + "'";
            return false;
        }
        *offset = static_cast<unsigned>(off);
        return true;
    }
    gpiod_chip* chip_ = nullptr;
    std::string chip_path_;
    gpiod_line_request* request_ = nullptr;
    gpiod_edge_event_buffer* buffer_ = nullptr;
    LineIds ids_;
    unsigned num_lines_ = 0;
    unsigned long last_seqno_ = 0;
};
#else
// ---------------------------------------------------------------- libgpiod v1
class GpioLines {
public:
    ~GpioLines() { close(-1); }
    bool open(const GpioConfig& c, const std::string& consumer, int epfd, std::string* error) {
        epfd_ = epfd;
        chip_ = open_chip(c.chip, error);
        if (!chip_) return false;
        const std::string* names[3] = {&c.a, &c.b, &c.sw};
        count_ = c.sw.empty() ? 2 : 3;
        for (int k = 0; k < count_; ++k) {
            lines_[k] = find_line(*names[k], error);
            if (!lines_[k]) return fail();
        }
        int flags = 0;
        switch (c.bias) {
        case GpioBias::pull_up: flags = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP; break;
        case GpioBias::pull_down: flags = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN; break;
        case GpioBias::disable: flags = GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE; break;
        case GpioBias::as_is: break;
        }
        for (int k = 0; k < count_; ++k) {
            if (gpiod_line_request_both_edges_events_flags(lines_[k], consumer.c_str(), flags) != 0) {
                *error = "gpio: cannot request line '" + *names[k] + "' for edge events: " + std::strerror(errno);
                return fail();
            }
            const int fd = gpiod_line_event_get_fd(lines_[k]);
            fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
            epoll_event ev{};
            ev.events = EPOLLIN;
            ev.data.u32 = static_cast<uint32_t>(k);
            if (epoll_ctl(epfd, EPOLL_CTL_ADD, fd, &ev) != 0) {
                *error = std::string("gpio: epoll_ctl: ") + std::strerror(errno);
                return fail();
            }
            fds_[k] = fd;
        }
        return true;
    }
    void close(int epfd) {
        for (int k = 0; k < 3; ++k) {
            if (fds_[k] >= 0 && epfd >= 0) epoll_ctl(epfd, EPOLL_CTL_DEL, fds_[k], nullptr);
            fds_[k] = -1;
            lines_[k] = nullptr;
        }
        if (chip_) gpiod_chip_close(chip_); // releases the requested lines too
        chip_ = nullptr;
    }
    // The line's physical level (0/1; no active-low is configured), -1 if it cannot be read.
    int level(int index) const {
        if (index >= count_ || !lines_[index]) return -1;
        const int v = gpiod_line_get_value(lines_[index]);
        return v < 0 ? -1 : v > 0 ? 1 : 0;
    }
    // Reads every pending edge of each line, fd by fd (ordered per line only). False: gone.
    bool read(std::vector<LineEdge>* out, uint64_t* lost) {
        (void)lost; // the v1 uAPI has no sequence numbers: overflow shows as invalid transitions
        gpiod_line_event events[16];
        // Kernels before 5.7 stamp v1 events with CLOCK_REALTIME: map those onto the monotonic
        // clock (a stamp more than an hour ahead of CLOCK_MONOTONIC cannot be monotonic).
        const int64_t mono = monotonic_now_ns();
        timespec rt{};
        clock_gettime(CLOCK_REALTIME, &rt);
        const int64_t realtime_offset = int64_t(rt.tv_sec) * 1'000'000'000 + rt.tv_nsec - mono;
        for (int k = 0; k < count_; ++k) {
            for (;;) {
                const int n = gpiod_line_event_read_fd_multiple(fds_[k], events, 16);
                if (n < 0) {
                    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
                    return false;
                }
                for (int i = 0; i < n; ++i) {
                    LineEdge e;
                    e.line = static_cast<EncoderLine>(k);
                    e.level = events[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE ? 1 : 0;
                    // Linux >= 5.7 stamps v1 line events with CLOCK_MONOTONIC.
                    e.t_ns = int64_t(events[i].ts.tv_sec) * 1'000'000'000 + events[i].ts.tv_nsec;
                    if (e.t_ns > mono + 3'600'000'000'000) e.t_ns -= realtime_offset;
                    out->push_back(e);
                }
                if (n < 16) break;
            }
        }
        return true;
    }
    static constexpr bool needs_merge = true;
    const std::string& chip_path() const { return chip_path_; }

private:
    bool fail() {
        close(epfd_);
        return false;
    }
    gpiod_chip* open_chip(const std::string& name, std::string* error) {
        if (!name.empty() && name[0] == '/') {
            gpiod_chip* chip = gpiod_chip_open(name.c_str());
            if (!chip) *error = "gpio: cannot open " + name + ": " + std::strerror(errno);
            chip_path_ = name;
            return chip;
        }
        for (const std::string& path : list_gpiochips()) {
            gpiod_chip* chip = gpiod_chip_open(path.c_str());
            if (!chip) continue;
            if (name == gpiod_chip_label(chip) || name == gpiod_chip_name(chip)) {
                chip_path_ = path;
                return chip;
            }
            gpiod_chip_close(chip);
        }
        *error = "gpio: no gpiochip with label '" + name + "'";
        return nullptr;
    }
    gpiod_line* find_line(const std::string& name, std::string* error) {
        unsigned offset = 0;
        gpiod_line* line = nullptr;
        if (parse_offset(name, &offset)) {
            if (offset < gpiod_chip_num_lines(chip_)) line = gpiod_chip_get_line(chip_, offset);
        } else {
            line = gpiod_chip_find_line(chip_, name.c_str());
        }
        if (!line) *error = "gpio: no line '" + name + "' on chip " + gpiod_chip_name(chip_);
        return line;
    }
    gpiod_chip* chip_ = nullptr;
    std::string chip_path_;
    gpiod_line* lines_[3] = {nullptr, nullptr, nullptr};
    int fds_[3] = {-1, -1, -1};
    int count_ = 2;
    int epfd_ = -1;
};
#endif

class GpioInput final : public InputBackend {
public:
    GpioInput(const GpioConfig& config, const InputOptions& options, int epfd)
        : config_(config), options_(options), epfd_(epfd), encoder_(with_button_reads(config.encoder)),
          reopen_(make_reopener(options.reopen_interval_ms)) {}
    ~GpioInput() override {
        lines_.close(epfd_);
        ::close(epfd_);
    }
    bool start(std::string* error) {
        if (!lines_.open(config_, options_.consumer, epfd_, error)) return false;
        remember_node(monotonic_now_ns());
        start_encoder(monotonic_now_ns());
        PL_INFO("input: gpio encoder on %s (a=%s b=%s%s%s), %d edges/detent, libgpiod %s", config_.chip.c_str(),
                config_.a.c_str(), config_.b.c_str(), config_.sw.empty() ? "" : " sw=", config_.sw.c_str(),
                config_.encoder.quadrature.edges_per_detent, PL_GPIOD_V2 ? "v2" : "v1");
        return true;
    }
    const char* name() const override { return "gpio"; }
    int fd() const override { return epfd_; }
    int64_t next_deadline_ns() const override {
        if (!reopen_.open) return reopen_deadline(reopen_);
        int64_t d = encoder_.next_deadline();
        d = d < 0 ? check_at_ : std::min(d, check_at_);
        if (!pending_.empty()) {
            const int64_t m = pending_.back().t_ns + kMergeWindowNs;
            d = d < 0 ? m : std::min(d, m);
        }
        return d;
    }
    void dispatch(int64_t now_ns, std::vector<InputEvent>* out) override {
        if (!reopen_.open) {
            if (!reopen_due(reopen_, now_ns)) return;
            std::string error;
            if (!reopen_result(reopen_, lines_.open(config_, options_.consumer, epfd_, &error), now_ns, out)) return;
            remember_node(now_ns);
            PL_INFO("input: gpio encoder on %s is back", config_.chip.c_str());
            start_encoder(now_ns);
        }
        epoll_event evs[4];
        const int n = epoll_wait(epfd_, evs, 4, 0);
        bool hangup = false;
        for (int k = 0; k < n; ++k) hangup = hangup || (evs[k].events & (EPOLLHUP | EPOLLERR));
        const int64_t read_start = monotonic_now_ns();
        if (!lines_.read(&pending_, &lost_) || hangup || !node_still_there(now_ns)) {
            lose(now_ns, out);
            return;
        }
        std::vector<LineEdge> ready;
        if (GpioLines::needs_merge) merge_line_edges(&pending_, read_start - kMergeWindowNs, &ready);
        else ready.swap(pending_);
        for (const LineEdge& e : ready) encoder_.edge(e.line, e.level, e.t_ns, out);
        // Timers only up to the oldest edge still held back: a debounce window must not end
        // before chatter stamped inside it has been fed (it would then count as a new press).
        encoder_.poll(pending_.empty() ? now_ns : std::min(now_ns, pending_.front().t_ns - 1), out);
        // A debounce window ended: the button's level is what the line reads now, not the last
        // edge we saw (edges get lost below us). Not while SW edges are held back by the v1
        // merge: they belong before the read, and the next dispatch (their horizon) reads.
        if (encoder_.button_needs_read() && !sw_pending()) {
            const int64_t t_read = monotonic_now_ns(); // before the read: older edges are in it
            const int sw = lines_.level(2);
            if (sw < 0) {
                lose(now_ns, out);
                return;
            }
            const uint64_t corrected = encoder_.button_reads_corrected();
            encoder_.button_level(sw, t_read, out);
            if (encoder_.button_reads_corrected() != corrected)
                PL_INFO("input: gpio %s reads %d at the end of the debounce window, not the last edge's level "
                        "(an edge was lost below us, or came during the read; %llu so far)",
                        config_.sw.c_str(), sw, static_cast<unsigned long long>(encoder_.button_reads_corrected()));
        }
    }
    InputHealth health() const override {
        InputHealth h;
        h.invalid_transitions = encoder_.decoder().invalid_transitions();
        h.bounces_rejected = encoder_.bounces_rejected();
        h.lost_events = lost_;
        h.reconnects = reopen_.reconnects;
        return h;
    }
    bool connected() const override { return reopen_.open; }

private:
    static EncoderConfig with_button_reads(EncoderConfig c) {
        c.button_read_at_window_end = true;
        return c;
    }
    void start_encoder(int64_t now_ns) {
        // A line that cannot be read at open counts as low, as before (the first edge fixes it).
        auto lv = [&](int k) { return std::max(lines_.level(k), 0); };
        encoder_.start(lv(0), lv(1), lv(2), now_ns);
    }
    bool sw_pending() const {
        return std::any_of(pending_.begin(), pending_.end(), [](const LineEdge& e) { return e.line == EncoderLine::sw; });
    }
    // Kernels before 6.7 neither wake nor fail a line fd whose chip went away (a gpio-sim chip
    // taken down, an unbound driver): the loss is only seen as the chip's /dev node vanishing
    // or being reused, so that is checked every reopen interval while the device is open.
    void remember_node(int64_t now_ns) {
        struct stat st{};
        node_ok_ = stat(lines_.chip_path().c_str(), &st) == 0;
        node_dev_ = st.st_rdev;
        node_ino_ = st.st_ino;
        check_at_ = now_ns + int64_t(options_.reopen_interval_ms) * 1'000'000;
    }
    bool node_still_there(int64_t now_ns) {
        if (now_ns < check_at_) return true;
        check_at_ = now_ns + int64_t(options_.reopen_interval_ms) * 1'000'000;
        struct stat st{};
        if (stat(lines_.chip_path().c_str(), &st) != 0) {
            errno = ENODEV;
            return false;
        }
        if (node_ok_ && (st.st_rdev != node_dev_ || st.st_ino != node_ino_)) {
            errno = ENODEV;
            return false;
        }
        return true;
    }
    void lose(int64_t now_ns, std::vector<InputEvent>* out) {
        PL_WARN("input: gpio encoder on %s lost (%s); retrying every %d ms", config_.chip.c_str(), std::strerror(errno),
                options_.reopen_interval_ms);
        lines_.close(epfd_);
        pending_.clear();
        encoder_.lose(now_ns, out);
        reopen_lost(reopen_, now_ns, out);
    }
    GpioConfig config_;
    InputOptions options_;
    int epfd_;
    GpioLines lines_;
    EncoderCore encoder_;
    std::vector<LineEdge> pending_;
    Reopener reopen_;
    int64_t check_at_ = 0;
    bool node_ok_ = false;
    dev_t node_dev_ = 0;
    ino_t node_ino_ = 0;
    uint64_t lost_ = 0;
};

} // namespace

std::unique_ptr<InputBackend> open_gpio_input(const GpioConfig& config, const InputOptions& options, std::string* error) {
    if (!valid_quadrature_config(config.encoder.quadrature)) {
        *error = "gpio: invalid step mode or rest state";
        return nullptr;
    }
    const int epfd = epoll_create1(EPOLL_CLOEXEC);
    if (epfd < 0) {
        *error = std::string("gpio: epoll_create1: ") + std::strerror(errno);
        return nullptr;
    }
    auto backend = std::make_unique<GpioInput>(config, options, epfd);
    if (!backend->start(error)) return nullptr;
    return backend;
}

} // namespace pl
