// backend_config.h: each backend's typed settings. They are read from a spec string or a config
// table through the key tables of backend_keys.h (pure functions, so errors are tested without
// devices); the backends' constructors take them.
#pragma once
#include <memory>
#include <string>

#include "input/hid_descriptor.h"
#include "input/input.h"
#include "input/quadrature.h"

namespace pl {

enum class GpioBias { as_is, pull_up, pull_down, disable };

struct GpioConfig {
    std::string chip;      // "/dev/gpiochip0" (a path) or a chip label such as "pinctrl-bcm2711"
    std::string a, b, sw;  // line names or decimal offsets; sw empty: no button
    GpioBias bias = GpioBias::as_is; // bias=pull-up|pull-down|disable: the SoC's own resistors
    EncoderConfig encoder;
    bool operator==(const GpioConfig&) const = default;
};

struct HidConfig {
    int vid = -1, pid = -1;                       // -1: any
    HidKnobKind kind = HidKnobKind::automatic;    // usage=...
    std::string path;                             // /dev/hidrawN
    int per_detent = 0;                           // 0: automatic
    bool operator==(const HidConfig&) const = default;
};

struct EvdevConfig {
    std::string path;       // /dev/input/eventN
    std::string name;       // or a substring of the device name
    bool grab = true;       // grab=0: no EVIOCGRAB for this device (InputOptions::grab must allow it too)
    bool operator==(const EvdevConfig&) const = default;
};

// Applies one encoder key (steps, rest, debounce_us, sw_active, reverse) to *config.
// Returns false with *error "key 'steps': must be 4, 2 or 1" on a bad value; sets *known=false
// (and returns true) when the key is not an encoder key.
bool apply_encoder_option(const std::string& key, const std::string& value, EncoderConfig* config,
                          bool* known, std::string* error);

// One backend's settings from a split spec string (parse_input_choice() in backend_keys.h reads a
// whole string); errors as parse_input_choice's.
bool parse_gpio_config(const InputSpec& spec, const InputOptions& options, GpioConfig* out, std::string* error);
bool parse_hid_config(const InputSpec& spec, HidConfig* out, std::string* error);
bool parse_evdev_config(const InputSpec& spec, EvdevConfig* out, std::string* error);

// Backend constructors (open_input() in input_spec.cpp dispatches to them). Each returns null with *error set.
std::unique_ptr<InputBackend> open_gpio_input(const GpioConfig& config, const InputOptions& options, std::string* error);
std::unique_ptr<InputBackend> open_hid_input(const HidConfig& config, const InputOptions& options, std::string* error);
std::unique_ptr<InputBackend> open_evdev_input(const EvdevConfig& config, const InputOptions& options, std::string* error);
std::unique_ptr<InputBackend> open_keyboard_input(const InputOptions& options);
std::unique_ptr<InputBackend> open_mock_input(const std::string& file, const InputOptions& options, std::string* error);

} // namespace pl
