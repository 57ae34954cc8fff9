// config.h: the kiosk's config file (/etc/panolight/panolight.toml) as plain data, and its
// loader. Every key, its type, range and default is in docs/config.md. Command-line flags of
// `panolight run` override what is loaded here.
#pragma once
#include <string>
#include <vector>
#include "control/controller.h"
#include "input/backend_keys.h"

namespace pl {

struct DisplayConfig {
    std::string backend = "auto";  // auto | kms | x11 | headless
    int width = 1280, height = 720; // headless framebuffer and X11 window; 0x0 = KMS mode's size
    bool fullscreen = false;       // X11 window only (KMS is always full screen)
    std::string drm_device;        // "" = first KMS device with a connected connector
    std::string drm_connector;     // "" = the first connected one; else a name like "HDMI-A-1"
    std::string drm_mode;          // "" = the connector's preferred mode; else "1920x1080" or "1920x1080@60"
};

struct InputConfig {
    // Which backend and its typed settings (input/backend_keys.h): "auto" (the one knob found),
    // "keyboard", or gpio/hid/evdev/mock with their GpioConfig/HidConfig/EvdevConfig/file. Read
    // from the [input.gpio] / [input.hid] / [input.evdev] / [input.mock] table that
    // `input.backend` names, or from the spec string `input.spec` (or `run --input`), both through
    // the same key table per backend, so the two give equal choices (tests/config/test_input_keys.cpp).
    InputChoice choice = bare_input_choice("auto");
    // The config key the choice came from ("input.hid.path", "input.spec", ...), so that the run
    // loop's "no such device" names the file and key; "" when it is the default or --input.
    std::string choice_key;
    // InputOptions (input/input.h) for every backend.
    int long_press_ms = 800;       // a press held this long also sends long_press
    int reopen_interval_ms = 250;  // a lost device is looked for this often
    bool operator==(const InputConfig&) const = default; // a reload reopens the input when any differs
};

struct LogConfig {
    std::string level = "info";    // debug | info | warn | error
    std::string trace;             // "" = no trace; else a file for one JSON line per frame
};

struct Config {
    std::string path;              // the file it came from ("" = built-in defaults)
    std::string scene;             // scene file; "" = the bundled room. Relative to the config file.
    DisplayConfig display;
    InputConfig input;
    ControlSettings control;       // [knob], [demo], [location]
    bool date_is_today = false;    // location.date = "today": the date was taken at load time
    LogConfig log;
};

// Loads and checks a config file. Collects every problem (not just the first), each one line
// "FILE:LINE: key 'input.gpio.chip': reason": TOML syntax, unknown keys, wrong types, ranges,
// NaN/inf, and inconsistent combinations. Returns true when there were none; `out` then holds
// the file's values over the defaults. `warnings` (optional) gets lines in the same form for
// things that are allowed but look wrong, such as a device path that does not exist now (the run
// loop reports it as an error when it opens the device); they carry no "warning:" word (the
// printer's log level adds it). Never throws.
bool load_config(const std::string& path, Config* out, std::vector<std::string>* errors,
                 std::vector<std::string>* warnings = nullptr);
// Same, from text in memory; `path` names the file in messages and anchors relative paths.
bool parse_config(const std::string& text, const std::string& path, Config* out,
                  std::vector<std::string>* errors, std::vector<std::string>* warnings = nullptr);

// "FILE:LINE: key 'a.b'" for the line of a key's value in a TOML file (a config or a scene), or
// "FILE: key 'a.b'" when the file cannot be read or lacks the key: the front of a message about a
// value that file named (a missing device, an unreadable image). Never throws.
std::string toml_key_where(const std::string& file, const std::string& dotted_key);
// An error about a file that key `dotted_key` of TOML file `file` named as `value` (an error that
// starts "VALUE: "), with the naming file, line and key in front:
// "scene.toml:2: key 'panorama.image': /srv/room.jpg: corrupt or truncated image: ...". Any other
// error comes back as it is.
std::string error_at_key(const std::string& file, const std::string& dotted_key, const std::string& value,
                         const std::string& error);

// The default location of the config file.
inline constexpr const char* kDefaultConfigPath = "/etc/panolight/panolight.toml";

} // namespace pl
