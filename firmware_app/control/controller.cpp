// controller.cpp: knob events -> target sun -> eased displayed sun; idle demo with a day cycle
// and a view pan; smooth hand-overs both ways. Every motion goes through a critically damped
// spring (exact solution per frame, so any frame time is stable) or a smoothstep blend, so the
// displayed sun never jumps.
#include "control/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include "base/light.h"
#include "base/log.h"
#include "base/units.h"
#include "control/solar.h"

namespace pl {
namespace {

// Critically damped step response (1 + w) e^-w falls to 5% at w = 4.7439.
constexpr double kNinetyFivePercentOmegaT = 4.743864518390578;

double smoothstep01(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

bool finite(double x) { return std::isfinite(x); }

int days_in_month(int y, int m) {
    static const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return m == 2 && leap ? 29 : days[m - 1];
}

} // namespace

const char* knob_axis_name(KnobAxis axis) {
    switch (axis) {
    case KnobAxis::azimuth: return "azimuth";
    case KnobAxis::elevation: return "elevation";
    case KnobAxis::time_of_day: return "time_of_day";
    }
    return "?";
}

const char* control_mode_name(ControlMode mode) {
    return mode == ControlMode::demo ? "demo" : "interactive";
}

bool parse_knob_axis(const char* name, KnobAxis* out) {
    for (KnobAxis a : {KnobAxis::azimuth, KnobAxis::elevation, KnobAxis::time_of_day}) {
        if (std::string(name) == knob_axis_name(a)) {
            *out = a;
            return true;
        }
    }
    return false;
}

const char* demo_sun_name(DemoSun d) {
    switch (d) {
    case DemoSun::automatic: return "auto";
    case DemoSun::real: return "real";
    case DemoSun::showcase: return "showcase";
    }
    return "?";
}

bool parse_demo_sun(const std::string& name, DemoSun* out) {
    for (DemoSun d : {DemoSun::automatic, DemoSun::real, DemoSun::showcase}) {
        if (name == demo_sun_name(d)) {
            *out = d;
            return true;
        }
    }
    return false;
}

bool validate_control_settings(const ControlSettings& s, std::string* error) {
    auto fail = [&](const char* what) {
        if (error) *error = what;
        return false;
    };
    if (!finite(s.degrees_per_detent) || s.degrees_per_detent == 0.0 ||
        std::fabs(s.degrees_per_detent) > 90.0)
        return fail("degrees_per_detent: must be non-zero and within [-90, 90]");
    if (!finite(s.minutes_per_detent) || s.minutes_per_detent == 0.0 ||
        std::fabs(s.minutes_per_detent) > 720.0)
        return fail("minutes_per_detent: must be non-zero and within [-720, 720]");
    if (!finite(s.azimuth_min_deg) || !finite(s.azimuth_max_deg) || s.azimuth_min_deg < -180.0 ||
        s.azimuth_max_deg > 180.0 || s.azimuth_min_deg >= s.azimuth_max_deg)
        return fail("azimuth limits: need -180 <= min < max <= 180");
    if (!finite(s.elevation_min_deg) || !finite(s.elevation_max_deg) ||
        s.elevation_min_deg < -90.0 || s.elevation_max_deg > 90.0 ||
        s.elevation_min_deg >= s.elevation_max_deg)
        return fail("elevation limits: need -90 <= min < max <= 90");
    if (!finite(s.ease_time_s) || s.ease_time_s <= 0.0 || s.ease_time_s > 5.0)
        return fail("ease_time_s: must be in (0, 5]");
    if (!finite(s.idle_timeout_s) || s.idle_timeout_s < 0.0)
        return fail("idle_timeout_s: must be >= 0 (0 = never)");
    if (!finite(s.demo_day_length_s) || s.demo_day_length_s <= 0.0)
        return fail("demo day_length_s: must be > 0");
    if (!finite(s.demo_night_speedup) || s.demo_night_speedup < 1.0 || s.demo_night_speedup > 100.0)
        return fail("demo night_speedup: must be in [1, 100]");
    if (!finite(s.demo_pan_deg_per_s) || std::fabs(s.demo_pan_deg_per_s) > 90.0)
        return fail("demo pan_deg_per_s: must be within [-90, 90]");
    if (!finite(s.demo_blend_s) || s.demo_blend_s < 0.0 || s.demo_blend_s > 60.0)
        return fail("demo blend_s: must be in [0, 60]");
    if (!finite(s.latitude_deg) || std::fabs(s.latitude_deg) > 90.0)
        return fail("latitude: must be within [-90, 90]");
    if (!finite(s.longitude_deg) || std::fabs(s.longitude_deg) > 180.0)
        return fail("longitude: must be within [-180, 180]");
    if (!finite(s.utc_offset_hours) || std::fabs(s.utc_offset_hours) > 14.0)
        return fail("utc_offset_hours: must be within [-14, 14]");
    if (s.year < 1901 || s.year > 2099 || s.month < 1 || s.month > 12 || s.day < 1 ||
        s.day > days_in_month(s.year, s.month))
        return fail("date: must be a real date in 1901..2099");
    if (!finite(s.start_clock_min) || s.start_clock_min < 0.0 || s.start_clock_min >= 1440.0)
        return fail("start time: must be in [00:00, 24:00)");
    if (!finite(s.north_azimuth_deg) || std::fabs(s.north_azimuth_deg) > 360.0)
        return fail("north_azimuth_deg: must be within [-360, 360]");
    return validate_view_settings(s.view, error);
}

Controller::Controller(const ControlSettings& settings, const Light& initial, int64_t now_ns)
    : s_(settings) {
    std::string why;
    if (!validate_control_settings(s_, &why)) {
        // The config loader rejects these with file and line; this guards programmatic use.
        PL_WARN("controller: %s; using the default settings", why.c_str());
        s_ = ControlSettings{};
    }
    day_start_unix_s_ = unix_from_utc(s_.year, s_.month, s_.day, 0, 0, 0.0) -
                        s_.utc_offset_hours * 3600.0;
    int up = 0;
    for (int m = 0; m < 1440; m += 5) {
        const SolarPosition p = solar_position(day_start_unix_s_ + m * 60.0, s_.latitude_deg,
                                               s_.longitude_deg, Refraction::none);
        up += p.geometric_elevation_deg > 0.0 ? 1 : 0;
    }
    daylight_min_ = up * 5.0;

    az_limit_ = s_.azimuth_wrap ? AzLimit::wrap : AzLimit::clamp;
    el_lo_ = s_.elevation_min_deg;
    el_hi_ = s_.elevation_max_deg;
    demo_sun_ = DemoSun::real; // showcase (and auto) need the scene: set_light_survey()
    axis_ = s_.start_axis;
    manual_axis_ = axis_ == KnobAxis::time_of_day ? KnobAxis::azimuth : axis_;
    manual_az_ = clamp_azimuth(wrap_deg_180(finite(initial.azimuth_deg) ? initial.azimuth_deg : 180.0));
    manual_el_ = clamp_elevation(finite(initial.elevation_deg) ? initial.elevation_deg : 10.0);
    clock_min_ = s_.start_clock_min;
    if (axis_ == KnobAxis::time_of_day) {
        target_from_clock(clock_min_, &target_az_, &target_el_);
    } else {
        target_az_ = manual_az_;
        target_el_ = manual_el_;
    }
    if (s_.start_in_demo) {
        mode_ = ControlMode::demo;
        demo_clock_min_ = clock_min_;
        demo_elapsed_s_ = s_.demo_blend_s; // already in the cycle: nothing to blend from
        target_from_clock(demo_clock_min_, &target_az_, &target_el_);
        hold_az_ = target_az_;
        hold_el_ = target_el_;
        yaw_.v = s_.demo_pan_deg_per_s;
    }
    az_.x = target_az_;
    el_.x = target_el_;
    last_ns_ = last_activity_ns_ = now_ns;

    out_.light.type = LightType::sun;
    out_.light.azimuth_deg = az_.x;
    out_.light.elevation_deg = el_.x;
    out_.target_azimuth_deg = target_az_;
    out_.target_elevation_deg = target_el_;
    out_.mode = mode_;
    out_.axis = axis_;
    out_.clock_min = mode_ == ControlMode::demo ? demo_clock_min_ : clock_min_;
}

double Controller::clamp_azimuth(double az) const {
    switch (az_limit_) {
    case AzLimit::wrap: return wrap_deg_180(az);
    case AzLimit::clamp: return std::clamp(az, s_.azimuth_min_deg, s_.azimuth_max_deg);
    case AzLimit::arc: break;
    }
    const double d = wrap_deg_360(az - arc_lo_);
    if (d <= arc_span_) return wrap_deg_180(arc_lo_ + d);
    // Outside the arc: the nearer end (a turn past an end stops there).
    return d - arc_span_ < 360.0 - d ? wrap_deg_180(arc_lo_ + arc_span_) : wrap_deg_180(arc_lo_);
}

double Controller::clamp_elevation(double el) const { return std::clamp(el, el_lo_, el_hi_); }

KnobRange Controller::knob_range() const {
    KnobRange r;
    r.azimuth_wraps = az_limit_ == AzLimit::wrap;
    r.azimuth_lo_deg = az_limit_ == AzLimit::clamp ? s_.azimuth_min_deg : arc_lo_;
    r.azimuth_span_deg = az_limit_ == AzLimit::clamp ? s_.azimuth_max_deg - s_.azimuth_min_deg : arc_span_;
    r.elevation_lo_deg = el_lo_;
    r.elevation_hi_deg = el_hi_;
    r.from_scene = az_limit_ == AzLimit::arc;
    return r;
}

void Controller::target_from_clock(double clock_min, double* az, double* el) const {
    const SolarPosition p =
        solar_position(day_start_unix_s_ + clock_min * 60.0, s_.latitude_deg, s_.longitude_deg,
                       s_.refraction ? Refraction::standard : Refraction::none);
    // The real sun keeps its real azimuth unless the config clamps it; only the configured
    // elevation limits apply (the scene's range is the hand's, not the sky's).
    const double az_real = compass_to_scene_azimuth(p.azimuth_deg, s_.north_azimuth_deg);
    *az = az_limit_ == AzLimit::clamp ? clamp_azimuth(az_real) : az_real;
    *el = std::clamp(p.elevation_deg, s_.elevation_min_deg, s_.elevation_max_deg);
}

// The clock time on the booth's date whose sun is closest (by angle) to (az, el): where the
// time axis and the demo pick up from a hand-set sun, so that switching hardly moves it.
double Controller::nearest_clock_min(double az, double el) const {
    const glm::dvec3 want = sun_direction(az, el);
    auto closeness = [&](double m) {
        double a = 0.0, e = 0.0;
        target_from_clock(m, &a, &e);
        return glm::dot(sun_direction(a, e), want);
    };
    double best_m = 0.0, best = -2.0;
    for (double m = 0.0; m < 1440.0; m += 4.0) {
        const double c = closeness(m);
        if (c > best) { best = c; best_m = m; }
    }
    const double lo = best_m - 4.0;
    for (double m = lo; m <= best_m + 4.0; m += 0.25) {
        const double c = closeness(m);
        if (c > best) { best = c; best_m = m; }
    }
    return std::fmod(best_m + 1440.0, 1440.0);
}

void Controller::enter_demo(int64_t now_ns) {
    (void)now_ns;
    if (mode_ == ControlMode::demo) return;
    mode_ = ControlMode::demo;
    out_.mode_changed = true;
    ++out_.demo_entries;
    hold_az_ = az_.x; // blend from what is shown, so nothing moves at the switch
    hold_el_ = el_.x;
    demo_elapsed_s_ = 0.0;
    demo_clock_min_ = axis_ == KnobAxis::time_of_day ? clock_min_ : nearest_clock_min(az_.x, el_.x);
    if (demo_sun_ == DemoSun::showcase) showcase_phase_ = nearest_showcase_phase(az_.x, el_.x);
    pressed_ = long_seen_ = press_woke_ = false;
    PL_DEBUG("controller: idle, demo from %02d:%02d", static_cast<int>(demo_clock_min_) / 60,
             static_cast<int>(demo_clock_min_) % 60);
}

void Controller::take_over(int64_t now_ns) {
    (void)now_ns;
    mode_ = ControlMode::interactive;
    out_.mode_changed = true;
    ++out_.takeovers;
    // The visitor starts from the demo's current target: the spring keeps position and speed.
    manual_az_ = target_az_;
    manual_el_ = target_el_;
    if (axis_ == KnobAxis::time_of_day) {
        clock_min_ = demo_elapsed_s_ >= s_.demo_blend_s && demo_sun_ == DemoSun::real
                         ? demo_clock_min_
                         : nearest_clock_min(target_az_, target_el_);
    }
}

void Controller::apply_detents(int n) {
    refresh_scene_limits();
    switch (axis_) {
    case KnobAxis::azimuth:
        manual_az_ = clamp_azimuth(manual_az_ + n * s_.degrees_per_detent);
        break;
    case KnobAxis::elevation:
        manual_el_ = clamp_elevation(manual_el_ + n * s_.degrees_per_detent);
        break;
    case KnobAxis::time_of_day:
        clock_min_ = std::fmod(clock_min_ + n * s_.minutes_per_detent, 1440.0);
        if (clock_min_ < 0.0) clock_min_ += 1440.0;
        // Hours without a patch (night, the sun behind the window wall) are skipped: the clock
        // goes on in the same direction to the first time that shows one.
        if (shown_min_ > 0.0 && n != 0) {
            const double step = (n > 0 ? 1.0 : -1.0) * std::max(2.0, std::fabs(s_.minutes_per_detent));
            for (int i = 0; i < 1440 && !clock_shown(clock_min_); ++i) {
                clock_min_ = std::fmod(clock_min_ + step + 1440.0, 1440.0);
            }
        }
        break;
    }
}

void Controller::consume(const InputEvent& e, int64_t now_ns) {
    ++out_.events;
    if (out_.oldest_event_t_ns == 0 || e.t_ns < out_.oldest_event_t_ns) out_.oldest_event_t_ns = e.t_ns;
    switch (e.type) {
    case InputEventType::connected:
        ++out_.device_connected;
        out_.device_present = true;
        return; // a cable plugged in is nobody's hand: not activity
    case InputEventType::lost:
        ++out_.device_lost;
        out_.device_present = false;
        pressed_ = long_seen_ = false; // its release will never come
        return;
    default:
        break;
    }
    last_activity_ns_ = now_ns;
    const bool woke = mode_ == ControlMode::demo;
    if (woke) take_over(now_ns);
    switch (e.type) {
    case InputEventType::rotate:
        out_.detents += e.detents;
        apply_detents(e.detents);
        break;
    case InputEventType::press:
        ++out_.presses;
        pressed_ = true;
        long_seen_ = false;
        press_woke_ = woke; // the press that wakes the demo only takes over
        break;
    case InputEventType::long_press:
        ++out_.long_presses;
        if (woke) press_woke_ = true;
        if (!long_seen_ && !press_woke_ && s_.long_press_cycles) {
            if (axis_ == KnobAxis::time_of_day) {
                axis_ = manual_axis_;
                manual_az_ = target_az_; // keep the sun where the clock put it
                manual_el_ = target_el_;
            } else {
                manual_axis_ = axis_;
                clock_min_ = nearest_clock_min(manual_az_, manual_el_);
                axis_ = KnobAxis::time_of_day;
            }
        }
        long_seen_ = true;
        break;
    case InputEventType::release:
        if (pressed_ && !long_seen_ && !press_woke_ && !woke) {
            if (axis_ == KnobAxis::azimuth) axis_ = KnobAxis::elevation;
            else if (axis_ == KnobAxis::elevation) axis_ = KnobAxis::azimuth;
            // time_of_day: a click does nothing; a long press leaves it.
        }
        pressed_ = long_seen_ = press_woke_ = false;
        break;
    default:
        break;
    }
}

// The real day's clock. A whole day takes demo_day_length_s; the night part runs night_speedup
// times faster. With the scene's survey "night" is every minute without a patch, and it runs fast
// enough to take at most kDarkShare of the cycle (1.2 s of the default 60).
void Controller::advance_real_clock(double dt) {
    constexpr double kDarkShare = 0.02;
    double k = s_.demo_night_speedup, bright = daylight_min_;
    if (shown_min_ > 0.0) {
        bright = shown_min_;
        k = std::max(k, (1440.0 - bright) / bright * (1.0 - kDarkShare) / kDarkShare);
    }
    const double rate = (bright + (1440.0 - bright) / k) / s_.demo_day_length_s;
    bool up = false;
    if (shown_min_ > 0.0) {
        up = clock_shown(demo_clock_min_);
    } else {
        const SolarPosition p = solar_position(day_start_unix_s_ + demo_clock_min_ * 60.0, s_.latitude_deg,
                                               s_.longitude_deg, Refraction::none);
        up = p.geometric_elevation_deg > 0.0;
    }
    demo_clock_min_ = std::fmod(demo_clock_min_ + (up ? rate : rate * k) * dt, 1440.0);
}

void Controller::advance_demo(double dt) {
    demo_elapsed_s_ += dt;
    double az = 0.0, el = 0.0;
    if (demo_sun_ == DemoSun::showcase) {
        showcase_phase_ = std::fmod(showcase_phase_ + dt / s_.demo_day_length_s, 1.0);
        showcase_target(showcase_phase_, &az, &el);
    } else {
        advance_real_clock(dt);
        target_from_clock(demo_clock_min_, &az, &el);
    }
    const double b = s_.demo_blend_s > 0.0 ? smoothstep01(demo_elapsed_s_ / s_.demo_blend_s) : 1.0;
    const double daz = az_limit_ != AzLimit::clamp ? wrap_deg_180(az - hold_az_) : az - hold_az_;
    // The demo's sun is not the hand's: only configured limits hold it (the scene's range would
    // stop the real sun's path).
    target_az_ = az_limit_ == AzLimit::clamp ? clamp_azimuth(hold_az_ + b * daz) : wrap_deg_180(hold_az_ + b * daz);
    target_el_ = std::clamp(hold_el_ + b * (el - hold_el_), s_.elevation_min_deg, s_.elevation_max_deg);
}

// Exact critically damped spring toward a fixed target over dt: e(t) = (e0 + (v0 + w e0) t) e^-wt.
void Controller::ease(double dt) {
    const double w = kNinetyFivePercentOmegaT / s_.ease_time_s;
    auto step = [&](Spring& sp, double err) {
        const double a = sp.v + w * err;
        const double ex = std::exp(-w * dt);
        const double e1 = (err + a * dt) * ex;
        sp.v = (sp.v - w * a * dt) * ex;
        return e1;
    };
    const bool wraps = az_limit_ != AzLimit::clamp;
    const double az_err = wraps ? wrap_deg_180(az_.x - target_az_) : az_.x - target_az_;
    double e_az = step(az_, az_err);
    double e_el = step(el_, el_.x - target_el_);
    // Settle exactly once close, so a still sun reports no change and the highlight is reused.
    if (std::fabs(e_az) < 1e-4 && std::fabs(az_.v) < 1e-3) { e_az = 0.0; az_.v = 0.0; }
    if (std::fabs(e_el) < 1e-4 && std::fabs(el_.v) < 1e-3) { e_el = 0.0; el_.v = 0.0; }
    // Targets are inside the limits and a step from rest does not overshoot, so only the
    // configured clamp is applied again here.
    az_.x = wraps ? wrap_deg_180(target_az_ + e_az) : clamp_azimuth(target_az_ + e_az);
    el_.x = std::clamp(target_el_ + e_el, std::min(el_lo_, s_.elevation_min_deg), std::max(el_hi_, s_.elevation_max_deg));

    // View yaw: in demo it accelerates to the pan speed over blend_s; in interactive use it glides
    // back home (yaw 0) on a slow spring that starts from the pan's speed.
    if (mode_ == ControlMode::demo) {
        const double goal = s_.demo_pan_deg_per_s;
        const double accel = s_.demo_blend_s > 0.0 ? std::fabs(goal) / s_.demo_blend_s + 1e-9
                                                   : std::numeric_limits<double>::infinity();
        const double dv = std::clamp(goal - yaw_.v, -accel * dt, accel * dt);
        yaw_.v += dv;
        yaw_.x = wrap_deg_180(yaw_.x + yaw_.v * dt);
    } else if (yaw_.x != 0.0 || yaw_.v != 0.0) {
        const double wy = kNinetyFivePercentOmegaT / std::max(0.5, 2.0 * s_.demo_blend_s);
        const double err = wrap_deg_180(yaw_.x);
        const double a = yaw_.v + wy * err;
        const double ex = std::exp(-wy * dt);
        double e1 = (err + a * dt) * ex;
        yaw_.v = (yaw_.v - wy * a * dt) * ex;
        if (std::fabs(e1) < 1e-4 && std::fabs(yaw_.v) < 1e-3) { e1 = 0.0; yaw_.v = 0.0; }
        yaw_.x = wrap_deg_180(e1);
    }
}

const ControlOutput& Controller::update(std::span<const InputEvent> events, int64_t now_ns) {
    const double dt = now_ns > last_ns_ ? static_cast<double>(now_ns - last_ns_) * 1e-9 : 0.0;
    if (now_ns > last_ns_) last_ns_ = now_ns;
    out_.events = 0;
    out_.oldest_event_t_ns = 0;
    out_.mode_changed = false;

    for (const InputEvent& e : events) consume(e, last_ns_);

    const int64_t timeout_ns = static_cast<int64_t>(s_.idle_timeout_s * 1e9);
    if (mode_ == ControlMode::interactive && s_.idle_timeout_s > 0.0 &&
        last_ns_ - last_activity_ns_ >= timeout_ns)
        enter_demo(last_ns_);

    if (mode_ == ControlMode::demo) {
        advance_demo(dt);
    } else if (axis_ == KnobAxis::time_of_day) {
        target_from_clock(clock_min_, &target_az_, &target_el_);
    } else {
        target_az_ = manual_az_;
        target_el_ = manual_el_;
    }
    ease(dt);

    const bool changed = first_frame_ || az_.x != out_.light.azimuth_deg ||
                         el_.x != out_.light.elevation_deg;
    first_frame_ = false;
    out_.light.type = LightType::sun;
    out_.light.azimuth_deg = az_.x;
    out_.light.elevation_deg = el_.x;
    out_.light_changed = changed;
    out_.target_azimuth_deg = target_az_;
    out_.target_elevation_deg = target_el_;
    out_.view_yaw_deg = yaw_.x;
    out_.mode = mode_;
    out_.axis = axis_;
    out_.clock_min = mode_ == ControlMode::demo ? demo_clock_min_ : clock_min_;
    update_preview();
    return out_;
}

// ---- The scene's survey: knob range, time skipping, the demo's sun ----

bool Controller::clock_shown(double clock_min) const {
    if (clock_shown_.empty()) return true;
    const int n = static_cast<int>(clock_shown_.size());
    double m = std::fmod(clock_min, 1440.0);
    if (m < 0.0) m += 1440.0;
    const int i = std::clamp(static_cast<int>(m / 1440.0 * n), 0, n - 1);
    return clock_shown_[static_cast<size_t>(i)] != 0;
}

// The scene's range for the hand: the azimuths that show a patch at the elevation dialled in
// (the smallest arc holding them all, i.e. all but the widest gap), and the elevations that show
// one at the azimuth dialled in. Configured limits are kept as they are.
void Controller::refresh_scene_limits() {
    if (survey_.empty()) return;
    if (!s_.azimuth_range_given) {
        const int n = 360;
        std::vector<bool> on(n);
        int count = 0;
        for (int a = 0; a < n; ++a) count += (on[a] = survey_.shown(-180.0 + a, manual_el_)) ? 1 : 0;
        if (count == 0 || count == n) {
            az_limit_ = AzLimit::wrap; // nothing to aim for at this height, or every way shows one
        } else {
            int best_len = -1, best_end = 0; // the widest gap of unshown azimuths, circularly
            for (int a = 0; a < n; ++a) {
                if (on[a] || !on[(a + n - 1) % n]) continue; // a gap starts at a
                int len = 0;
                while (!on[(a + len) % n]) ++len;
                if (len > best_len) { best_len = len; best_end = (a + len) % n; }
            }
            az_limit_ = AzLimit::arc;
            arc_lo_ = -180.0 + best_end;
            arc_span_ = static_cast<double>(n - best_len - 1);
        }
    }
    if (!s_.elevation_range_given) {
        double lo = 1e9, hi = -1e9;
        for (double e = std::ceil(s_.elevation_min_deg); e <= s_.elevation_max_deg; e += 1.0)
            if (survey_.shown(manual_az_, e)) { lo = std::min(lo, e); hi = std::max(hi, e); }
        if (lo < hi) { el_lo_ = lo; el_hi_ = hi; }
        else { el_lo_ = s_.elevation_min_deg; el_hi_ = s_.elevation_max_deg; }
    }
}

void Controller::set_light_survey(const LightSurvey& survey) {
    survey_ = survey;
    if (survey_.empty()) return;
    // The real sun of the date, every 2 minutes: does it show a patch?
    clock_shown_.assign(720, 0);
    int shown = 0;
    for (size_t i = 0; i < clock_shown_.size(); ++i) {
        double az = 0.0, el = 0.0;
        target_from_clock(static_cast<double>(i) * 2.0 + 1.0, &az, &el);
        clock_shown_[i] = survey_.shown(az, el) ? 1 : 0;
        shown += clock_shown_[i];
    }
    shown_min_ = shown * 2.0;
    if (shown == 0) clock_shown_.clear(); // nothing to skip to: the plain day and night
    refresh_scene_limits();
    manual_az_ = clamp_azimuth(manual_az_);
    refresh_scene_limits(); // the elevation range at the azimuth the hand now starts from
    manual_el_ = clamp_elevation(manual_el_);
    choose_demo_sun();
    const KnobRange r = knob_range();
    if (r.azimuth_wraps)
        PL_INFO("knob: azimuth turns round (%s)", s_.azimuth_range_given ? "configured" : "every way shows a patch, or none does");
    else
        PL_INFO("knob: azimuth %.0f..%.0f (%s), elevation %.0f..%.0f", r.azimuth_lo_deg,
                wrap_deg_180(r.azimuth_lo_deg + r.azimuth_span_deg), r.from_scene ? "from the scene" : "configured",
                r.elevation_lo_deg, r.elevation_hi_deg);
    if (first_frame_) { // nothing shown yet: start where the limits and the demo put the sun
        if (mode_ == ControlMode::demo) {
            // A demo started by --demo begins where the light shows (its first shown minute).
            for (int i = 0; i < 720 && demo_sun_ == DemoSun::real && !clock_shown(demo_clock_min_); ++i)
                demo_clock_min_ = std::fmod(demo_clock_min_ + 2.0, 1440.0);
            if (demo_sun_ == DemoSun::showcase) showcase_target(showcase_phase_, &target_az_, &target_el_);
            else target_from_clock(demo_clock_min_, &target_az_, &target_el_);
            hold_az_ = target_az_;
            hold_el_ = target_el_;
        } else if (axis_ != KnobAxis::time_of_day) {
            target_az_ = manual_az_;
            target_el_ = manual_el_;
        }
        az_ = {target_az_, 0.0};
        el_ = {target_el_, 0.0};
        out_.light.azimuth_deg = az_.x;
        out_.light.elevation_deg = el_.x;
        out_.target_azimuth_deg = target_az_;
        out_.target_elevation_deg = target_el_;
    }
}

// auto: the real sun if it shows a patch for a good part of the day (5 hours), else the arc.
void Controller::choose_demo_sun() {
    constexpr double kRealEnoughMin = 300.0;
    build_showcase_arc();
    const bool arc = !arc_az_.empty();
    DemoSun d = s_.demo_sun;
    if (d == DemoSun::automatic) d = shown_min_ >= kRealEnoughMin || !arc ? DemoSun::real : DemoSun::showcase;
    if (d == DemoSun::showcase && !arc) {
        PL_WARN("demo.sun: no sun direction shows a patch in this room; showing the real sun");
        d = DemoSun::real;
    }
    demo_sun_ = d;
    char why[160];
    snprintf(why, sizeof why, "the real sun of %04d-%02d-%02d shows a patch for %.1f h", s_.year, s_.month,
             s_.day, shown_min_ / 60.0);
    if (d == DemoSun::real)
        PL_INFO("demo sun: real (%s%s)", s_.demo_sun == DemoSun::automatic ? "auto: " : "", why);
    else
        PL_INFO("demo sun: showcase (%s%s): azimuth %.0f%s%.0f at elevation %.0f",
                s_.demo_sun == DemoSun::automatic ? "auto: " : "", why, arc_az_.front(),
                arc_loop_ ? " all the way round from " : " to ", arc_loop_ ? arc_az_.front() : arc_az_.back(),
                arc_el_);
}

// The showcase: of each survey row between 10 and 70 degrees high, the longest run of azimuths
// that shows the patch well (twice the shown bar); the row and run with the most light win.
void Controller::build_showcase_arc() {
    arc_az_.clear();
    arc_loop_ = false;
    double best = 0.0;
    const int n = survey_.n_az;
    for (int e = 0; e < survey_.n_el; ++e) {
        const double el = survey_.el_min_deg + e * survey_.el_step_deg;
        if (el < 10.0 || el > 70.0) continue;
        auto score = [&](int a) { return static_cast<double>(survey_.score[static_cast<size_t>(e) * n + ((a % n) + n) % n]); };
        auto good = [&](int a) { return score(a) >= 2.0 * kShownFraction; };
        int all = 0;
        double total = 0.0;
        for (int a = 0; a < n; ++a) { all += good(a) ? 1 : 0; total += score(a); }
        if (all == n) { // every way: round and round
            if (total > best) {
                best = total;
                arc_loop_ = true;
                arc_el_ = el;
                arc_az_.clear();
                for (int a = 0; a < n; ++a) arc_az_.push_back(-180.0 + a * survey_.az_step_deg);
            }
            continue;
        }
        for (int a = 0; a < n; ++a) {
            if (!good(a) || good(a - 1)) continue; // runs start after an unshown azimuth
            double sum = 0.0;
            int len = 0;
            while (good(a + len)) sum += score(a + len++);
            if (len >= 3 && sum > best) {
                best = sum;
                arc_loop_ = false;
                arc_el_ = el;
                arc_az_.clear();
                for (int i = 0; i < len; ++i) arc_az_.push_back(wrap_deg_180(-180.0 + (a + i) * survey_.az_step_deg));
            }
        }
    }
}

// Position along the arc for phase [0, 1): there and back with a cosine (it slows to a stop at the
// ends), or once round for a loop.
void Controller::showcase_target(double phase, double* az, double* el) const {
    *el = arc_el_;
    if (arc_az_.empty()) { *az = az_.x; return; }
    const double n = static_cast<double>(arc_az_.size());
    if (arc_loop_) {
        *az = wrap_deg_180(arc_az_.front() + 360.0 * phase);
        return;
    }
    const double u = (n - 1.0) * (0.5 - 0.5 * std::cos(2.0 * kPi * phase));
    const size_t i = std::min(static_cast<size_t>(u), arc_az_.size() - 1);
    const size_t j = std::min(i + 1, arc_az_.size() - 1);
    *az = wrap_deg_180(arc_az_[i] + (u - static_cast<double>(i)) * wrap_deg_180(arc_az_[j] - arc_az_[i]));
}

// The phase whose arc point is nearest (by angle) to (az, el), on the way out.
double Controller::nearest_showcase_phase(double az, double el) const {
    const glm::dvec3 want = sun_direction(az, el);
    double best = -2.0, best_p = 0.0;
    for (int k = 0; k < 200; ++k) {
        const double p = arc_loop_ ? k / 200.0 : 0.5 * k / 199.0;
        double a = 0.0, e = 0.0;
        showcase_target(p, &a, &e);
        const double c = glm::dot(sun_direction(a, e), want);
        if (c > best) { best = c; best_p = p; }
    }
    return best_p;
}

// In demo, while the shown sun lights nothing: the next sun that will (the real day's next
// shown minute, or the showcase arc's current point).
void Controller::update_preview() {
    out_.has_preview = false;
    if (mode_ != ControlMode::demo || survey_.empty()) return;
    double az = target_az_, el = target_el_;
    if (demo_sun_ == DemoSun::real) {
        if (clock_shown_.empty()) return;
        double m = demo_clock_min_;
        int i = 0;
        for (; i < 720 && !clock_shown(m); ++i) m += 2.0;
        if (i == 720) return;
        target_from_clock(std::fmod(m, 1440.0), &az, &el);
    } else {
        showcase_target(showcase_phase_, &az, &el);
    }
    out_.has_preview = true;
    out_.preview_light.type = LightType::sun;
    out_.preview_light.azimuth_deg = az;
    out_.preview_light.elevation_deg = el;
}

} // namespace pl
