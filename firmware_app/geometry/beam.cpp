// beam.cpp: the light's beam through each window as a set of planes, and the CPU oracle that
// tests every texel's room point against them. The oracle is the reference for every method.
#include <algorithm>
#include <cmath>
#include "geometry/beam_internal.h"
#include "geometry/highlight.h"
#include "scene/room_box.h"
#include "base/units.h"

namespace pl {

namespace {

// Below this the light counts as lying in the window's plane (no beam): for a sun the sine of
// its angle to the plane, for a point light its distance in metres relative to the room size.
constexpr double kGrazingSin = 1e-9;
constexpr double kPlaneDistance = 1e-9;

glm::dvec3 centroid(const std::vector<glm::dvec3>& c) {
    glm::dvec3 s(0.0);
    for (const glm::dvec3& p : c) s += p;
    return s / static_cast<double>(c.size());
}

} // namespace

bool light_reaches_window(const Scene& scene, const Light& light, const Window& w) {
    const glm::dvec3 n_out = face_outward_normal(w.face);
    if (light.type == LightType::sun) {
        const glm::dvec3 to_sun = sun_direction(light.azimuth_deg, light.elevation_deg);
        return std::isfinite(to_sun.x + to_sun.y + to_sun.z) && glm::dot(to_sun, n_out) > kGrazingSin;
    }
    const glm::dvec3& L = light.position;
    if (!std::isfinite(L.x + L.y + L.z)) return false;
    const double scale = std::max(1.0, glm::length(scene.room.max - scene.room.min));
    return glm::dot(L - w.corners[0], n_out) > kPlaneDistance * scale;
}

std::vector<Beam> light_beams(const Scene& scene, const Light& light) {
    std::vector<Beam> beams;
    const glm::dvec3 travel = -sun_direction(light.azimuth_deg, light.elevation_deg);
    for (size_t wi = 0; wi < scene.windows.size(); ++wi) {
        const Window& w = scene.windows[wi];
        if (w.corners.size() < 3 || !light_reaches_window(scene, light, w)) continue;
        Beam beam;
        beam.window = static_cast<int>(wi);
        beam.face = w.face;
        // Room side of the window's plane (points on the plane itself give 0).
        const glm::dvec3 n_in = -face_outward_normal(w.face);
        beam.planes.push_back({n_in, -glm::dot(n_in, w.corners[0])});
        const glm::dvec3 mid = centroid(w.corners);
        bool ok = true;
        for (size_t i = 0; i < w.corners.size(); ++i) {
            const glm::dvec3& a = w.corners[i];
            const glm::dvec3& b = w.corners[(i + 1) % w.corners.size()];
            // The plane holds the edge and the light's direction there. Its normal's length is at
            // least |edge| * sin(light to window plane), bounded away from 0 by light_reaches_window.
            glm::dvec3 m = light.type == LightType::sun ? glm::cross(b - a, travel)
                                                        : glm::cross(a - light.position, b - light.position);
            const double len = glm::length(m);
            if (!(len > 0.0) || !std::isfinite(len)) {
                ok = false;
                break;
            }
            m /= len;
            double d = -glm::dot(m, a);
            if (glm::dot(m, mid) + d < 0.0) {
                m = -m;
                d = -d;
            }
            beam.planes.push_back({m, d});
        }
        if (ok) beams.push_back(std::move(beam));
    }
    return beams;
}

bool beam_contains(const Beam& beam, const glm::dvec3& p, Face hit_face) {
    if (hit_face == beam.face) return false; // looking out through the window (or at its wall)
    for (const BeamPlane& pl : beam.planes)
        if (glm::dot(pl.n, p) + pl.d < 0.0) return false;
    return true;
}

std::vector<unsigned char> oracle_mask(const Scene& scene, const Light& light, int width, int height) {
    std::vector<unsigned char> mask;
    if (width <= 0 || height <= 0) return mask;
    mask.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
    const std::vector<Beam> beams = light_beams(scene, light);
    if (beams.empty()) return mask;
    // beam_contains() per texel, on the beams' planes laid end to end: the same tests in the same
    // order, without a call and a vector per beam (the oracle runs on every texel; under the
    // sanitizers those were half its time).
    struct Span { Face face; size_t first, end; };
    std::vector<BeamPlane> planes;
    std::vector<Span> spans;
    for (const Beam& b : beams) {
        spans.push_back({b.face, planes.size(), planes.size() + b.planes.size()});
        planes.insert(planes.end(), b.planes.begin(), b.planes.end());
    }
    const BeamPlane* const plane = planes.data();
    // The texel directions of projection.h, with the sines per column and the rows' heights
    // computed once (directions need not be unit for the box exit).
    const PanoramaFrame& frame = scene.panorama.frame;
    std::vector<double> col_s(static_cast<size_t>(width)), col_c(static_cast<size_t>(width));
    for (int i = 0; i < width; ++i) { // phi in the scene frame: image azimuth + yaw
        const double phi = ((i + 0.5) / width - 0.5) * 2.0 * kPi + frame.yaw_deg * kPi / 180.0;
        col_s[static_cast<size_t>(i)] = std::sin(phi);
        col_c[static_cast<size_t>(i)] = std::cos(phi);
    }
    for (int j = 0; j < height; ++j) {
        const double v = (j + 0.5) / height;
        double ce = 1.0, y;
        if (frame.projection == Projection::cylindrical) {
            y = frame.top + (frame.bottom - frame.top) * v;
        } else {
            const double el = (0.5 - v) * kPi;
            ce = std::cos(el);
            y = std::sin(el);
        }
        unsigned char* row = mask.data() + static_cast<size_t>(j) * static_cast<size_t>(width);
        for (int i = 0; i < width; ++i) {
            const glm::dvec3 dir(ce * col_s[static_cast<size_t>(i)], y, -ce * col_c[static_cast<size_t>(i)]);
            const BoxExit hit = ray_box_exit(scene.room, dir);
            if (!std::isfinite(hit.t)) continue;
            const glm::dvec3 p = dir * hit.t;
            for (const Span& b : spans) {
                if (hit.face == b.face) continue;
                size_t k = b.first;
                while (k < b.end && !(glm::dot(plane[k].n, p) + plane[k].d < 0.0)) ++k;
                if (k == b.end) {
                    row[i] = 255;
                    break;
                }
            }
        }
    }
    return mask;
}

} // namespace pl
