// controller.h: the knob-to-sun controller. Plain data, no devices, no clock of its own: the run
// loop hands it each frame's InputEvents and the frame time, and it returns where the displayed
// sun stands, whether it moved, the demo view pan and the counters. See docs/control.md.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>
#include "control/light_survey.h"
#include "control/view_follow.h"
#include "input/input_event.h"
#include "scene/scene.h"

namespace pl {

// What the knob turns.
enum class KnobAxis { azimuth, elevation, time_of_day };
// Who drives the sun: the visitor, or the idle demo.
enum class ControlMode { interactive, demo };

const char* knob_axis_name(KnobAxis axis);       // "azimuth", "elevation", "time_of_day"
const char* control_mode_name(ControlMode mode); // "interactive", "demo" (the trace's words)
// Parses the names above; false for anything else.
bool parse_knob_axis(const char* name, KnobAxis* out);

// Which sun the demo shows (docs/control.md, "The demo's sun"): the real one of the booth's date
// and place (hours without a patch passed quickly), an arc through the windows chosen from the
// scene, or (auto) real when the real sun shows a patch long enough, else the arc.
enum class DemoSun { automatic, real, showcase };
const char* demo_sun_name(DemoSun d); // "auto", "real", "showcase"
bool parse_demo_sun(const std::string& name, DemoSun* out);

// Everything the controller is tuned by. The config file's [knob], [demo] and [location]
// tables fill it (config/config.h); the defaults here are the documented defaults.
struct ControlSettings {
    // Knob mapping.
    KnobAxis start_axis = KnobAxis::azimuth;
    double degrees_per_detent = 2.0;  // azimuth and elevation axes
    double minutes_per_detent = 10.0; // time_of_day axis
    bool long_press_cycles = true;    // a long press switches azimuth/elevation <-> time_of_day
    // Limits. Azimuth is the scene's phi (projection.h), degrees.
    bool azimuth_wrap = true;         // true: turn around forever; false: clamp to [min, max]
    double azimuth_min_deg = -180.0;
    double azimuth_max_deg = 180.0;
    double elevation_min_deg = -5.0;
    double elevation_max_deg = 85.0;
    // The config named azimuth_wrap or an azimuth limit (elevation limit): those win. Otherwise
    // set_light_survey() takes the range from the scene: the directions that show a patch.
    bool azimuth_range_given = false;
    bool elevation_range_given = false;
    // Easing: a critically damped spring that covers 95% of a step in ease_time_s.
    double ease_time_s = 0.12;

    // Demo mode.
    double idle_timeout_s = 60.0;     // <= 0: never enter demo by itself
    double demo_day_length_s = 60.0;  // one simulated day (daylight part) takes this long
    double demo_night_speedup = 4.0;  // the clock runs this much faster while the sun is down
    double demo_pan_deg_per_s = 3.0;  // view yaw speed in demo
    double demo_blend_s = 2.0;        // ease into the day cycle / out of the pan over this long
    bool start_in_demo = false;
    DemoSun demo_sun = DemoSun::automatic;

    // Where and when the booth is, for time_of_day and the demo's day cycle.
    double latitude_deg = 48.137;     // Munich
    double longitude_deg = 11.575;
    double utc_offset_hours = 1.0;    // the booth's clock: local = UTC + offset
    int year = 2026, month = 6, day = 21;
    double start_clock_min = 12.0 * 60.0; // local clock at start, minutes after midnight
    bool refraction = true;           // apparent (true) or geometric elevation
    double north_azimuth_deg = 0.0;   // the scene phi of true north

    ViewSettings view;                // [view]: the camera (view_follow.h), run beside the controller

    bool operator==(const ControlSettings&) const = default;
};

// Checks ranges and consistency; false with one line naming the field on the first problem.
bool validate_control_settings(const ControlSettings& s, std::string* error);

// What the controller says each frame.
struct ControlOutput {
    Light light;                      // the displayed sun (type sun), azimuth in [-180, 180)
    double target_azimuth_deg = 0.0;  // where the sun is heading (after limits)
    double target_elevation_deg = 0.0;
    double view_yaw_deg = 0.0;        // camera yaw offset for the demo pan, [-180, 180)
    ControlMode mode = ControlMode::interactive;
    KnobAxis axis = KnobAxis::azimuth;
    double clock_min = 0.0;           // local clock (minutes after midnight) of time_of_day / demo
    bool light_changed = true;        // the displayed light differs from the last frame's
    bool mode_changed = false;        // interactive <-> demo happened this frame
    // This frame's events.
    int events = 0;                   // InputEvents consumed this frame (all types)
    int64_t oldest_event_t_ns = 0;    // timestamp of the oldest one (0 when none): for latency
    // Totals since start.
    int64_t detents = 0;              // signed sum of every rotate event
    int64_t presses = 0, long_presses = 0;
    int64_t device_lost = 0, device_connected = 0;
    bool device_present = true;       // false after `lost` until the next `connected`
    int64_t demo_entries = 0, takeovers = 0;
    // Demo: where the light will show next while nothing is lit now (the camera turns there).
    bool has_preview = false;
    Light preview_light;
};

// The limits the knob works within (what set_light_survey() chose, or the configured ones).
struct KnobRange {
    bool azimuth_wraps = true;        // turns round for ever
    double azimuth_lo_deg = -180.0;   // else the sun stays on the arc from lo going clockwise
    double azimuth_span_deg = 360.0;  //   over span degrees, and stops at its ends
    double elevation_lo_deg = -5.0, elevation_hi_deg = 85.0;
    bool from_scene = false;          // the azimuth range came from the scene's survey
};

class Controller {
public:
    // `initial` is the scene's light: where the sun starts in the azimuth/elevation axes.
    // `now_ns` is the frame clock's start (the same clock later passed to update()).
    Controller(const ControlSettings& settings, const Light& initial, int64_t now_ns);

