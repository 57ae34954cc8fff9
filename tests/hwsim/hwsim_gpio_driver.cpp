// hwsim_gpio_driver.cpp: turns a simulated rotary encoder for the hardware-simulation lane
// (docs/hwsim.md). It writes quadrature sequences, contact bounce and button presses to
// gpio-sim lines through their sysfs `pull` attributes (the chip is found by its configfs label
// and the lines by name), or, on a real board wired in loopback, to libgpiod output lines.
//
// Edges are spaced --edge-us apart on an absolute CLOCK_MONOTONIC schedule: gpio-sim's irq_sim
// drops edges that arrive while the interrupt is still masked, so anything under ~50 us loses
// events in the simulator itself (a real interrupt controller would latch them).
//
// Direction: clockwise means A leads B. In (A,B) notation one clockwise cycle is
// 00 -> 10 -> 11 -> 01 -> 00; a detent is 4, 2 or 1 of those transitions (--steps).
#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#ifdef HWSIM_HAVE_GPIOD_V1
#include <gpiod.h>
#endif

namespace {

namespace fs = std::filesystem;

struct DriverOptions {
    std::string label = "panolight-sim";
    std::string line_a = "ENC_A";
    std::string line_b = "ENC_B";
    std::string line_sw = "ENC_SW";
    std::string gpiod_chip; // non-empty: drive libgpiod outputs on this chip instead of gpio-sim
    long edge_us = 80;
    long detent_ms = 20;
    int bounce = 0; // at most this many extra toggle pairs per transition (random 0..bounce)
    int bounce_exact = 0; // exactly this many (overrides bounce): e.g. to overflow v1's kfifo
    unsigned seed = 1;
    int steps = 4;        // transitions per detent: 4 (full), 2 (half), 1 (quarter)
    int rest = 3;         // rest state (A<<1 | B) for steps=4: 0b11 or 0b00
    bool sw_active_low = true;
};

// One output line: a gpio-sim sysfs `pull` attribute or a libgpiod output.
class LineWriter {
public:
    virtual ~LineWriter() = default;
    virtual bool set(int level, std::string* error) = 0;
    virtual int level() const = 0;
};

class SimPullLine final : public LineWriter {
public:
    SimPullLine(int fd, std::string path, int initial) : fd_(fd), path_(std::move(path)), level_(initial) {}
    ~SimPullLine() override { ::close(fd_); }
    SimPullLine(const SimPullLine&) = delete;
    SimPullLine& operator=(const SimPullLine&) = delete;
    bool set(int level, std::string* error) override {
        const char* text = level ? "pull-up" : "pull-down";
        if (::pwrite(fd_, text, std::strlen(text), 0) < 0) {
            *error = path_ + ": " + std::strerror(errno);
            return false;
        }
        level_ = level;
        return true;
    }
    int level() const override { return level_; }

private:
    int fd_;
    std::string path_;
    int level_;
};

#ifdef HWSIM_HAVE_GPIOD_V1
class GpiodOutputLine final : public LineWriter {
public:
    explicit GpiodOutputLine(gpiod_line* line, int initial) : line_(line), level_(initial) {}
    ~GpiodOutputLine() override { gpiod_line_release(line_); }
    GpiodOutputLine(const GpiodOutputLine&) = delete;
    GpiodOutputLine& operator=(const GpiodOutputLine&) = delete;
    bool set(int level, std::string* error) override {
        if (gpiod_line_set_value(line_, level) < 0) {
            *error = std::string("gpiod_line_set_value: ") + std::strerror(errno);
            return false;
        }
        level_ = level;
        return true;
    }
    int level() const override { return level_; }

private:
    gpiod_line* line_;
    int level_;
};
#endif

std::string read_trimmed(const fs::path& path) {
    std::ifstream in(path);
    std::string text;
    std::getline(in, text);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

// Finds line `name` of the gpio-sim bank labelled `label` through configfs and opens its
// sysfs pull attribute. The current level is read back from the neighbouring `value`.
std::unique_ptr<LineWriter> open_sim_line(const std::string& label, const std::string& name,
                                          std::string* error) {
    const fs::path configfs = "/sys/kernel/config/gpio-sim";
    std::error_code ec;
    if (!fs::is_directory(configfs, ec)) {
        *error = configfs.string() + " missing (gpio-sim not loaded, or configfs not mounted)";
        return nullptr;
    }
    for (const auto& dev : fs::directory_iterator(configfs, ec)) {
        for (const auto& bank : fs::directory_iterator(dev.path(), ec)) {
            if (!bank.is_directory() || read_trimmed(bank.path() / "label") != label) continue;
            for (const auto& line : fs::directory_iterator(bank.path(), ec)) {
                const std::string dir = line.path().filename().string();
                if (dir.rfind("line", 0) != 0 || read_trimmed(line.path() / "name") != name) continue;
                const fs::path sysfs = fs::path("/sys/devices/platform") /
                                       read_trimmed(dev.path() / "dev_name") /
                                       read_trimmed(bank.path() / "chip_name") /
                                       ("sim_gpio" + dir.substr(4));
                const std::string pull = (sysfs / "pull").string();
                const int fd = ::open(pull.c_str(), O_WRONLY | O_CLOEXEC);
                if (fd < 0) {
                    *error = pull + ": " + std::strerror(errno);
                    return nullptr;
                }
                const int level = read_trimmed(sysfs / "value") == "1" ? 1 : 0;
                return std::make_unique<SimPullLine>(fd, pull, level);
            }
            *error = "gpio-sim chip '" + label + "' has no line named '" + name + "'";
            return nullptr;
        }
    }
    *error = "no gpio-sim chip labelled '" + label + "' under " + configfs.string();
    return nullptr;
}

#ifdef HWSIM_HAVE_GPIOD_V1
std::unique_ptr<LineWriter> open_gpiod_line(const std::string& chip_name, const std::string& name,
                                            int initial, std::string* error) {
    gpiod_chip* chip = gpiod_chip_open_lookup(chip_name.c_str());
    if (!chip) {
        *error = "gpiod: cannot open chip '" + chip_name + "': " + std::strerror(errno);
        return nullptr;
    }
    gpiod_line* line = gpiod_chip_find_line(chip, name.c_str());
    char* end = nullptr;
    const long offset = std::strtol(name.c_str(), &end, 10);
    if (!line && end && *end == '\0' && offset >= 0)
        line = gpiod_chip_get_line(chip, static_cast<unsigned>(offset));
    if (!line || gpiod_line_request_output(line, "hwsim_gpio_driver", initial) < 0) {
        *error = "gpiod: cannot drive line '" + name + "' of '" + chip_name + "': " + std::strerror(errno);
        gpiod_chip_close(chip);
        return nullptr;
    }
    // The chip stays open for the life of the process: the line belongs to it.
    return std::make_unique<GpiodOutputLine>(line, initial);
}
#endif

class EncoderDriver {
public:
    EncoderDriver(const DriverOptions& options, std::unique_ptr<LineWriter> a,
                  std::unique_ptr<LineWriter> b, std::unique_ptr<LineWriter> sw)
        : options_(options), a_(std::move(a)), b_(std::move(b)), sw_(std::move(sw)),
          rng_(options.seed) {
        ::clock_gettime(CLOCK_MONOTONIC, &next_);
    }

    bool rest(std::string* error) {
        const int want_a = (options_.rest >> 1) & 1;
        const int want_b = options_.rest & 1;
        if (a_->level() != want_a && !edge(*a_, want_a, error)) return false;
        if (b_->level() != want_b && !edge(*b_, want_b, error)) return false;
        if (sw_ && !edge(*sw_, options_.sw_active_low ? 1 : 0, error)) return false;
        return true;
    }

    bool turn(long detents, std::string* error) {
        const int dir = detents >= 0 ? 1 : -1;
        for (long i = 0; i < (detents >= 0 ? detents : -detents); ++i) {
            if (i > 0) pause_us(options_.detent_ms * 1000);
            for (int s = 0; s < options_.steps; ++s)
                if (!transition(dir, error)) return false;
            ++detents_;
        }
        return true;
    }

    bool button(bool pressed, std::string* error) {
        if (!sw_) {
            *error = "no button line (--sw '')";
            return false;
        }
        const int active = options_.sw_active_low ? 0 : 1;
        if (!bounced_edge(*sw_, pressed ? active : 1 - active, error)) return false;
        pressed ? ++presses_ : ++releases_;
        return true;
    }

    void pause_us(long us) { advance(us); sleep_until_next(); }
    void summary() const {
        std::printf("edges=%ld detents=%ld presses=%ld releases=%ld max_bounce_gap_us=%ld\n", edges_, detents_,
                    presses_, releases_, max_bounce_gap_us_);
    }

private:
    // One quadrature transition in direction dir (+1 clockwise), with optional bounce.
    bool transition(int dir, std::string* error) {
        static const int gray[4] = {0b00, 0b10, 0b11, 0b01}; // (A<<1 | B), clockwise order
        const int state = (a_->level() << 1) | b_->level();
        int index = 0;
        while (gray[index] != state) ++index;
        const int next = gray[(index + dir + 4) % 4];
        LineWriter& line = ((state ^ next) & 0b10) ? *a_ : *b_;
        const int level = ((state ^ next) & 0b10) ? (next >> 1) & 1 : next & 1;
        return bounced_edge(line, level, error);
    }

    bool bounced_edge(LineWriter& line, int level, std::string* error) {
        std::uniform_int_distribution<int> pick(0, options_.bounce);
        const int extra = options_.bounce_exact > 0 ? options_.bounce_exact : options_.bounce > 0 ? pick(rng_) : 0;
        if (!edge(line, level, error)) return false;
        timespec prev = next_;
        for (int i = 0; i < extra; ++i)
            for (int l : {1 - level, level}) {
                if (!edge(line, l, error)) return false;
                // The real gap between two writes of one burst (guest time): under TCG on a
                // loaded host QEMU can be descheduled between them, and a bounce meant to last
                // 1.5 ms has gaps of 50 ms, which no debouncer can tell from a quick tap.
                const long gap_us = ((next_.tv_sec - prev.tv_sec) * 1000000000L + (next_.tv_nsec - prev.tv_nsec)) / 1000;
                max_bounce_gap_us_ = std::max(max_bounce_gap_us_, gap_us);
                prev = next_;
            }
        return true;
    }

    bool edge(LineWriter& line, int level, std::string* error) {
        sleep_until_next();
        if (!line.set(level, error)) return false;
        ++edges_;
        ::clock_gettime(CLOCK_MONOTONIC, &next_);
        advance(options_.edge_us);
        return true;
    }

    void advance(long us) {
        next_.tv_nsec += us * 1000;
        next_.tv_sec += next_.tv_nsec / 1000000000L;
        next_.tv_nsec %= 1000000000L;
    }
    void sleep_until_next() {
        while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {}
    }

    DriverOptions options_;
    std::unique_ptr<LineWriter> a_, b_, sw_;
    std::mt19937 rng_;
    timespec next_{};
    long edges_ = 0, detents_ = 0, presses_ = 0, releases_ = 0;
    long max_bounce_gap_us_ = 0; // the longest gap between two writes of one bounce burst
};

void usage(FILE* out) {
    std::fprintf(out,
        "usage: hwsim_gpio_driver [options] ACTION...\n"
        "options:\n"
        "  --label L        gpio-sim bank label (default panolight-sim)\n"
        "  --a N --b N --sw N  line names (default ENC_A ENC_B ENC_SW; --sw '' for none)\n"
        "  --gpiod CHIP     drive libgpiod outputs on CHIP (loopback wiring) instead of gpio-sim\n"
        "  --edge-us N      time between edges (default 80; keep 50..100 on gpio-sim)\n"
        "  --detent-ms N    time between detents of one turn (default 20)\n"
        "  --bounce N       up to N extra toggle pairs per transition, random (default 0)\n"
        "  --bounce-exact N exactly N extra toggle pairs per transition\n"
        "  --seed N         bounce random seed (default 1)\n"
        "  --steps 4|2|1    transitions per detent (default 4)\n"
        "  --rest 11|00     rest state of A,B (default 11)\n"
        "  --sw-active low|high  button level when pressed (default low)\n"
        "actions:\n"
        "  rest             A,B to the rest state, button released\n"
        "  turn N           N detents, positive clockwise (A leads B)\n"
        "  press | release | click\n"
        "  wait MS\n");
}

bool parse_long(const char* text, long* out) {
    char* end = nullptr;
    errno = 0;
    *out = std::strtol(text, &end, 10);
    return errno == 0 && end != text && *end == '\0';
}

} // namespace

int main(int argc, char** argv) {
    DriverOptions options;
    int i = 1;
    auto value = [&](const char* flag) -> const char* {
        if (i + 1 >= argc) {
            std::fprintf(stderr, "hwsim_gpio_driver: %s needs a value\n", flag);
            std::exit(2);
        }
        return argv[++i];
    };
    auto number = [&](const char* flag) -> long {
        long n = 0;
        const char* text = value(flag);
        if (!parse_long(text, &n) || n < 0) {
            std::fprintf(stderr, "hwsim_gpio_driver: %s: '%s' is not a number >= 0\n", flag, text);
            std::exit(2);
        }
        return n;
    };
    for (; i < argc && argv[i][0] == '-' && argv[i][1] == '-'; ++i) {
        const std::string flag = argv[i];
        if (flag == "--label") options.label = value("--label");
        else if (flag == "--a") options.line_a = value("--a");
        else if (flag == "--b") options.line_b = value("--b");
        else if (flag == "--sw") options.line_sw = value("--sw");
        else if (flag == "--gpiod") options.gpiod_chip = value("--gpiod");
        else if (flag == "--edge-us") options.edge_us = number("--edge-us");
        else if (flag == "--detent-ms") options.detent_ms = number("--detent-ms");
        else if (flag == "--bounce") options.bounce = static_cast<int>(number("--bounce"));
        else if (flag == "--bounce-exact") options.bounce_exact = static_cast<int>(number("--bounce-exact"));
        else if (flag == "--seed") options.seed = static_cast<unsigned>(number("--seed"));
        else if (flag == "--steps") {
            options.steps = static_cast<int>(number("--steps"));
            if (options.steps != 1 && options.steps != 2 && options.steps != 4) {
                std::fprintf(stderr, "hwsim_gpio_driver: --steps must be 4, 2 or 1\n");
                return 2;
            }
        } else if (flag == "--rest") {
            const std::string rest = value("--rest");
            if (rest != "11" && rest != "00") {
                std::fprintf(stderr, "hwsim_gpio_driver: --rest must be 11 or 00\n");
                return 2;
            }
            options.rest = rest == "11" ? 3 : 0;
        } else if (flag == "--sw-active") {
            const std::string level = value("--sw-active");
            if (level != "low" && level != "high") {
                std::fprintf(stderr, "hwsim_gpio_driver: --sw-active must be low or high\n");
                return 2;
            }
            options.sw_active_low = level == "low";
        } else if (flag == "--help") {
            usage(stdout);
            return 0;
        } else {
            std::fprintf(stderr, "hwsim_gpio_driver: unknown option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (i >= argc) {
        usage(stderr);
        return 2;
    }

    std::string error;
    auto open_line = [&](const std::string& name, int initial) -> std::unique_ptr<LineWriter> {
        if (options.gpiod_chip.empty()) return open_sim_line(options.label, name, &error);
#ifdef HWSIM_HAVE_GPIOD_V1
        return open_gpiod_line(options.gpiod_chip, name, initial, &error);
#else
        (void)initial;
        error = "built without libgpiod v1: --gpiod is not available";
        return nullptr;
#endif
    };
    auto a = open_line(options.line_a, (options.rest >> 1) & 1);
    auto b = a ? open_line(options.line_b, options.rest & 1) : nullptr;
    std::unique_ptr<LineWriter> sw;
    if (b && !options.line_sw.empty()) sw = open_line(options.line_sw, options.sw_active_low ? 1 : 0);
    if (!a || !b || (!sw && !options.line_sw.empty())) {
        std::fprintf(stderr, "hwsim_gpio_driver: %s\n", error.c_str());
        return 1;
    }

    EncoderDriver driver(options, std::move(a), std::move(b), std::move(sw));
    for (; i < argc; ++i) {
        const std::string action = argv[i];
        bool ok = true;
        long n = 0;
        if (action == "rest") ok = driver.rest(&error);
        else if (action == "press") ok = driver.button(true, &error);
        else if (action == "release") ok = driver.button(false, &error);
        else if (action == "click") {
            ok = driver.button(true, &error);
            if (ok) driver.pause_us(options.detent_ms * 1000);
            ok = ok && driver.button(false, &error);
        } else if ((action == "turn" || action == "wait") && i + 1 < argc && parse_long(argv[i + 1], &n)) {
            ++i;
            if (action == "turn") ok = driver.turn(n, &error);
            else if (n >= 0) driver.pause_us(n * 1000);
            else { error = "wait: negative time"; ok = false; }
        } else {
            std::fprintf(stderr, "hwsim_gpio_driver: bad action '%s' (argument %d)\n", argv[i], i);
            return 2;
        }
        if (!ok) {
            std::fprintf(stderr, "hwsim_gpio_driver: %s: %s\n", action.c_str(), error.c_str());
            return 1;
        }
    }
    driver.summary();
    return 0;
}
