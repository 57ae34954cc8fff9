// device_probe.cpp: the real DeviceProbe of device_list.h. Opening a node says whether the player
// could (permissions, a grab by another program); a GPIO chip's label and line names come from
// its character device (GPIO_GET_CHIPINFO_IOCTL, GPIO_GET_LINEINFO_IOCTL: the v1 uAPI, which
// every kernel with the character device answers, whichever libgpiod is installed).
#include <fcntl.h>
#include <linux/gpio.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <sys/utsname.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <string>
#include "input/device_list.h"

namespace pl {
namespace {

std::string open_error(int err) {
    switch (err) {
    case EACCES:
    case EPERM: return "permission denied (join the device's group or add a udev rule: docs/input.md)";
    case EBUSY: return "in use (another program holds it)";
    case ENOENT:
    case ENODEV:
    case ENXIO: return "no such device (the node has no device behind it)";
    default: return std::string("cannot open: ") + std::strerror(err);
    }
}

std::string access_node(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return open_error(errno);
    std::string why;
    if (path.find("/input/event") != std::string::npos) { // the player grabs evdev devices
        if (::ioctl(fd, EVIOCGRAB, 1) != 0) why = errno == EBUSY ? "in use (another program has grabbed it)" : "";
        else ::ioctl(fd, EVIOCGRAB, 0);
    }
    ::close(fd);
    return why;
}

bool gpio_chip_info(const std::string& path, GpioChipInfo* out, std::string* why) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        *why = open_error(errno);
        return false;
    }
    gpiochip_info info{};
    if (::ioctl(fd, GPIO_GET_CHIPINFO_IOCTL, &info) != 0) {
        *why = std::string("not a GPIO chip: ") + std::strerror(errno);
        ::close(fd);
        return false;
    }
    out->name = std::string(info.name, strnlen(info.name, sizeof info.name));
    out->label = std::string(info.label, strnlen(info.label, sizeof info.label));
    out->lines.clear();
    for (unsigned i = 0; i < info.lines; ++i) {
        gpioline_info li{};
        li.line_offset = i;
        if (::ioctl(fd, GPIO_GET_LINEINFO_IOCTL, &li) != 0) continue;
        GpioLineInfo l;
        l.offset = i;
        l.name = std::string(li.name, strnlen(li.name, sizeof li.name));
        l.consumer = std::string(li.consumer, strnlen(li.consumer, sizeof li.consumer));
        l.used = (li.flags & GPIOLINE_FLAG_KERNEL) != 0;
        out->lines.push_back(l);
    }
    ::close(fd);
    return true;
}

int kernel_bits_per_long() {
    utsname u{};
    if (::uname(&u) != 0) return int(sizeof(long) * 8);
    const std::string m = u.machine; // a 32-bit userland may run on a 64-bit kernel (Pi OS)
    return m.find("64") != std::string::npos || m == "s390x" ? 64 : 32;
}

} // namespace

DeviceProbe real_device_probe() {
    DeviceProbe p;
    p.access = access_node;
    p.gpio_chip = gpio_chip_info;
    p.bits_per_long = kernel_bits_per_long();
    return p;
}

} // namespace pl
