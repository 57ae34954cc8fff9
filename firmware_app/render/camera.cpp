// camera.cpp: camera rays and the view clamp (see camera.h).
#include "render/camera.h"
#include "base/units.h"
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pl {
namespace {

// Highest and lowest t = y / sqrt(x^2 + z^2) over the view's border (t has no interior extremum
// over the image rectangle for views that do not contain a pole).
void t_range(const Camera& c, double aspect, double* t_min, double* t_max) {
    const CameraRays r = camera_rays(c, aspect);
    *t_min = 1e300;
    *t_max = -1e300;
    constexpr int n = 48;
    for (int i = 0; i <= n; ++i) {
        const double s = -1.0 + 2.0 * i / n;
        const glm::dvec3 pts[4] = {r.forward + s * r.right + r.up, r.forward + s * r.right - r.up,
                                   r.forward + r.right + s * r.up, r.forward - r.right + s * r.up};
        for (const glm::dvec3& p : pts) {
            const double rho = std::sqrt(p.x * p.x + p.z * p.z);
            const double t = rho > 1e-12 ? p.y / rho : (p.y > 0 ? 1e300 : -1e300);
            *t_min = std::min(*t_min, t);
            *t_max = std::max(*t_max, t);
        }
    }
}

bool fits(const PanoramaFrame& f, const Camera& c, double aspect) {
    if (std::abs(c.pitch_deg) + c.vfov_deg * 0.5 >= 89.9) return false;
    double lo = 0, hi = 0;
    t_range(c, aspect, &lo, &hi);
    return hi <= f.top && lo >= f.bottom;
}

// Pitch limits for fov `vfov`: [lo, hi], empty when lo > hi.
void pitch_limits(const PanoramaFrame& f, double vfov, double aspect, double* lo, double* hi) {
    Camera c{0.0, 0.0, vfov};
    // fits() is monotone in pitch on either side of the best pitch; bisect both edges.
    double best = std::atan(0.5 * (f.top + f.bottom)) / kDegToRad;
    c.pitch_deg = best;
    if (!fits(f, c, aspect)) {
        *lo = 1;
        *hi = 0;
        return;
    }
    double a = best, b = 90.0;
    for (int i = 0; i < 50; ++i) {
        c.pitch_deg = 0.5 * (a + b);
        (fits(f, c, aspect) ? a : b) = c.pitch_deg;
    }
    *hi = a;
    a = -90.0;
    b = best;
    for (int i = 0; i < 50; ++i) {
        c.pitch_deg = 0.5 * (a + b);
        (fits(f, c, aspect) ? b : a) = c.pitch_deg;
    }
    *lo = b;
}
} // namespace

CameraRays camera_rays(const Camera& c, double aspect) {
    const double yaw = c.yaw_deg * kDegToRad, pitch = c.pitch_deg * kDegToRad;
    const glm::dvec3 forward(std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
    const glm::dvec3 right(std::cos(yaw), 0.0, std::sin(yaw));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tv = std::tan(0.5 * c.vfov_deg * kDegToRad);
    return {forward, right * (tv * aspect), up * tv};
}

glm::dvec3 pixel_ray(const CameraRays& r, int px, int py, int width, int height) {
    const double x = (px + 0.5) / width * 2.0 - 1.0;
    const double y = 1.0 - (py + 0.5) / height * 2.0;
    return r.forward + x * r.right + y * r.up;
}

Camera clamp_camera(const PanoramaFrame& frame, const Camera& camera, double aspect) {
    Camera c = camera;
    if (!std::isfinite(c.yaw_deg)) c.yaw_deg = 0;
    if (!std::isfinite(c.pitch_deg)) c.pitch_deg = 0;
    if (!std::isfinite(c.vfov_deg)) c.vfov_deg = 60;
    c.yaw_deg = std::remainder(c.yaw_deg, 360.0);
    c.vfov_deg = std::clamp(c.vfov_deg, 1.0, 150.0);
    if (frame.projection == Projection::equirectangular) {
        c.pitch_deg = std::clamp(c.pitch_deg, -90.0, 90.0);
        return c;
    }
    double lo = 0, hi = 0;
    pitch_limits(frame, c.vfov_deg, aspect, &lo, &hi);
    if (lo > hi) { // the fov itself is too tall: the largest that fits
        double a = 0.01, b = c.vfov_deg;
        for (int i = 0; i < 40; ++i) {
            const double m = 0.5 * (a + b);
            pitch_limits(frame, m, aspect, &lo, &hi);
            (lo <= hi ? a : b) = m;
        }
        c.vfov_deg = a;
        pitch_limits(frame, c.vfov_deg, aspect, &lo, &hi);
    }
    c.pitch_deg = std::clamp(c.pitch_deg, lo, hi);
    return c;
}

std::string describe_view_clamp(const Camera& asked, const Camera& used) {
    std::string out;
    char buf[96];
    if (used.pitch_deg != asked.pitch_deg) {
        std::snprintf(buf, sizeof buf, "pitch %g -> %.2f", asked.pitch_deg, used.pitch_deg);
        out = buf;
    }
    if (used.vfov_deg != asked.vfov_deg) {
        std::snprintf(buf, sizeof buf, "%sfov %g -> %.2f", out.empty() ? "" : ", ", asked.vfov_deg, used.vfov_deg);
        out += buf;
    }
    return out;
}

} // namespace pl
