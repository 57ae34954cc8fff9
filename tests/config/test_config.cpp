// test_config.cpp: the config loader: the default file loads clean; every kind of mistake is
// reported with its file, line and key, all of them in one pass.
#include <gtest/gtest.h>
#include <cstdio>
#include <string>
#include <vector>
#include "config/config.h"

namespace pl {
namespace {

struct Result {
    bool ok = false;
    Config config;
    std::vector<std::string> errors, warnings;
};

Result parse(const std::string& text, const std::string& path = "/etc/panolight/t.toml") {
    Result r;
    r.ok = parse_config(text, path, &r.config, &r.errors, &r.warnings);
    return r;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

TEST(Config, DefaultConfigLoadsClean) {
    Config c;
    std::vector<std::string> errors, warnings;
    ASSERT_TRUE(load_config(PANOLIGHT_DEFAULT_CONFIG, &c, &errors, &warnings)) << joined(errors);
    EXPECT_TRUE(errors.empty());
    EXPECT_TRUE(warnings.empty()) << joined(warnings);
    // It states the documented defaults.
    const ControlSettings d;
    EXPECT_EQ(input_spec_string(c.input.choice), "auto");
    EXPECT_EQ(c.display.backend, "auto");
    EXPECT_DOUBLE_EQ(c.control.degrees_per_detent, d.degrees_per_detent);
    EXPECT_DOUBLE_EQ(c.control.idle_timeout_s, 60.0);
    EXPECT_DOUBLE_EQ(c.control.elevation_max_deg, d.elevation_max_deg);
    EXPECT_DOUBLE_EQ(c.control.latitude_deg, d.latitude_deg);
    EXPECT_EQ(c.control.year * 10000 + c.control.month * 100 + c.control.day, 20260621);
    EXPECT_DOUBLE_EQ(c.control.start_clock_min, 720.0);
    EXPECT_EQ(c.log.level, "info");
    EXPECT_EQ(c.path, PANOLIGHT_DEFAULT_CONFIG);
}

TEST(Config, EmptyFileIsAllDefaults) {
    const Result r = parse("");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(r.config.scene, "");
    EXPECT_EQ(r.config.display.width, 1280);
    EXPECT_EQ(r.config.input.long_press_ms, 800);
    EXPECT_FALSE(r.config.control.start_in_demo);
}

TEST(Config, ValuesAreRead) {
    const Result r = parse(R"(
[display]
backend = "kms"
width = 1920
height = 1080
fullscreen = true
drm_connector = "HDMI-A-1"
drm_mode = "1920x1080@60"
[knob]
mode = "time_of_day"
degrees_per_detent = -3
minutes_per_detent = 15.5
azimuth_wrap = false
azimuth_min_deg = -60
azimuth_max_deg = 60.0
[demo]
idle_timeout_s = 0
start = true
[location]
latitude = -33.87
longitude = 151.21
utc_offset_hours = 10
date = 2026-12-21
start_time = 06:30:00
north_azimuth_deg = 135
refraction = false
[log]
level = "debug"
trace = "/tmp/trace.jsonl"
)");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    const Config& c = r.config;
    EXPECT_EQ(c.display.backend, "kms");
    EXPECT_EQ(c.display.width, 1920);
    EXPECT_TRUE(c.display.fullscreen);
    EXPECT_EQ(c.display.drm_mode, "1920x1080@60");
    EXPECT_EQ(c.control.start_axis, KnobAxis::time_of_day);
    EXPECT_DOUBLE_EQ(c.control.degrees_per_detent, -3.0);
    EXPECT_DOUBLE_EQ(c.control.minutes_per_detent, 15.5);
    EXPECT_FALSE(c.control.azimuth_wrap);
    EXPECT_DOUBLE_EQ(c.control.azimuth_min_deg, -60.0);
    EXPECT_DOUBLE_EQ(c.control.idle_timeout_s, 0.0);
    EXPECT_TRUE(c.control.start_in_demo);
    EXPECT_DOUBLE_EQ(c.control.latitude_deg, -33.87);
    EXPECT_DOUBLE_EQ(c.control.utc_offset_hours, 10.0);
    EXPECT_EQ(c.control.month, 12);
    EXPECT_DOUBLE_EQ(c.control.start_clock_min, 390.0);
    EXPECT_DOUBLE_EQ(c.control.north_azimuth_deg, 135.0);
    EXPECT_FALSE(c.control.refraction);
    EXPECT_EQ(c.log.level, "debug");
    EXPECT_EQ(c.log.trace, "/tmp/trace.jsonl");
}

// One mistake of each kind; each is reported as FILE:LINE: key '...': reason.
TEST(Config, EachKindOfMistakeNamesFileLineAndKey) {
    struct Case { const char* text; const char* expect; };
    const Case cases[] = {
        {"[display]\nwidth = \"wide\"\n", "t.toml:2: key 'display.width': must be an integer, not a string"},
        {"[display]\nwidth = 1.5\n", "t.toml:2: key 'display.width': must be an integer, not a float"},
        {"[display]\n\nwidth = 20000\n", "t.toml:3: key 'display.width': must be in [16, 16384], got 20000"},
        {"[display]\nfullscreen = \"yes\"\n", "t.toml:2: key 'display.fullscreen': must be true or false, not a string"},
        {"[display]\nbackend = \"wayland\"\n", "t.toml:2: key 'display.backend': must be one of \"auto\", \"kms\", \"x11\", \"headless\", got \"wayland\""},
        {"[display]\ndrm_mode = \"big\"\n", "t.toml:2: key 'display.drm_mode': must look like \"1920x1080\" or \"1920x1080@60\", got \"big\""},
        {"[display]\ndrm_device = \"card0\"\n", "t.toml:2: key 'display.drm_device': must be an absolute path"},
        {"[knob]\ndegres_per_detent = 2\n", "t.toml:2: key 'knob.degres_per_detent': unknown key"},
        {"colour = 3\n", "t.toml:1: key 'colour': unknown key"},
        {"[knob]\ndegrees_per_detent = 0\n", "t.toml:2: key 'knob.degrees_per_detent': must not be 0"},
        {"[knob]\ndegrees_per_detent = \"2\"\n", "t.toml:2: key 'knob.degrees_per_detent': must be a number, not a string"},
        {"[knob]\nmode = \"zoom\"\n", "t.toml:2: key 'knob.mode': must be one of \"azimuth\", \"elevation\", \"time_of_day\", got \"zoom\""},
        {"[knob]\nelevation_min_deg = 50\nelevation_max_deg = 40\n", "t.toml:3: key 'knob.elevation_max_deg': elevation_min_deg (50) must be below elevation_max_deg (40)"},
        {"[knob]\nease_time_s = 0\n", "t.toml:2: key 'knob.ease_time_s': must be > 0"},
        {"[location]\nlatitude = nan\n", "t.toml:2: key 'location.latitude': must be a finite number, not nan"},
        {"[location]\nlongitude = -inf\n", "t.toml:2: key 'location.longitude': must be a finite number, not -inf"},
        {"[location]\nlatitude = 91\n", "t.toml:2: key 'location.latitude': must be in [-90, 90], got 91"},
        {"[location]\ndate = \"2026-02-30\"\n", "t.toml:2: key 'location.date': must be a real date"},
        {"[location]\ndate = 2026\n", "t.toml:2: key 'location.date': must be a date (2026-06-21 or \"today\"), not an integer"},
        {"[location]\nstart_time = \"25:00\"\n", "t.toml:2: key 'location.start_time': must be a time of day"},
        {"[demo]\nidle_timeout_s = -1\n", "t.toml:2: key 'demo.idle_timeout_s': must be in [0, 1e+06], got -1"},
        {"[demo]\nstart = 1\n", "t.toml:2: key 'demo.start': must be true or false, not an integer"},
        {"[demo]\nday_length_s = 0\n", "t.toml:2: key 'demo.day_length_s': must be > 0"},
        {"[log]\nlevel = \"loud\"\n", "t.toml:2: key 'log.level': must be one of"},
        {"knob = 3\n", "t.toml:1: key 'knob': must be a table, not an integer"},
        {"[input]\nbackend = \"gpio\"\n", "t.toml:2: key 'input.backend': \"gpio\" needs an [input.gpio] table"},
        {"[input]\nbackend = \"serial\"\n", "t.toml:2: key 'input.backend': must be one of"},
        {"[input]\nspec = \"usb:1\"\n", "t.toml:2: key 'input.spec': must be auto, keyboard, gpio:..., hid:..., evdev:... or mock:FILE"},
        {"[input]\nspec = \"keyboard\"\nbackend = \"hid\"\n[input.hid]\nvid = 1\n", "t.toml:3: key 'input.backend': give either input.spec or input.backend"},
        {"[input]\nlong_press_ms = 5\n", "t.toml:2: key 'input.long_press_ms': must be in [100, 10000], got 5"},
        {"[input.gpio]\nchip = \"gpiochip0\"\na = 17\n", "t.toml:1: key 'input.gpio.b': missing"},
        {"[input.gpio]\nchip = \"gpiochip0\"\na = 17\nb = 17\n", "t.toml:4: key 'input.gpio.b': must differ from a"},
        {"[input.gpio]\nchip = \"gpiochip0\"\na = -1\nb = 2\n", "t.toml:3: key 'input.gpio.a': must be a line name (non-empty, without ',') or a line offset in [0, 1023], got -1"},
        {"[input.gpio]\nchip = \"gpiochip0\"\na = 1.5\nb = 2\n", "t.toml:3: key 'input.gpio.a': must be a line offset (integer) or line name (string), not a float"},
        {"[input.gpio]\na = 1\nb = 2\n", "t.toml:1: key 'input.gpio.chip': missing"},
        {"[input.gpio]\nchip = \"c\"\na = 1\nb = 2\nsteps = 3\n", "t.toml:5: key 'input.gpio.steps': must be 4, 2 or 1"},
        {"[input.gpio]\nchip = \"c\"\na = 1\nb = 2\nwires = 3\n", "t.toml:5: key 'input.gpio.wires': unknown key"},
        {"[input.hid]\nvid = 70000\n", "t.toml:2: key 'input.hid.vid': must be in [0x0000, 0xffff], got 0x11170"},
        {"[input.hid]\nper_detent = 2\n", "t.toml:1: key 'input.hid.vid': missing: give vid/pid, usage or path"},
        {"[input.evdev]\ndevice = \"event3\"\n", "t.toml:2: key 'input.evdev.device': must be an absolute path"},
        {"[input.evdev]\ngrab = true\n", "t.toml:1: key 'input.evdev.device': missing"},
        {"[input.mock]\nfile = \"no-such-script.txt\"\n", "t.toml:2: key 'input.mock.file': no such file: /etc/panolight/no-such-script.txt"},
        {"scene = \"rooms/none.toml\"\n", "t.toml:1: key 'scene': no such file: /etc/panolight/rooms/none.toml"},
    };
    for (const Case& c : cases) {
        const Result r = parse(c.text);
        EXPECT_FALSE(r.ok) << c.text;
        ASSERT_EQ(r.errors.size(), 1u) << c.text << joined(r.errors);
        EXPECT_EQ(r.errors[0].rfind(std::string("/etc/panolight/") + c.expect, 0), 0u)
            << "got:    " << r.errors[0] << "\nwanted: " << c.expect;
    }
}

TEST(Config, SyntaxErrorNamesItsLine) {
    const Result r = parse("[display]\nwidth = 100\nheight = = 3\n");
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].rfind("/etc/panolight/t.toml:3: TOML syntax error: ", 0), 0u) << r.errors[0];
}

TEST(Config, AllProblemsAreCollectedInOnePass) {
    Config c;
    std::vector<std::string> errors;
    EXPECT_FALSE(load_config(std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/bad.toml", &c, &errors));
    ASSERT_EQ(errors.size(), 4u) << joined(errors);
    const std::string f = std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/bad.toml:";
    EXPECT_EQ(errors[0], f + "5: key 'display.width': must be an integer, not a string");
    EXPECT_EQ(errors[1].rfind(f + "9: key 'knob.degres_per_detent': unknown key (allowed here: mode, ", 0), 0u) << errors[1];
    EXPECT_EQ(errors[2], f + "11: key 'knob.elevation_max_deg': elevation_min_deg (50) must be below elevation_max_deg (40)");
    EXPECT_EQ(errors[3], f + "14: key 'location.latitude': must be a finite number, not nan");
}

TEST(Config, MissingFileIsOneLine) {
    Config c;
    std::vector<std::string> errors;
    EXPECT_FALSE(load_config("/nonexistent/dir/panolight.toml", &c, &errors));
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], "/nonexistent/dir/panolight.toml: cannot open the config file");
}

TEST(Config, GpioTableBecomesTheInputSpec) {
    const Result r = parse(R"(
[input]
backend = "gpio"
long_press_ms = 600
[input.gpio]
chip = "pinctrl-bcm2711"
a = 17
b = "GPIO27"
sw = 22
steps = 2
rest = "00"
debounce_us = 1500
sw_active = "low"
reverse = true
)");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice),
              "gpio:chip=pinctrl-bcm2711,a=17,b=GPIO27,sw=22,steps=2,rest=00,debounce_us=1500,reverse=1");
    EXPECT_EQ(r.config.input.long_press_ms, 600);
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
}

