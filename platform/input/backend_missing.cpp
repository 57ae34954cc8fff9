// backend_missing.cpp: stand-ins for backends whose library was not found at configure time,
// so open_input() names what is missing instead of failing to link.
#include "input/backend_config.h"

namespace pl {

#if !PL_HAVE_GPIOD
std::unique_ptr<InputBackend> open_gpio_input(const GpioConfig&, const InputOptions&, std::string* error) {
    *error = "input backend 'gpio' is not built in (libgpiod was not found)";
    return nullptr;
}
#endif
#if !PL_HAVE_HIDAPI
std::unique_ptr<InputBackend> open_hid_input(const HidConfig&, const InputOptions&, std::string* error) {
    *error = "input backend 'hid' is not built in (hidapi-hidraw was not found)";
    return nullptr;
}
#endif
#if !PL_HAVE_EVDEV
std::unique_ptr<InputBackend> open_evdev_input(const EvdevConfig&, const InputOptions&, std::string* error) {
    *error = "input backend 'evdev' is not built in (libevdev was not found)";
    return nullptr;
}
#endif

} // namespace pl
