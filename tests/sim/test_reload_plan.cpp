// test_reload_plan.cpp: what a SIGHUP changes (app/reload_plan.h), from two config files as
// the loader reads them, with the command-line flags put over them as the Player does. The
// Player's side (opening, logging, a bad scene or device keeping the old one) runs in
// check_reload.py and faults.py (sighup_bad).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/reload_plan.h" // RunOverrides, apply_overrides

namespace pl {
namespace {

const char* kPath = "/etc/panolight/panolight.toml";

// The loader checks that the scene and the mock script a config names exist: a folder of empty
// files with the names the configs below use ("/srv/" in them is this folder).
std::string srv() {
    static const std::string dir = [] {
        const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) / "reload_plan_srv";
        for (const char* f : {"room/scene.toml", "hall/scene.toml", "booth/scene.toml", "a.txt", "b.txt"}) {
            std::filesystem::create_directories((d / f).parent_path());
            std::ofstream(d / f) << "";
        }
        return d.string() + "/";
    }();
    return dir;
}

// A booth's config: a headless 64x48 display, a mock knob, a trace; `extra` is appended.
std::string booth(const std::string& extra = "", const std::string& display = "width = 64\nheight = 48\n",
                  const std::string& trace = "t1.jsonl", const std::string& script = "a.txt") {
    return "scene = \"/srv/room/scene.toml\"\n[display]\nbackend = \"headless\"\n" + display +
           "[input]\nbackend = \"mock\"\n[input.mock]\nfile = \"/srv/" + script + "\"\n[knob]\ndegrees_per_detent = 2.0\n"
           "[log]\ntrace = \"" + trace + "\"\n" + extra;
}

// `text` with its first `from` replaced by `to`; `from` must be there.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

Config parse(const std::string& text, const RunOverrides& flags = {}) {
    Config c;
    std::vector<std::string> errors;
    std::string here = text;
    for (size_t at = here.find("/srv/"); at != std::string::npos; at = here.find("/srv/", at + srv().size()))
        here.replace(at, 5, srv());
    EXPECT_TRUE(parse_config(here, kPath, &c, &errors)) << (errors.empty() ? "" : errors[0]);
    apply_overrides(flags, &c);
    return c;
}

// Nothing to reopen or rebuild, no restart line, the same scene path.
void expect_nothing_but_the_scene(const ReloadPlan& p) {
    EXPECT_FALSE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_FALSE(p.reopen_trace);
    EXPECT_TRUE(p.restart_keys.empty());
    EXPECT_FALSE(p.scene_path_changed);
}

TEST(ReloadPlan, TheSameFileChangesNothingButRereadsTheScene) {
    const Config running = parse(booth());
    const Config fresh = parse(booth());
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.config_loaded);
    expect_nothing_but_the_scene(p);
    EXPECT_EQ(p.scene_path, running.scene); // read again: a deploy replaces the file in place
    EXPECT_TRUE(p.config.input == running.input);
    EXPECT_TRUE(p.config.control == running.control);
}

TEST(ReloadPlan, ANewInputReopensTheInputOnly) {
    const Config running = parse(booth());
    const Config fresh = parse(booth("", "width = 64\nheight = 48\n", "t1.jsonl", "b.txt"));
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_FALSE(p.reopen_trace);
    EXPECT_TRUE(p.restart_keys.empty());
    EXPECT_FALSE(p.scene_path_changed);
    EXPECT_TRUE(p.config.input == fresh.input);
    EXPECT_FALSE(p.config.input == running.input);
}

TEST(ReloadPlan, AnInputOptionAloneReopensTheInput) {
    const Config running = parse(booth());
    const Config fresh = parse(replaced(booth(), "[input]\n", "[input]\nlong_press_ms = 1200\n"));
    ASSERT_EQ(fresh.input.long_press_ms, 1200);
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
}

TEST(ReloadPlan, DisplayChangesKeepTheRunningDisplayAndNameEachKey) {
    const Config running = parse(booth());
    const Config fresh = parse(replaced(booth("", "width = 80\nheight = 60\n"), "\"headless\"", "\"x11\""));
    ASSERT_EQ(fresh.display.backend, "x11");
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_EQ(p.restart_keys, (std::vector<std::string>{"display.backend", "display.width", "display.height"}));
    EXPECT_TRUE(changed_display_keys(p.config.display, running.display).empty()); // the running one stays
    EXPECT_FALSE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_FALSE(p.reopen_trace);
}

TEST(ReloadPlan, ADisplayChangeDoesNotHoldBackTheOtherKeys) {
    const Config running = parse(booth());
    const Config fresh = parse(booth("", "width = 80\nheight = 48\n", "t2.jsonl"));
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_EQ(p.restart_keys, std::vector<std::string>{"display.width"});
    EXPECT_EQ(p.config.display.width, 64);
    EXPECT_TRUE(p.reopen_trace);
    EXPECT_EQ(p.config.log.trace, fresh.log.trace);
}

