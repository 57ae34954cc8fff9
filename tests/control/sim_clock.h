// sim_clock.h: a fixed-rate frame clock for the controller tests (integer nanoseconds, so
// "exactly at the timeout" is exact).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>
#include "control/controller.h"
#include "control/solar.h"

namespace pl::test {

struct SimClock {
    int64_t hz = 60;
    int64_t frame = 0;
    int64_t ns() const { return frame * 1000000000 / hz; }
    double seconds() const { return static_cast<double>(ns()) * 1e-9; }
};

inline InputEvent turn(int n, int64_t t_ns) { return {InputEventType::rotate, n, t_ns}; }
inline InputEvent button(InputEventType type, int64_t t_ns) { return {type, 0, t_ns}; }

// Steps the controller one frame with `events` stamped at the frame's time.
inline const ControlOutput& step(Controller& c, SimClock& clk, std::vector<InputEvent> events = {}) {
    ++clk.frame;
    for (InputEvent& e : events) e.t_ns = clk.ns();
    return c.update(events, clk.ns());
}

// Angle between two displayed suns, degrees (what a viewer sees move).
inline double sun_angle_deg(const Light& a, const Light& b) {
    const double r = 3.14159265358979323846 / 180.0;
    auto dir = [r](const Light& l, double v[3]) {
        v[0] = std::cos(l.elevation_deg * r) * std::sin(l.azimuth_deg * r);
        v[1] = std::sin(l.elevation_deg * r);
        v[2] = -std::cos(l.elevation_deg * r) * std::cos(l.azimuth_deg * r);
    };
    double u[3], v[3];
    dir(a, u);
    dir(b, v);
    const double d = std::fmin(1.0, u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
    return std::acos(d) / r;
}

inline Light sun_at(double az, double el) {
    Light l;
    l.azimuth_deg = az;
    l.elevation_deg = el;
    return l;
}

} // namespace pl::test
