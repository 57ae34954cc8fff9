// view_follow.cpp: the camera follows the patch's irradiance-weighted centre on a critically
// damped spring with a speed cap (no overshoot from rest, so no oscillation), settles exactly
// when the patch stands still (so a still patch gives a still picture), and keeps following one
// window's patch until another outweighs it clearly (hysteresis).
#include "control/view_follow.h"

#include <algorithm>
#include <cmath>
#include "control/solar.h" // wrap_deg_180

namespace pl {
namespace {
constexpr double kNinetyFivePercentOmegaT = 4.743864518390578; // (1 + w) e^-w = 0.05
constexpr double kTourAccelDegS2 = 10.0; // the tour starts and stops gently
} // namespace

const char* view_follow_name(ViewFollow f) {
    switch (f) {
    case ViewFollow::patch: return "patch";
    case ViewFollow::pan: return "pan";
    case ViewFollow::fixed: return "fixed";
    }
    return "?";
}

bool parse_view_follow(const std::string& name, ViewFollow* out) {
    for (ViewFollow f : {ViewFollow::patch, ViewFollow::pan, ViewFollow::fixed}) {
        if (name == view_follow_name(f)) {
            *out = f;
            return true;
        }
    }
    return false;
}

bool validate_view_settings(const ViewSettings& s, std::string* error) {
    auto fail = [&](const char* what) {
        if (error) *error = what;
        return false;
    };
    if (!std::isfinite(s.ease_time_s) || s.ease_time_s <= 0.0 || s.ease_time_s > 30.0)
        return fail("view ease_time_s: must be in (0, 30]");
    if (!std::isfinite(s.max_speed_deg_s) || s.max_speed_deg_s <= 0.0 || s.max_speed_deg_s > 720.0)
        return fail("view max_speed_deg_per_s: must be in (0, 720]");
    if (!std::isfinite(s.max_pitch_deg) || s.max_pitch_deg < 0.0 || s.max_pitch_deg > 89.0)
        return fail("view max_pitch_deg: must be in [0, 89]");
    if (!std::isfinite(s.switch_ratio) || s.switch_ratio <= 0.0 || s.switch_ratio > 1.0)
        return fail("view switch_ratio: must be in (0, 1]");
    return true;
}

ViewFollower::ViewFollower(const ViewSettings& settings, const ViewFrame& frame, ViewAim home) {
    reconfigure(settings, frame, home);
    yaw_.x = wrap_deg_180(home.yaw_deg);
    pitch_.x = clamp_pitch(home.pitch_deg);
}

void ViewFollower::reconfigure(const ViewSettings& settings, const ViewFrame& frame, ViewAim home) {
    s_ = settings;
    if (!validate_view_settings(s_, nullptr)) s_ = ViewSettings{};
    frame_ = frame;
    home_ = home;
    pitch_.x = clamp_pitch(pitch_.x);
}

double ViewFollower::clamp_pitch(double p) const {
    const double lo = std::max(frame_.pitch_min_deg, -s_.max_pitch_deg);
    const double hi = std::min(frame_.pitch_max_deg, s_.max_pitch_deg);
    return lo <= hi ? std::clamp(p, lo, hi) : 0.5 * (lo + hi);
}

std::optional<ViewAim> ViewFollower::choose(const ViewInput& in) {
    if (!in.groups.empty()) {
        const PatchGroup* g = &in.groups[0];
        for (const PatchGroup& c : in.groups)
            if (c.window == window_ && c.weight >= s_.switch_ratio * in.groups[0].weight) g = &c;
        window_ = g->window;
        return ViewAim{g->yaw_deg, aim_pitch(*g, frame_, s_.max_pitch_deg)};
    }
    window_ = -1;
    if (in.demo && in.preview) return ViewAim{in.preview->yaw_deg, clamp_pitch(in.preview->pitch_deg)};
    return std::nullopt;
}

// One exact critically damped step toward `goal`, then the speed cap.
void ViewFollower::ease_to(const ViewAim& goal, double dt, double speed_factor) {
    const double w = kNinetyFivePercentOmegaT / s_.ease_time_s;
    const double vmax = s_.max_speed_deg_s * speed_factor;
    auto step = [&](Spring& sp, double target, bool wraps) {
        const double err = wraps ? wrap_deg_180(sp.x - target) : sp.x - target;
        const double a = sp.v + w * err;
        const double ex = std::exp(-w * dt);
        double e1 = (err + a * dt) * ex;
        double v1 = (sp.v - w * a * dt) * ex;
        double delta = e1 - err; // how far this frame moves
        if (std::fabs(delta) > vmax * dt) {
            delta = std::copysign(vmax * dt, delta);
            e1 = err + delta;
        }
        v1 = std::clamp(v1, -vmax, vmax);
        if (std::fabs(e1) < 1e-3 && std::fabs(v1) < 1e-2) { e1 = 0.0; v1 = 0.0; } // settle exactly
        sp.x = wraps ? wrap_deg_180(target + e1) : target + e1;
        sp.v = v1;
    };
    step(yaw_, goal.yaw_deg, true);
    step(pitch_, clamp_pitch(goal.pitch_deg), false);
    pitch_.x = clamp_pitch(pitch_.x);
}

// Nothing lit and nothing coming: pan round the room at the tour speed, pitch home.
void ViewFollower::tour(double speed, double dt) {
    const double dv = std::clamp(speed - yaw_.v, -kTourAccelDegS2 * dt, kTourAccelDegS2 * dt);
    yaw_.v += dv;
    yaw_.x = wrap_deg_180(yaw_.x + yaw_.v * dt);
    const double yaw = yaw_.x, v = yaw_.v;
    ease_to({yaw, home_.pitch_deg}, dt); // the pitch part; the yaw is put back
    yaw_.x = yaw;
    yaw_.v = v;
}

ViewAim ViewFollower::update(const ViewInput& in) {
    const double dt = std::isfinite(in.dt_s) && in.dt_s > 0.0 ? in.dt_s : 0.0;
    if (s_.follow == ViewFollow::fixed) {
        yaw_ = {wrap_deg_180(home_.yaw_deg), 0.0};
        pitch_ = {clamp_pitch(home_.pitch_deg), 0.0};
        return aim();
    }
    if (s_.follow == ViewFollow::pan) {
        yaw_ = {wrap_deg_180(home_.yaw_deg + in.pan_yaw_deg), 0.0};
        pitch_ = {clamp_pitch(home_.pitch_deg), 0.0};
        return aim();
    }
    const std::optional<ViewAim> goal = choose(in);
    if (first_) { // the first picture already looks at the light: nothing to jump from
        first_ = false;
        if (goal) {
            yaw_ = {wrap_deg_180(goal->yaw_deg), 0.0};
            pitch_ = {clamp_pitch(goal->pitch_deg), 0.0};
        }
        return aim();
    }
    if (goal) {
        // Nothing lit yet, heading for where the light will come in: twice as fast, since
        // there is nothing on screen to lose.
        ease_to(*goal, dt, window_ < 0 ? 2.0 : 1.0);
    } else if (in.demo) {
        tour(in.tour_deg_per_s, dt);
    } else { // nothing lit under the knob: come to rest where the camera is
        const double w = kNinetyFivePercentOmegaT / s_.ease_time_s;
        ease_to({yaw_.x + yaw_.v / w, pitch_.x + pitch_.v / w}, dt);
    }
    return aim();
}

} // namespace pl