TEST(ReloadPlan, EveryDisplayFieldHasItsOwnKey) {
    const DisplayConfig a;
    std::vector<std::pair<DisplayConfig, std::string>> cases;
    DisplayConfig b = a; b.backend = "kms"; cases.push_back({b, "display.backend"});
    b = a; b.width = 1; cases.push_back({b, "display.width"});
    b = a; b.height = 1; cases.push_back({b, "display.height"});
    b = a; b.fullscreen = !a.fullscreen; cases.push_back({b, "display.fullscreen"});
    b = a; b.drm_device = "/dev/dri/card1"; cases.push_back({b, "display.drm_device"});
    b = a; b.drm_connector = "HDMI-A-1"; cases.push_back({b, "display.drm_connector"});
    b = a; b.drm_mode = "1920x1080"; cases.push_back({b, "display.drm_mode"});
    for (const auto& [changed, key] : cases)
        EXPECT_EQ(changed_display_keys(a, changed), std::vector<std::string>{key}) << key;
    EXPECT_TRUE(changed_display_keys(a, a).empty());
}

TEST(ReloadPlan, ANewScenePathReloadsTheSceneOnly) {
    const Config running = parse(booth());
    const Config fresh = parse(replaced(booth(), "/srv/room/", "/srv/hall/"));
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.scene_path_changed);
    EXPECT_EQ(p.scene_path, srv() + "hall/scene.toml");
    EXPECT_FALSE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_FALSE(p.reopen_trace);
}

TEST(ReloadPlan, TheSceneFlagStillWinsOverTheFile) {
    RunOverrides flags;
    flags.scene = srv() + "booth/scene.toml";
    const Config running = parse(booth(), flags);
    const Config fresh = parse(replaced(booth(), "/srv/room/", "/srv/hall/"), flags);
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_FALSE(p.scene_path_changed);
    EXPECT_EQ(p.scene_path, srv() + "booth/scene.toml");
}

TEST(ReloadPlan, ANewTracePathReopensTheTraceOnly) {
    const Config running = parse(booth());
    const Config fresh = parse(booth("", "width = 64\nheight = 48\n", "t2.jsonl"));
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.reopen_trace);
    EXPECT_FALSE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_TRUE(p.restart_keys.empty());
    EXPECT_FALSE(p.scene_path_changed);
}

TEST(ReloadPlan, TheTraceFlagKeepsTheTraceOpen) {
    RunOverrides flags;
    flags.trace = "/run/panolight/trace.jsonl";
    const Config running = parse(booth(), flags);
    const Config fresh = parse(booth("", "width = 64\nheight = 48\n", "t2.jsonl"), flags);
    EXPECT_FALSE(plan_reload(running, &fresh).reopen_trace);
}

TEST(ReloadPlan, ControlKeysRebuildTheControllerOnly) {
    const Config running = parse(booth());
    const Config fresh = parse(booth("[demo]\nidle_timeout_s = 5\n"));
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.rebuild_controller);
    EXPECT_FALSE(p.reopen_inputs);
    EXPECT_FALSE(p.reopen_trace);
    EXPECT_TRUE(p.config.control == fresh.control);
}

TEST(ReloadPlan, ABadFileKeepsEverythingAndStillRereadsTheScene) {
    const Config running = parse(booth());
    const ReloadPlan p = plan_reload(running, nullptr); // the Player passes no config for a bad file
    EXPECT_FALSE(p.config_loaded);
    expect_nothing_but_the_scene(p);
    EXPECT_EQ(p.scene_path, running.scene);
    EXPECT_TRUE(p.config.input == running.input);
    EXPECT_TRUE(p.config.control == running.control);
    EXPECT_EQ(p.config.log.trace, running.log.trace);
}

// The config carries the typed choice: one backend key changed in its table reopens the input,
// and the same settings written as input.spec are the same choice (only the key that named it,
// kept for messages, differs).
TEST(ReloadPlan, ATypedBackendKeyAloneReopensTheInput) {
    const std::string evdev = "[input]\nbackend = \"evdev\"\n[input.evdev]\nname = \"Knob\"\n";
    const Config running = parse(evdev);
    const Config fresh = parse(evdev + "grab = false\n");
    ASSERT_FALSE(fresh.input.choice.evdev.grab);
    const ReloadPlan p = plan_reload(running, &fresh);
    EXPECT_TRUE(p.reopen_inputs);
    EXPECT_FALSE(p.rebuild_controller);
    EXPECT_FALSE(p.config.input.choice.evdev.grab);

    const Config whole = parse("[input]\nspec = \"evdev:name=Knob,grab=0\"\n");
    EXPECT_EQ(whole.input.choice, fresh.input.choice);
    EXPECT_EQ(whole.input.choice_key, "input.spec");
    EXPECT_EQ(fresh.input.choice_key, "input.evdev.name");
}

// --input is put over the file as a typed choice on every load, so a reload that changes only the
// file's input keeps the flag's input open.
TEST(ReloadPlan, TheInputFlagWinsOverTheFileAndKeepsTheInputOpen) {
    RunOverrides flags;
    std::string e;
    ASSERT_TRUE(parse_input_choice("gpio:chip=c,a=1,b=2,steps=2", &flags.input, &e)) << e;
    const Config running = parse(booth(), flags);
    const Config fresh = parse(booth("", "width = 64\nheight = 48\n", "t1.jsonl", "b.txt"), flags);
    EXPECT_EQ(running.input.choice.backend, "gpio");
    EXPECT_EQ(running.input.choice.gpio.encoder.quadrature.edges_per_detent, 2);
    EXPECT_EQ(running.input.choice_key, ""); // not a key of the file: errors say "input: ..."
    const ReloadPlan p = plan_reload(running, &fresh);
    expect_nothing_but_the_scene(p);
    EXPECT_EQ(p.config.input.choice, flags.input);
}

} // namespace
} // namespace pl
