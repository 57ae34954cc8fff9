// run_loop.cpp: `panolight run`'s entry point and its flags. The loop itself is the Player
// (app/player.h); what a reload changes is planned by plan_reload (app/reload_plan.h).
#include "app/run_loop.h"

#include <cmath>
#include <cstdlib>

#include "app/player.h"

namespace pl {

bool parse_clock(const std::string& s, double* fixed_hz, std::string* error) {
    if (s == "real") {
        *fixed_hz = 0.0;
        return true;
    }
    if (s.rfind("fixed:", 0) == 0) {
        char* end = nullptr;
        double hz = std::strtod(s.c_str() + 6, &end);
        if (end && *end == '\0' && std::isfinite(hz) && hz >= 1.0 && hz <= 1000.0) {
            *fixed_hz = hz;
            return true;
        }
    }
    *error = "--clock '" + s + "': expected 'real' or 'fixed:HZ' with HZ in [1, 1000]";
    return false;
}

void apply_overrides(const RunOverrides& f, Config* c) {
    if (!f.scene.empty()) c->scene = f.scene;
    if (!f.display_backend.empty()) c->display.backend = f.display_backend;
    if (!f.input_spec.empty()) {
        c->input.spec = f.input_spec;
        c->input.spec_key.clear(); // no longer a key of the file
    }
    if (f.width > 0 && f.height > 0) {
        c->display.width = f.width;
        c->display.height = f.height;
    }
    if (f.fullscreen) c->display.fullscreen = true;
    if (f.demo) c->control.start_in_demo = true;
    if (!f.trace.empty()) c->log.trace = f.trace;
}

int run_player(const RunOptions& options) {
    Player player(options);
    return player.run();
}

} // namespace pl
