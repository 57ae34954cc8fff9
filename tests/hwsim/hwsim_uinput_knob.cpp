// hwsim_uinput_knob.cpp: a kernel input device made through /dev/uinput that plays what a knob's
// kernel driver sends, for the evdev tests of the hwsim lane (docs/hwsim.md):
//   --type rotary-rel-x   the rotary-encoder driver with linux,relative-axis on REL_X (name
//                         "rotary@0", bus host): one REL_X +-1 and SYN_REPORT a step
//   --type rotary-dial    the same driver with linux,axis = REL_DIAL
//   --type powermate      a Griffin PowerMate (USB 077d:0410): REL_DIAL +-1 a notch, BTN_0
// Steps, in order (the device is created by the first plug):
//   plug                  create the device; waits until another process has its event node open
//   unplug                destroy it (the reader gets ENODEV)
//   turn N                N steps (sign = direction), --step-ms apart (default 10)
//   click                 BTN_0 down, 60 ms, up (powermate)
//   wait MS | wait-file PATH
//   expect-grabbed        the node is grabbed by another process: our EVIOCGRAB fails with EBUSY,
//                         and a reader of ours sees nothing of one step turned then (turn 1)
//   type T                the next plug is a device of type T (same name)
// Prints one line a step; exits 1 with a message naming the step that failed.
#include <fcntl.h>
#include <linux/input.h>
#include <linux/uinput.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Options {
    std::string type = "rotary-rel-x";
    int step_ms = 10;
    int open_timeout_ms = 120000;
};

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

[[noreturn]] void die(const std::string& message) {
    std::fprintf(stderr, "hwsim_uinput_knob: %s\n", message.c_str());
    std::exit(1);
}

bool opened_by_another_process(const std::string& node) {
    std::error_code ec;
    const std::string self = std::to_string(getpid());
    for (const auto& proc : fs::directory_iterator("/proc", ec)) {
        const std::string pid = proc.path().filename().string();
        if (pid == self || pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::error_code fd_ec;
        for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
            std::error_code link_ec;
            if (fs::read_symlink(fd.path(), link_ec).string() == node) return true;
        }
    }
    return false;
}

class Knob {
public:
    explicit Knob(const Options& o) : o_(o) {}
    void set_type(const std::string& type) { o_.type = type; }
    ~Knob() { unplug(); }

