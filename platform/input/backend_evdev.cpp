// backend_evdev.cpp: kernel input devices through libevdev: the rotary-encoder driver
// (dtoverlay=rotary-encoder: REL_X, or ABS_X with rollover), the Griffin PowerMate (REL_DIAL +
// BTN_0) and knobs that send volume keys. The device is grabbed (EVIOCGRAB) so the console or
// a desktop does not also react, and its clock is set to CLOCK_MONOTONIC (evdev's default is
// CLOCK_REALTIME). The translation itself is evdev_translate.cpp.
#include <dirent.h>
#include <fcntl.h>
#include <sys/epoll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>

#include <libevdev/libevdev.h>

#include "base/log.h"
#include "input/backend_config.h"
#include "input/evdev_translate.h"
#include "input/reopener.h"

namespace pl {

namespace {

std::vector<std::string> list_event_nodes() {
    std::vector<std::string> paths;
    if (DIR* d = opendir("/dev/input")) {
        while (dirent* e = readdir(d))
            if (std::strncmp(e->d_name, "event", 5) == 0) paths.push_back(std::string("/dev/input/") + e->d_name);
        closedir(d);
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

class EvdevInput final : public InputBackend {
public:
    EvdevInput(const EvdevConfig& config, const InputOptions& options, int epfd)
        : config_(config), options_(options), epfd_(epfd), translator_(long_ns()),
          reopen_(make_reopener(options.reopen_interval_ms)) {}
    ~EvdevInput() override {
        close_device();
        ::close(epfd_);
    }
    bool open_device(std::string* error) {
        std::vector<std::string> candidates = config_.path.empty() ? list_event_nodes() : std::vector<std::string>{config_.path};
        std::vector<std::string> seen; // what each node was, for the error (evdev_no_match_error)
        for (const std::string& path : candidates) {
            const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
            if (fd < 0) {
                seen.push_back(path + ": " + std::strerror(errno));
                continue;
            }
            libevdev* dev = nullptr;
            if (libevdev_new_from_fd(fd, &dev) < 0) {
                ::close(fd);
                seen.push_back(path + ": not an evdev device");
                continue;
            }
            const char* name = libevdev_get_name(dev);
            if (!config_.name.empty() && (!name || !std::strstr(name, config_.name.c_str()))) {
                seen.push_back(path + " '" + (name ? name : "") + "'");
                libevdev_free(dev);
                ::close(fd);
                continue;
            }
            if (options_.grab && libevdev_grab(dev, LIBEVDEV_GRAB) < 0)
                PL_WARN("input: cannot grab %s (another program holds it?)", path.c_str());
            if (libevdev_set_clock_id(dev, CLOCK_MONOTONIC) < 0)
                PL_WARN("input: %s: cannot switch to CLOCK_MONOTONIC timestamps", path.c_str());
            epoll_event ev{};
            ev.events = EPOLLIN;
            if (epoll_ctl(epfd_, EPOLL_CTL_ADD, fd, &ev) != 0) {
                seen.push_back(path + ": epoll_ctl: " + std::strerror(errno));
                libevdev_free(dev);
                ::close(fd);
                continue;
            }
            EvdevAxisRange abs_x;
            if (libevdev_has_event_code(dev, EV_ABS, ABS_X)) {
                abs_x.present = true;
                abs_x.minimum = libevdev_get_abs_minimum(dev, ABS_X);
                abs_x.maximum = libevdev_get_abs_maximum(dev, ABS_X);
            }
            const bool shuttle = name && std::strstr(name, "Contour Design Shuttle") != nullptr;
            translator_ = EvdevTranslator(long_ns(), abs_x, shuttle);
            fd_ = fd;
            dev_ = dev;
            path_ = path;
            device_name_ = name ? name : "?";
            return true;
        }
        *error = evdev_no_match_error(config_.name, seen);
        return false;
    }
    const char* name() const override { return "evdev"; }
    int fd() const override { return epfd_; }
    int64_t next_deadline_ns() const override { return dev_ ? translator_.next_deadline() : reopen_deadline(reopen_); }
    void dispatch(int64_t now_ns, std::vector<InputEvent>* out) override {
        if (!dev_) {
            if (!reopen_due(reopen_, now_ns)) return;
            std::string error;
            if (!reopen_result(reopen_, open_device(&error), now_ns, out)) return;
            PL_INFO("input: evdev knob back on %s", path_.c_str());
        }
        unsigned flag = LIBEVDEV_READ_FLAG_NORMAL;
        for (;;) {
            input_event ev{};
            const int rc = libevdev_next_event(dev_, flag, &ev);
            if (rc == -EAGAIN) {
                if (flag == LIBEVDEV_READ_FLAG_SYNC) { // replay done: back to normal reads
                    flag = LIBEVDEV_READ_FLAG_NORMAL;
                    continue;
                }
                break;
            }
            if (rc < 0) {
                lose(now_ns, out, -rc);
                return;
            }
            if (rc == LIBEVDEV_READ_STATUS_SYNC) flag = LIBEVDEV_READ_FLAG_SYNC; // ev is SYN_DROPPED, then the replay
            const int64_t t = int64_t(ev.input_event_sec) * 1'000'000'000 + int64_t(ev.input_event_usec) * 1000;
            translator_.feed(ev.type, ev.code, ev.value, t, out);
        }
        translator_.poll(now_ns, out);
    }
    InputHealth health() const override {
        InputHealth h;
        h.lost_events = translator_.lost_events();
        h.reconnects = reopen_.reconnects;
        return h;
    }
    bool connected() const override { return dev_ != nullptr; }
    const std::string& path() const { return path_; }
    const std::string& device_name() const { return device_name_; }

private:
    int64_t long_ns() const { return int64_t(options_.long_press_ms) * 1'000'000; }
    void close_device() {
        if (dev_) {
            epoll_ctl(epfd_, EPOLL_CTL_DEL, fd_, nullptr);
            libevdev_free(dev_);
            ::close(fd_);
        }
        dev_ = nullptr;
        fd_ = -1;
    }
    void lose(int64_t now_ns, std::vector<InputEvent>* out, int err) {
        PL_WARN("input: evdev knob %s lost (%s); looking for it every %d ms", path_.c_str(), std::strerror(err),
                options_.reopen_interval_ms);
        close_device();
        translator_.lose(now_ns, out);
        reopen_lost(reopen_, now_ns, out);
    }
    EvdevConfig config_;
    InputOptions options_;
    int epfd_;
    int fd_ = -1;
    libevdev* dev_ = nullptr;
    std::string path_, device_name_;
    EvdevTranslator translator_;
    Reopener reopen_;
};

} // namespace

std::unique_ptr<InputBackend> open_evdev_input(const EvdevConfig& config, const InputOptions& options, std::string* error) {
    const int epfd = epoll_create1(EPOLL_CLOEXEC);
    if (epfd < 0) {
        *error = std::string("evdev: epoll_create1: ") + std::strerror(errno);
        return nullptr;
    }
    auto backend = std::make_unique<EvdevInput>(config, options, epfd);
    if (!backend->open_device(error)) return nullptr;
    PL_INFO("input: evdev knob '%s' on %s", backend->device_name().c_str(), backend->path().c_str());
    return backend;
}

} // namespace pl