    // One frame: consume `events` (in order), advance to `now_ns` (must not go backwards; a
    // backwards step is treated as zero time), and return the state to draw.
    const ControlOutput& update(std::span<const InputEvent> events, int64_t now_ns);

    // Enter demo now (as `--demo` does at start, or a debug key).
    void enter_demo(int64_t now_ns);

    // The scene's survey (light_survey.h; from survey_scene()): it gives the knob its default
    // range, lets time_of_day skip the hours without a patch, and resolves demo.sun. Call it
    // before the first update() (and again after a scene reload). An empty survey changes nothing.
    void set_light_survey(const LightSurvey& survey);

    const ControlOutput& output() const { return out_; }
    const ControlSettings& settings() const { return s_; }
    KnobRange knob_range() const;
    DemoSun demo_sun() const { return demo_sun_; } // real or showcase once resolved
    double shown_minutes() const { return shown_min_; } // of the date, the real sun's patch shows

private:
    struct Spring { double x = 0.0, v = 0.0; };

    void consume(const InputEvent& e, int64_t now_ns);
    void take_over(int64_t now_ns);
    void apply_detents(int n);
    void target_from_clock(double clock_min, double* az, double* el) const;
    double nearest_clock_min(double az, double el) const;
    void advance_demo(double dt);
    void advance_real_clock(double dt);
    void ease(double dt);
    double clamp_azimuth(double az) const;
    double clamp_elevation(double el) const;
    void refresh_scene_limits();
    bool clock_shown(double clock_min) const;
    void choose_demo_sun();
    void build_showcase_arc();
    void showcase_target(double phase, double* az, double* el) const;
    double nearest_showcase_phase(double az, double el) const;
    void update_preview();

    ControlSettings s_;
    ControlOutput out_;
    double day_start_unix_s_ = 0.0; // UTC instant of the booth's local midnight on the date

    // Interactive state: the sun the visitor has dialled in.
    KnobAxis axis_ = KnobAxis::azimuth;
    KnobAxis manual_axis_ = KnobAxis::azimuth; // azimuth or elevation, for returning from time
    double manual_az_ = 0.0, manual_el_ = 0.0;
    double clock_min_ = 0.0;

    // Demo state.
    ControlMode mode_ = ControlMode::interactive;
    double demo_clock_min_ = 0.0;
    double demo_elapsed_s_ = 0.0;     // since the demo was entered (for the blend in)
    double hold_az_ = 0.0, hold_el_ = 0.0; // the target the demo blends away from

    // Button: a click (press then release without a long press) toggles the axis.
    bool pressed_ = false, long_seen_ = false, press_woke_ = false;

    // The scene's survey and what came of it.
    enum class AzLimit { wrap, clamp, arc };
    LightSurvey survey_;
    AzLimit az_limit_ = AzLimit::wrap;
    double arc_lo_ = -180.0, arc_span_ = 360.0;  // AzLimit::arc
    double el_lo_ = -5.0, el_hi_ = 85.0;         // the elevation knob's limits in use
    std::vector<unsigned char> clock_shown_;     // per 2 min of the date: the real sun shows a patch
    double shown_min_ = 0.0;
    DemoSun demo_sun_ = DemoSun::real;
    std::vector<double> arc_az_;                 // showcase: sun azimuths along the arc
    double arc_el_ = 30.0;                       //   at this elevation
    bool arc_loop_ = false;                      //   all the way round (else there and back)
    double showcase_phase_ = 0.0;                // [0, 1) of one period (demo.day_length_s)

    Spring az_, el_;
    Spring yaw_;                      // view yaw and its speed (deg/s)
    double daylight_min_ = 720.0;     // minutes of the date with the sun up (demo clock rate)
    double target_az_ = 0.0, target_el_ = 0.0;
    int64_t last_ns_ = 0, last_activity_ns_ = 0;
    bool first_frame_ = true;
};

} // namespace pl