    void plug() {
        fd_ = open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) die(std::string("/dev/uinput: ") + std::strerror(errno) + " (modprobe uinput?)");
        const bool powermate = o_.type == "powermate";
        axis_ = o_.type == "rotary-rel-x" ? REL_X : REL_DIAL;
        ioctl(fd_, UI_SET_EVBIT, EV_REL);
        ioctl(fd_, UI_SET_RELBIT, axis_);
        if (powermate) {
            ioctl(fd_, UI_SET_EVBIT, EV_KEY);
            ioctl(fd_, UI_SET_KEYBIT, BTN_0);
        }
        uinput_setup setup{};
        setup.id.bustype = powermate ? BUS_USB : BUS_HOST;
        setup.id.vendor = powermate ? 0x077d : 0;
        setup.id.product = powermate ? 0x0410 : 0;
        std::snprintf(setup.name, sizeof setup.name, "%s", powermate ? "Griffin PowerMate" : "rotary@0");
        if (ioctl(fd_, UI_DEV_SETUP, &setup) < 0 || ioctl(fd_, UI_DEV_CREATE) < 0)
            die(std::string("UI_DEV_CREATE: ") + std::strerror(errno));
        char sys[64] = {};
        if (ioctl(fd_, UI_GET_SYSNAME(sizeof sys), sys) < 0) die(std::string("UI_GET_SYSNAME: ") + std::strerror(errno));
        node_.clear();
        for (int i = 0; i < 100 && node_.empty(); ++i) { // devtmpfs makes the node; no udevd here
            std::error_code ec;
            for (const auto& e : fs::directory_iterator(fs::path("/sys/devices/virtual/input") / sys, ec))
                if (e.path().filename().string().rfind("event", 0) == 0)
                    node_ = "/dev/input/" + e.path().filename().string();
            if (node_.empty() || access(node_.c_str(), F_OK) != 0) {
                node_.clear();
                sleep_ms(20);
            }
        }
        if (node_.empty()) die(std::string("no event node for ") + sys);
        std::printf("plug: '%s' on %s\n", setup.name, node_.c_str());
        std::fflush(stdout);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o_.open_timeout_ms);
        while (!opened_by_another_process(node_)) {
            if (std::chrono::steady_clock::now() > deadline) die("plug: no other process opened " + node_);
            sleep_ms(20);
        }
        std::printf("plug: %s opened by the reader\n", node_.c_str());
        std::fflush(stdout);
    }
    void unplug() {
        if (fd_ < 0) return;
        ioctl(fd_, UI_DEV_DESTROY);
        close(fd_);
        fd_ = -1;
        std::printf("unplug\n");
        std::fflush(stdout);
    }
    void emit(uint16_t type, uint16_t code, int32_t value) {
        input_event ev{};
        ev.type = type;
        ev.code = code;
        ev.value = value;
        if (write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) die(std::string("write: ") + std::strerror(errno));
    }
    void turn(int n) {
        if (fd_ < 0) die("turn before plug");
        for (int i = 0; i < std::abs(n); ++i) {
            emit(EV_REL, axis_, n > 0 ? 1 : -1);
            emit(EV_SYN, SYN_REPORT, 0);
            sleep_ms(o_.step_ms);
        }
        std::printf("turn %d\n", n);
        std::fflush(stdout);
    }
    void click() {
        if (fd_ < 0 || o_.type != "powermate") die("click needs a plugged powermate");
        emit(EV_KEY, BTN_0, 1);
        emit(EV_SYN, SYN_REPORT, 0);
        sleep_ms(60);
        emit(EV_KEY, BTN_0, 0);
        emit(EV_SYN, SYN_REPORT, 0);
        std::printf("click\n");
        std::fflush(stdout);
    }
    void expect_grabbed() {
        const int r = open(node_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (r < 0) die(node_ + ": " + std::strerror(errno));
        if (ioctl(r, EVIOCGRAB, 1) == 0) die("expect-grabbed: our EVIOCGRAB on " + node_ + " succeeded: nobody holds it");
        if (errno != EBUSY) die(std::string("expect-grabbed: EVIOCGRAB: ") + std::strerror(errno));
        turn(1); // one step the grabbing reader gets and we must not
        sleep_ms(100);
        input_event ev{};
        int seen = 0;
        while (read(r, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev)) ++seen;
        close(r);
        if (seen) die("expect-grabbed: a second reader saw " + std::to_string(seen) + " events of a grabbed device");
        std::printf("expect-grabbed: EVIOCGRAB busy, a second reader saw 0 events\n");
        std::fflush(stdout);
    }

private:
    Options o_;
    int fd_ = -1;
    uint16_t axis_ = REL_X;
    std::string node_;
};

int number(const char* text, const char* what) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (!end || *end) die(std::string(what) + ": not a number: '" + text + "'");
    return static_cast<int>(v);
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    int i = 1;
    for (; i + 1 < argc && std::strncmp(argv[i], "--", 2) == 0; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--type") o.type = argv[i + 1];
        else if (flag == "--step-ms") o.step_ms = number(argv[i + 1], "--step-ms");
        else if (flag == "--open-timeout-ms") o.open_timeout_ms = number(argv[i + 1], "--open-timeout-ms");
        else die("unknown option " + flag);
    }
    auto check_type = [](const std::string& t) {
        if (t != "rotary-rel-x" && t != "rotary-dial" && t != "powermate")
            die("type: rotary-rel-x, rotary-dial or powermate, not '" + t + "'");
    };
    check_type(o.type);
    if (i >= argc) {
        std::fprintf(stderr, "usage: hwsim_uinput_knob [--type T] [--step-ms N] STEP...\n");
        return 2;
    }
    Knob knob(o);
    for (; i < argc; ++i) {
        const std::string step = argv[i];
        if (step == "plug") knob.plug();
        else if (step == "unplug") knob.unplug();
        else if (step == "click") knob.click();
        else if (step == "expect-grabbed") knob.expect_grabbed();
        else if (step == "turn" && i + 1 < argc) knob.turn(number(argv[++i], "turn"));
        else if (step == "type" && i + 1 < argc) {
            check_type(argv[i + 1]);
            knob.set_type(argv[++i]);
        }
        else if (step == "wait" && i + 1 < argc) sleep_ms(number(argv[++i], "wait"));
        else if (step == "wait-file" && i + 1 < argc) {
            const char* path = argv[++i];
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o.open_timeout_ms);
            while (access(path, F_OK) != 0) {
                if (std::chrono::steady_clock::now() > deadline) die(std::string("wait-file ") + path + ": timeout");
                sleep_ms(20);
            }
        } else die("unknown step '" + step + "'");
    }
    return 0;
}
