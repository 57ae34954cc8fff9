// view_follow.h: the camera that keeps the sunlight on screen ([view] follow = "patch"), the old
// demo pan ("pan") or a still view ("fixed"). Plain data like the controller: the run loop hands
// it the patch groups of the displayed light (scene_light.h) each frame. See docs/control.md.
#pragma once
#include <optional>
#include <span>
#include <string>
#include "control/scene_light.h"

namespace pl {

enum class ViewFollow { patch, pan, fixed };
const char* view_follow_name(ViewFollow f); // "patch", "pan", "fixed"
bool parse_view_follow(const std::string& name, ViewFollow* out);

struct ViewSettings {
    ViewFollow follow = ViewFollow::patch;
    double ease_time_s = 1.5;        // the camera covers 95% of a step in this time
    double max_speed_deg_s = 45.0;   // cap on the camera's yaw and pitch speed (x2 toward light to come)
    double max_pitch_deg = 55.0;     // cap on |pitch| (the panorama's own limit also applies)
    double switch_ratio = 0.5;       // leave the followed window's patch when it weighs less than
                                     // this share of the heaviest one (hysteresis: no ping-pong)
    bool operator==(const ViewSettings&) const = default;
};

// Checks ranges; false with one line naming the field.
bool validate_view_settings(const ViewSettings& s, std::string* error);

struct ViewAim {
    double yaw_deg = 0.0, pitch_deg = 0.0;
};

// What the follower is told each frame.
struct ViewInput {
    double dt_s = 0.0;
    bool demo = false;
    std::span<const PatchGroup> groups;  // the displayed light's patches, heaviest first
    std::optional<ViewAim> preview;      // demo: where the light will show next (none: tour)
    double tour_deg_per_s = 3.0;         // demo.pan_deg_per_s
    double pan_yaw_deg = 0.0;            // follow = "pan": the controller's pan offset
};

class ViewFollower {
public:
    // `home` is the configured view (--yaw, --pitch): "fixed" stays there, "pan" pans from it, and
    // "patch" starts there and tours at its pitch.
    ViewFollower(const ViewSettings& settings, const ViewFrame& frame, ViewAim home);
    // One frame; returns the camera to draw (yaw in [-180, 180), pitch inside the frame).
    ViewAim update(const ViewInput& in);
    // A reload: new settings / frame, the camera stays where it is.
    void reconfigure(const ViewSettings& settings, const ViewFrame& frame, ViewAim home);

    ViewAim aim() const { return {yaw_.x, pitch_.x}; }
    int followed_window() const { return window_; }
    const ViewSettings& settings() const { return s_; }

private:
    struct Spring { double x = 0.0, v = 0.0; };
    std::optional<ViewAim> choose(const ViewInput& in);
    void ease_to(const ViewAim& goal, double dt, double speed_factor = 1.0);
    void tour(double speed, double dt);
    double clamp_pitch(double p) const;

    ViewSettings s_;
    ViewFrame frame_;
    ViewAim home_;
    Spring yaw_, pitch_;
    int window_ = -1;        // the window whose patch is followed (-1: none)
    bool first_ = true;
};

} // namespace pl
