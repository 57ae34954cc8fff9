// reload_plan.h: what a SIGHUP changes in a running player, decided from the running config and
// the reloaded one alone: no I/O, no GL, so that every rule of docs/reliability.md ("Reload") is
// a unit test. The Player (app/player.h) applies the plan: it opens, rebuilds and logs, and a
// step that fails there keeps the old part running.
#pragma once
#include <string>
#include <vector>
#include "config/config.h"

namespace pl {

// The command-line flags that override the config file; kept so that a reload (SIGHUP) applies
// them again over the fresh file. Empty / false = not given.
struct RunOverrides {
    std::string scene, display_backend, trace;
    InputChoice input;             // --input, read through the key tables (backend "" = not given)
    int width = 0, height = 0;     // --size (0 = not given)
    bool fullscreen = false, demo = false;
};

// Puts the flags over a loaded config (`input.choice_key` is cleared when --input replaces the choice).
void apply_overrides(const RunOverrides& flags, Config* config);

struct ReloadPlan {
    // false: there is no config file, or it failed to load; every setting stays as it runs.
    bool config_loaded = false;
    // What runs after the reload: the reloaded file (flags put over it), with the running display.
    Config config;
    // The display keys that changed ("display.width", in DisplayConfig's order). A display is
    // only opened at start: each is logged as needing a restart and its running value stays.
    std::vector<std::string> restart_keys;
    bool reopen_inputs = false;      // any InputConfig value differs: close the backends, open the new
    bool rebuild_controller = false; // any ControlSettings value differs: a new controller
    bool reopen_trace = false;       // log.trace differs: close the old file, open the new one
    // The scene is read again on every reload, its path changed or not (a deploy replaces the
    // file in place); one that fails to load keeps the last good content.
    std::string scene_path;          // "" = the bundled room
    bool scene_path_changed = false;
};

// `fresh`: the reloaded config file with the command-line flags put over it (apply_overrides),
// or nullptr when there is no file or it failed to load.
ReloadPlan plan_reload(const Config& running, const Config* fresh);

// The config keys of the DisplayConfig values that differ between `a` and `b`, in field order.
std::vector<std::string> changed_display_keys(const DisplayConfig& a, const DisplayConfig& b);

} // namespace pl
