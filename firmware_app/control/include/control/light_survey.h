// light_survey.h: how well each sun direction shows its patch to a visitor, as a plain table
// (no geometry here: control/scene_light.cpp fills it from the scene). The knob's default
// range, the time axis's skipping and the demo's sun all read it (docs/control.md).
#pragma once
#include <vector>

namespace pl {

// A patch counts as "shown" when a camera aimed at it sees at least this fraction of its pixels
// lit (twice the 0.5% the booth is judged by, so that dark bricks and edge pixels still leave it
// visible).
inline constexpr double kShownFraction = 0.01;

struct LightSurvey {
    // Grid over scene azimuth [-180, 180) in az_step_deg and elevation from el_min_deg up in
    // el_step_deg; score[e * n_az + a] is the lit fraction of the view that looks at that sun's
    // patch (scene_light.h, best_view_fraction). Empty: no survey (everything counts as shown).
    double az_step_deg = 2.0;
    double el_min_deg = -5.0;
    double el_step_deg = 5.0;
    int n_az = 0, n_el = 0;
    std::vector<float> score;

    bool empty() const { return score.empty(); }
    // Bilinear in elevation, linear in azimuth (wrapping). 0 outside the elevation span or below
    // the horizon.
    double score_at(double az_deg, double el_deg) const;
    bool shown(double az_deg, double el_deg) const { return score_at(az_deg, el_deg) >= kShownFraction; }
    bool operator==(const LightSurvey&) const = default;
};

} // namespace pl
