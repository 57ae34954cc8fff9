// reload_plan.cpp: the pure half of a reload (reload_plan.h). Input, control and trace are
// compared with their structs' defaulted operator==, so a key added there reloads without an
// edit here.
#include "config/reload_plan.h"

namespace pl {

void apply_overrides(const RunOverrides& f, Config* c) {
    if (!f.scene.empty()) c->scene = f.scene;
    if (!f.display_backend.empty()) c->display.backend = f.display_backend;
    if (!f.input.backend.empty()) {
        c->input.choice = f.input;
        c->input.choice_key.clear(); // no longer a key of the file
    }
    if (f.width > 0 && f.height > 0) {
        c->display.width = f.width;
        c->display.height = f.height;
    }
    if (f.fullscreen) c->display.fullscreen = true;
    if (f.demo) c->control.start_in_demo = true;
    if (!f.trace.empty()) c->log.trace = f.trace;
}

std::vector<std::string> changed_display_keys(const DisplayConfig& a, const DisplayConfig& b) {
    // DisplayConfig has no operator== (config.h belongs to the config loader), and a changed key
    // must be named anyway. The structured bindings name every field: a field added to
    // DisplayConfig fails to compile here until it gets its key below.
    const auto& [backend, width, height, fullscreen, drm_device, drm_connector, drm_mode] = a;
    const auto& [backend_b, width_b, height_b, fullscreen_b, drm_device_b, drm_connector_b, drm_mode_b] = b;
    struct Key { const char* name; bool changed; };
    const Key keys[] = {
        {"display.backend", backend != backend_b},
        {"display.width", width != width_b},
        {"display.height", height != height_b},
        {"display.fullscreen", fullscreen != fullscreen_b},
        {"display.drm_device", drm_device != drm_device_b},
        {"display.drm_connector", drm_connector != drm_connector_b},
        {"display.drm_mode", drm_mode != drm_mode_b},
    };
    std::vector<std::string> changed;
    for (const Key& k : keys)
        if (k.changed) changed.push_back(k.name);
    return changed;
}

ReloadPlan plan_reload(const Config& running, const Config* fresh) {
    ReloadPlan plan;
    plan.config = running;
    plan.scene_path = running.scene;
    if (!fresh) return plan; // the scene is still read again, with the running config's path
    plan.config_loaded = true;
    plan.config = *fresh;
    plan.config.display = running.display;
    plan.restart_keys = changed_display_keys(running.display, fresh->display);
    plan.reopen_inputs = !(fresh->input == running.input);
    plan.rebuild_controller = !(fresh->control == running.control);
    plan.reopen_trace = fresh->log.trace != running.log.trace;
    plan.scene_path = fresh->scene;
    plan.scene_path_changed = fresh->scene != running.scene;
    return plan;
}

} // namespace pl