TEST(Config, HidEvdevAndMockTablesBecomeSpecs) {
    Result r = parse("[input]\nbackend = \"hid\"\n[input.hid]\nvid = 0x0b33\npid = 0x0020\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice), "hid:vid=0x0b33,pid=0x0020");
    r = parse("[input]\nbackend = \"hid\"\n[input.hid]\nusage = \"radial\"\nper_detent = 10\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice), "hid:usage=radial,per_detent=10");
    r = parse("[input]\nbackend = \"evdev\"\n[input.evdev]\nname = \"PowerMate\"\ngrab = false\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice), "evdev:name=PowerMate,grab=0");
    EXPECT_FALSE(r.config.input.choice.evdev.grab);
    // A relative mock script is found next to the config file.
    r = parse("[input]\nbackend = \"mock\"\n[input.mock]\nfile = \"bad.toml\"\n",
              std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/x.toml");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice), std::string("mock:") + PANOLIGHT_CONFIG_TEST_DIR + "/bad.toml");
    r = parse("[input]\nspec = \"keyboard\"\n");
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(input_spec_string(r.config.input.choice), "keyboard");
}

TEST(Config, MissingDevicePathsAreWarningsNotErrors) {
    const Result r = parse("[input]\nbackend = \"hid\"\n[input.hid]\npath = \"/dev/hidraw99\"\n");
    EXPECT_TRUE(r.ok) << joined(r.errors);
    ASSERT_EQ(r.warnings.size(), 1u);
    // No "warning:" word in the text: the printer's PL_WARN adds it (once).
    EXPECT_EQ(r.warnings[0], "/etc/panolight/t.toml:4: key 'input.hid.path': /dev/hidraw99 does not exist "
                             "now (the run loop reports it when it opens the device)");
    EXPECT_EQ(input_spec_string(r.config.input.choice), "hid:path=/dev/hidraw99");
    EXPECT_EQ(r.config.input.choice_key, "input.hid.path");
    const Result s = parse("[input]\nspec = \"evdev:/dev/input/event77\"\n");
    EXPECT_TRUE(s.ok);
    EXPECT_EQ(s.warnings.size(), 1u);
}

TEST(Config, AnUnusedInputTableIsAWarning) {
    const Result r = parse("[input]\nbackend = \"keyboard\"\n[input.gpio]\nchip = \"c\"\na = 1\nb = 2\n");
    EXPECT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(input_spec_string(r.config.input.choice), "keyboard");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("t.toml:3: key 'input.gpio': ignored"), std::string::npos) << r.warnings[0];
}

// Every input table records the key that names its device, so `run` can say where a missing
// device was named; the key's line is found again from the file.
TEST(Config, TheSpecRemembersTheKeyThatNamedTheDevice) {
    EXPECT_EQ(parse("[input]\nbackend = \"evdev\"\n[input.evdev]\ndevice = \"/dev/input/x\"\n").config.input.choice_key,
              "input.evdev.device");
    EXPECT_EQ(parse("[input]\nbackend = \"evdev\"\n[input.evdev]\nname = \"PowerMate\"\n").config.input.choice_key,
              "input.evdev.name");
    EXPECT_EQ(parse("[input]\nbackend = \"gpio\"\n[input.gpio]\nchip = \"c\"\na = 1\nb = 2\n").config.input.choice_key,
              "input.gpio.chip");
    EXPECT_EQ(parse("[input]\nbackend = \"hid\"\n[input.hid]\nvid = 0x077d\n").config.input.choice_key,
              "input.hid.vid");
    EXPECT_EQ(parse("[input]\nspec = \"keyboard\"\n").config.input.choice_key, "input.spec");
    EXPECT_EQ(parse("").config.input.choice_key, "");

    const std::string bad = std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/bad.toml";
    EXPECT_EQ(toml_key_where(bad, "display.width"), bad + ":5: key 'display.width'");
    EXPECT_EQ(toml_key_where(bad, "display.no_such_key"), bad + ": key 'display.no_such_key'");
    EXPECT_EQ(toml_key_where("/nonexistent/x.toml", "a.b"), "/nonexistent/x.toml: key 'a.b'");
}

TEST(Config, DateTodayAndTimeForms) {
    Result r = parse("[location]\ndate = \"today\"\nstart_time = \"07:45\"\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_TRUE(r.config.date_is_today);
    EXPECT_GE(r.config.control.year, 2024);
    EXPECT_DOUBLE_EQ(r.config.control.start_clock_min, 7 * 60 + 45);
    r = parse("[location]\ndate = \"2024-02-29\"\nstart_time = \"23:59:30\"\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(r.config.control.day, 29);
    EXPECT_DOUBLE_EQ(r.config.control.start_clock_min, 23 * 60 + 59.5);
    EXPECT_FALSE(parse("[location]\ndate = \"2023-02-29\"\n").ok);
}

TEST(Config, RelativeScenePathIsResolvedAgainstTheConfigFile) {
    const Result r = parse("scene = \"bad.toml\"\n", std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/x.toml");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(r.config.scene, std::string(PANOLIGHT_CONFIG_TEST_DIR) + "/bad.toml");
}

TEST(Config, TheLoadedSettingsDriveAController) {
    const Result r = parse("[knob]\nmode = \"elevation\"\ndegrees_per_detent = 5\n");
    ASSERT_TRUE(r.ok);
    Controller c(r.config.control, Light{}, 0);
    const InputEvent e{InputEventType::rotate, 2, 0};
    c.update(std::span<const InputEvent>(&e, 1), 0);
    c.update({}, 1000000000);
    EXPECT_DOUBLE_EQ(c.output().target_elevation_deg, Light{}.elevation_deg + 10.0);
}

} // namespace
} // namespace pl

namespace pl {
namespace {

// [view], demo.sun and the knob range's "named limits win over the scene" (issue 11).
TEST(ConfigShowcase, ViewDemoSunAndKnobRange) {
    Result r = parse("");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(r.config.control.view.follow, ViewFollow::patch);
    EXPECT_EQ(r.config.control.demo_sun, DemoSun::automatic);
    EXPECT_FALSE(r.config.control.azimuth_range_given); // the scene's range
    EXPECT_FALSE(r.config.control.elevation_range_given);
    r = parse("[view]\nfollow = \"fixed\"\nmax_pitch_deg = 30\n[demo]\nsun = \"showcase\"\n"
              "[knob]\nazimuth_min_deg = -60\nazimuth_max_deg = 60\n");
    ASSERT_TRUE(r.ok) << joined(r.errors);
    EXPECT_EQ(r.config.control.view.follow, ViewFollow::fixed);
    EXPECT_DOUBLE_EQ(r.config.control.view.max_pitch_deg, 30.0);
    EXPECT_EQ(r.config.control.demo_sun, DemoSun::showcase);
    EXPECT_TRUE(r.config.control.azimuth_range_given);
    EXPECT_FALSE(r.config.control.azimuth_wrap); // limits alone clamp
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    r = parse("[knob]\nazimuth_wrap = true\n");
    EXPECT_TRUE(r.config.control.azimuth_range_given);
    EXPECT_TRUE(r.config.control.azimuth_wrap);
    r = parse("[view]\nfollow = \"sun\"\nmax_speed_deg_per_s = 0\n[demo]\nsun = \"fake\"\n");
    ASSERT_FALSE(r.ok);
    ASSERT_EQ(r.errors.size(), 3u) << joined(r.errors);
    EXPECT_NE(r.errors[0].find("t.toml:2: key 'view.follow': must be one of \"patch\", \"pan\", \"fixed\""),
              std::string::npos) << r.errors[0];
    EXPECT_NE(r.errors[1].find("t.toml:3: key 'view.max_speed_deg_per_s'"), std::string::npos) << r.errors[1];
    EXPECT_NE(r.errors[2].find("t.toml:5: key 'demo.sun'"), std::string::npos) << r.errors[2];
    r = parse("[view]\nspeed = 3\n");
    ASSERT_FALSE(r.ok);
    EXPECT_NE(joined(r.errors).find("key 'view.speed': unknown key"), std::string::npos) << joined(r.errors);
}

} // namespace
} // namespace pl
