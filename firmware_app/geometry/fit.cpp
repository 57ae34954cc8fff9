// fit.cpp: `panolight fit`'s solver. The camera is level and the room a box, so a floor corner's
// pixel gives its direction and, with the camera's height, its place on the floor. A scan over
// the box's yaw finds the start (each corner then sits in its own quadrant around the eye), and
// Levenberg-Marquardt on the pixel residuals refines yaw, walls and ceiling together. Windows come
// second, on the fitted walls: a 4-corner window as a rectangle with level edges (8 marks, 4
// unknowns), any other as each corner where its ray meets the wall.
#include "geometry/fit.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include "scene/room_box.h"

namespace pl {
namespace {

constexpr double kSamePlacePx = 1.0;      // two marks closer than this are one place
constexpr double kMinWallDistance = 0.1;  // metres: a lens closer to a wall is a degenerate fit

std::string num(double v, const char* f = "%.6g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
std::string px_str(const glm::dvec2& p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

bool fail(const FitInput& in, unsigned line, const std::string& key, const std::string& reason, std::string* error) {
    if (error) *error = in.path + ":" + std::to_string(line ? line : 1) + ": key '" + key + "': " + reason;
    return false;
}

// --- a small dense Levenberg-Marquardt (a handful of unknowns, numeric Jacobian) ---

using ResidualFn = std::function<void(const std::vector<double>&, std::vector<double>*)>;

double sum_sq(const std::vector<double>& r) {
    double s = 0.0;
    for (double v : r) s += v * v;
    return s;
}

// Solves A x = b in place (n x n, row-major) by Gaussian elimination with partial pivoting.
bool solve_linear(std::vector<double> a, std::vector<double> b, size_t n, std::vector<double>* x) {
    for (size_t c = 0; c < n; ++c) {
        size_t piv = c;
        for (size_t r = c + 1; r < n; ++r)
            if (std::fabs(a[r * n + c]) > std::fabs(a[piv * n + c])) piv = r;
        if (!(std::fabs(a[piv * n + c]) > 1e-300)) return false;
        for (size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
        std::swap(b[c], b[piv]);
        for (size_t r = c + 1; r < n; ++r) {
            const double f = a[r * n + c] / a[c * n + c];
            for (size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
            b[r] -= f * b[c];
        }
    }
    x->assign(n, 0.0);
    for (size_t c = n; c-- > 0;) {
        double s = b[c];
        for (size_t k = c + 1; k < n; ++k) s -= a[c * n + k] * (*x)[k];
        (*x)[c] = s / a[c * n + c];
    }
    return true;
}

void least_squares(const ResidualFn& f, std::vector<double>* p) {
    const size_t n = p->size();
    std::vector<double> r, rp, rm, trial_r, delta;
    f(*p, &r);
    double cost = sum_sq(r), lambda = 1e-3;
    for (int iter = 0; iter < 100; ++iter) {
        const size_t m = r.size();
        std::vector<double> jac(m * n);
        for (size_t j = 0; j < n; ++j) { // central differences
            std::vector<double> q = *p;
            const double h = 1e-6 * std::max(1.0, std::fabs(q[j]));
            q[j] = (*p)[j] + h;
            f(q, &rp);
            q[j] = (*p)[j] - h;
            f(q, &rm);
            for (size_t i = 0; i < m; ++i) jac[i * n + j] = (rp[i] - rm[i]) / (2.0 * h);
        }
        std::vector<double> jtj(n * n, 0.0), jtr(n, 0.0);
        for (size_t i = 0; i < m; ++i)
            for (size_t a = 0; a < n; ++a) {
                jtr[a] -= jac[i * n + a] * r[i];
                for (size_t b = 0; b < n; ++b) jtj[a * n + b] += jac[i * n + a] * jac[i * n + b];
            }
        bool improved = false;
        for (int tries = 0; tries < 12 && !improved; ++tries) {
            std::vector<double> damped = jtj;
            for (size_t a = 0; a < n; ++a) damped[a * n + a] += lambda * jtj[a * n + a] + 1e-12;
            if (!solve_linear(damped, jtr, n, &delta)) {
                lambda *= 10.0;
                continue;
            }
            std::vector<double> q = *p;
            for (size_t a = 0; a < n; ++a) q[a] += delta[a];
            f(q, &trial_r);
            const double c = sum_sq(trial_r);
            if (c < cost) {
                const bool tiny = cost - c <= 1e-14 * cost;
                *p = q;
                r = trial_r;
                cost = c;
                lambda = std::max(lambda * 0.3, 1e-9);
                improved = true;
                if (tiny) return;
            } else {
                lambda *= 10.0;
            }
        }
        if (!improved) return;
    }
}

// --- the model ---

// The image-frame direction of a marked pixel.
glm::dvec3 pixel_direction(const FitInput& in, const glm::dvec2& px) {
    PanoramaFrame f = in.frame;
    f.yaw_deg = 0.0;
    return uv_to_direction(f, {px.x / in.width, px.y / in.height});
}

glm::dvec2 residual_of(const FitInput& in, const glm::dvec2& marked, const glm::dvec2& fitted) {
    glm::dvec2 d = fitted - marked;
    d.x -= in.width * std::round(d.x / in.width); // the short way round the seam
    return d;
}

struct BoxModel {
    double yaw_deg = 0.0;
    Room room;
    // Which box corner (x side, z side: 0 = min, 1 = max) each floor / ceiling mark is.
    std::vector<glm::ivec2> floor_corner, ceiling_corner;
};

glm::dvec3 box_corner(const Room& room, glm::ivec2 side, double y) {
    return {side.x ? room.max.x : room.min.x, y, side.y ? room.max.z : room.min.z};
}

PanoramaFrame fitted_frame(const FitInput& in, double yaw_deg) {
    PanoramaFrame f = in.frame;
    f.yaw_deg = yaw_deg;
    return f;
}

// Parameters: yaw (degrees), then the logarithms of -min.x, max.x, -min.z, max.z (the eye stays
// inside), then of the ceiling's height above the eye when its corners were marked.
BoxModel unpack(const BoxModel& base, const std::vector<double>& p, bool ceiling_free) {
    BoxModel m = base;
    m.yaw_deg = p[0];
    m.room.min.x = -std::exp(p[1]);
    m.room.max.x = std::exp(p[2]);
    m.room.min.z = -std::exp(p[3]);
    m.room.max.z = std::exp(p[4]);
    if (ceiling_free) m.room.max.y = std::exp(p[5]);
    return m;
}

void box_residuals(const FitInput& in, const BoxModel& m, std::vector<double>* r) {
    r->clear();
    const PanoramaFrame f = fitted_frame(in, m.yaw_deg);
    auto add = [&](const FitPoint& pt, const glm::dvec3& p) {
        const glm::dvec2 d = residual_of(in, pt.px, scene_point_to_pixel(f, in.width, in.height, p));
        r->push_back(d.x);
        r->push_back(d.y);
    };
    for (size_t k = 0; k < in.floor.size(); ++k) add(in.floor[k], box_corner(m.room, m.floor_corner[k], m.room.min.y));
    for (size_t k = 0; k < in.ceiling.size(); ++k)
        add(in.ceiling[k], box_corner(m.room, m.ceiling_corner[k], m.room.max.y));
}

// The quadrant (x side, z side) of a scene-frame direction or point.
glm::ivec2 quadrant(const glm::dvec3& p) { return {p.x > 0.0 ? 1 : 0, p.z > 0.0 ? 1 : 0}; }

// The box for one yaw from the floor marks alone: each mark's floor point, turned into the scene
// frame, must fall in its own quadrant; each wall is the mean of its corners. False if two share.
bool box_at_yaw(const std::vector<glm::dvec3>& floor_pts, double yaw_deg, BoxModel* m) {
    m->yaw_deg = yaw_deg;
    m->floor_corner.clear();
    glm::dvec2 sum[2] = {glm::dvec2(0.0), glm::dvec2(0.0)}; // [side] -> (x sum, z sum)
    glm::ivec2 cnt[2] = {glm::ivec2(0), glm::ivec2(0)};
    int used = 0;
    for (const glm::dvec3& q : floor_pts) {
        const glm::dvec3 p = rotate_azimuth(q, yaw_deg);
        const glm::ivec2 s = quadrant(p);
        const int bit = 1 << (s.x * 2 + s.y);
        if (used & bit) return false;
        used |= bit;
        m->floor_corner.push_back(s);
        sum[s.x].x += p.x;
        cnt[s.x].x += 1;
        sum[s.y].y += p.z;
        cnt[s.y].y += 1;
    }
    if (!cnt[0].x || !cnt[1].x || !cnt[0].y || !cnt[1].y) return false;
    m->room.min.x = sum[0].x / cnt[0].x;
    m->room.max.x = sum[1].x / cnt[1].x;
    m->room.min.z = sum[0].y / cnt[0].y;
    m->room.max.z = sum[1].y / cnt[1].y;
    return m->room.min.x < 0 && m->room.max.x > 0 && m->room.min.z < 0 && m->room.max.z > 0;
}

bool check_marks(const FitInput& in, std::string* error) {
    auto inside = [&](const FitPoint& p) {
        if (p.px.x >= 0.0 && p.px.x <= in.width && p.px.y >= 0.0 && p.px.y <= in.height) return true;
        return fail(in, p.line, p.key,
                    px_str(p.px) + " is outside the image (" + std::to_string(in.width) + " x " +
                        std::to_string(in.height) + " pixels: x in [0, " + std::to_string(in.width) +
                        "], y in [0, " + std::to_string(in.height) + "])",
                    error);
    };
    auto distinct = [&](const std::vector<FitPoint>& pts) {
        for (size_t i = 0; i < pts.size(); ++i)
            for (size_t j = 0; j < i; ++j)
                if (glm::length(residual_of(in, pts[i].px, pts[j].px)) < kSamePlacePx)
                    return fail(in, pts[i].line, pts[i].key,
                                "two corners at one place: " + px_str(pts[i].px) + " is where " + pts[j].key +
                                    " " + px_str(pts[j].px) + " is",
                                error);
        return true;
    };
    for (const std::vector<FitPoint>* list : {&in.floor, &in.ceiling})
        for (const FitPoint& p : *list)
            if (!inside(p)) return false;
    for (const FitWindowMarks& w : in.windows)
        for (const FitPoint& p : w.corners)
            if (!inside(p)) return false;
    if (!distinct(in.floor) || !distinct(in.ceiling)) return false;
    for (const FitWindowMarks& w : in.windows)
        if (!distinct(w.corners)) return false;
    for (const FitPoint& p : in.floor)
        if (!(pixel_direction(in, p.px).y < -1e-9))
            return fail(in, p.line, p.key, px_str(p.px) + " is not below the horizon: a floor corner is below the camera",
                        error);
    for (const FitPoint& p : in.ceiling)
        if (!(pixel_direction(in, p.px).y > 1e-9))
            return fail(in, p.line, p.key,
                        px_str(p.px) + " is not above the horizon: a ceiling corner is above the camera", error);
    return true;
}

// Scan the yaw over one quarter turn (the box looks the same every 90 degrees), keep the best.
bool start_box(const FitInput& in, BoxModel* best, std::string* error) {
    std::vector<glm::dvec3> floor_pts;
    for (const FitPoint& p : in.floor) {
        const glm::dvec3 d = pixel_direction(in, p.px);
        floor_pts.push_back(d * (in.camera_height / -d.y));
    }
    double best_cost = INFINITY;
    std::vector<double> r;
    FitInput floor_only = in;
    floor_only.ceiling.clear();
    for (int step = 0; step < 360; ++step) {
        BoxModel m;
        m.room.min.y = -in.camera_height;
        m.room.max.y = 1.0;
        if (!box_at_yaw(floor_pts, -45.0 + 0.25 * step, &m)) continue;
        box_residuals(floor_only, m, &r);
        const double c = sum_sq(r);
        if (c < best_cost) {
            best_cost = c;
            *best = m;
        }
    }
    if (!std::isfinite(best_cost))
        return fail(in, in.floor.front().line, "fit.floor_corners",
                    "no box around the camera has its corners there (do two marks name one room corner, or is "
                    "the camera outside the room?)",
                    error);
    return true;
}

bool place_ceiling(const FitInput& in, BoxModel* m, std::string* error) {
    m->room.min.y = -in.camera_height;
    if (in.ceiling_height) {
        m->room.max.y = *in.ceiling_height - in.camera_height;
        return true;
    }
    double sum = 0.0;
    int used = 0;
    m->ceiling_corner.clear();
    for (const FitPoint& p : in.ceiling) {
        const glm::dvec3 d = rotate_azimuth(pixel_direction(in, p.px), m->yaw_deg);
        const glm::ivec2 s = quadrant(d);
        const int bit = 1 << (s.x * 2 + s.y);
        if (used & bit)
            return fail(in, p.line, p.key, "marks the same room corner as another ceiling corner", error);
        used |= bit;
        m->ceiling_corner.push_back(s);
        const glm::dvec3 c = box_corner(m->room, s, 0.0);
        sum += std::hypot(c.x, c.z) * d.y / std::hypot(d.x, d.z);
    }
    m->room.max.y = sum / static_cast<double>(in.ceiling.size());
    return true;
}

// The same room named from a frame turned by a quarter: yaw + 90 * dir. The refinement may leave
// the scan's [-45, 45); this keeps the wall nearest the centre column the front wall.
void turn_quarter(BoxModel* m, int dir) {
    const Room r = m->room;
    auto relabel = [&](glm::ivec2 s) { return dir > 0 ? glm::ivec2(1 - s.y, s.x) : glm::ivec2(s.y, 1 - s.x); };
    if (dir > 0) { // x' = -z, z' = x
        m->room.min.x = -r.max.z;
        m->room.max.x = -r.min.z;
        m->room.min.z = r.min.x;
        m->room.max.z = r.max.x;
    } else { // x' = z, z' = -x
        m->room.min.x = r.min.z;
        m->room.max.x = r.max.z;
        m->room.min.z = -r.max.x;
        m->room.max.z = -r.min.x;
    }
    for (glm::ivec2& s : m->floor_corner) s = relabel(s);
    for (glm::ivec2& s : m->ceiling_corner) s = relabel(s);
    m->yaw_deg += 90.0 * dir;
}

bool fit_box(const FitInput& in, BoxModel* out, std::string* error) {
    BoxModel m;
    if (!start_box(in, &m, error) || !place_ceiling(in, &m, error)) return false;
    const bool ceiling_free = !in.ceiling.empty();
    std::vector<double> p = {m.yaw_deg, std::log(-m.room.min.x), std::log(m.room.max.x), std::log(-m.room.min.z),
                             std::log(m.room.max.z)};
    if (ceiling_free) p.push_back(std::log(m.room.max.y));
    least_squares([&](const std::vector<double>& q, std::vector<double>* r) {
        box_residuals(in, unpack(m, q, ceiling_free), r);
    }, &p);
    *out = unpack(m, p, ceiling_free);
    while (out->yaw_deg > 45.0) turn_quarter(out, -1);
    while (out->yaw_deg <= -45.0) turn_quarter(out, +1);
    return true;
}

// --- windows ---

bool is_wall(Face f) { return face_axis(f) != 1; }

// A window's corners where their rays meet the fitted room; all on one wall.
bool window_on_wall(const FitInput& in, const BoxModel& m, const FitWindowMarks& w, Face* face,
                    std::vector<glm::dvec3>* pts, std::string* error) {
    pts->clear();
    for (size_t k = 0; k < w.corners.size(); ++k) {
        const glm::dvec3 d = rotate_azimuth(pixel_direction(in, w.corners[k].px), m.yaw_deg);
        const BoxExit e = ray_box_exit(m.room, d);
        if (!is_wall(e.face))
            return fail(in, w.corners[k].line, w.corners[k].key,
                        std::string("falls on no wall: its ray meets the ") +
                            (e.face == Face::y_min ? "floor" : "ceiling") +
                            " of the fitted room (a window must lie on a wall)",
                        error);
        if (k > 0 && e.face != *face)
            return fail(in, w.line, w.key,
                        std::string("falls on no wall: corner 0 is on wall ") + face_name(*face) + ", corner " +
                            std::to_string(k) + " on wall " + face_name(e.face) +
                            " (a window must lie on one wall)",
                        error);
        *face = e.face;
        pts->push_back(d * e.t);
    }
    return true;
}

// Four corners with one at each (low/high horizontal, low/high vertical) role: a level rectangle.
bool rectangle_roles(const std::vector<glm::dvec3>& pts, int h, std::vector<glm::ivec2>* roles) {
    if (pts.size() != 4) return false;
    glm::dvec2 mean(0.0);
    for (const glm::dvec3& p : pts) mean += glm::dvec2(p[h], p.y) * 0.25;
    int used = 0;
    roles->clear();
    for (const glm::dvec3& p : pts) {
        const glm::ivec2 s(p[h] > mean.x ? 1 : 0, p.y > mean.y ? 1 : 0);
        const int bit = 1 << (s.x * 2 + s.y);
        if (used & bit) return false;
        used |= bit;
        roles->push_back(s);
    }
    return true;
}

bool fit_window(const FitInput& in, const BoxModel& m, const FitWindowMarks& w, Window* out, std::string* error) {
    Face face = Face::z_min;
    std::vector<glm::dvec3> pts;
    if (!window_on_wall(in, m, w, &face, &pts, error)) return false;
    const int ax = face_axis(face), h = ax == 0 ? 2 : 0;
    const double wall = face_value(m.room, face);
    std::vector<glm::ivec2> roles;
    if (rectangle_roles(pts, h, &roles)) {
        std::vector<double> p(4, 0.0); // h low, h high, y low, y high
        for (size_t k = 0; k < 4; ++k) {
            p[static_cast<size_t>(roles[k].x)] += 0.5 * pts[k][h];
            p[2 + static_cast<size_t>(roles[k].y)] += 0.5 * pts[k].y;
        }
        const PanoramaFrame f = fitted_frame(in, m.yaw_deg);
        auto corner = [&](const std::vector<double>& q, size_t k) {
            glm::dvec3 c(0.0);
            c[ax] = wall;
            c[h] = q[static_cast<size_t>(roles[k].x)];
            c.y = q[2 + static_cast<size_t>(roles[k].y)];
            return c;
        };
        least_squares([&](const std::vector<double>& q, std::vector<double>* r) {
            r->clear();
            for (size_t k = 0; k < 4; ++k) {
                const glm::dvec2 d = residual_of(in, w.corners[k].px, scene_point_to_pixel(f, in.width, in.height, corner(q, k)));
                r->push_back(d.x);
                r->push_back(d.y);
            }
        }, &p);
        for (size_t k = 0; k < 4; ++k) pts[k] = corner(p, k);
    }
    out->corners.clear();
    for (glm::dvec3 c : pts) { // exactly on the wall and inside it (the loader's rule)
        c[ax] = wall;
        for (int a : {h, 1}) c[a] = std::clamp(c[a], m.room.min[a], m.room.max[a]);
        out->corners.push_back(c);
    }
    out->face = face;
    return true;
}

void collect_residuals(const FitInput& in, const BoxModel& m, FitResult* res) {
    res->residuals.clear();
    const PanoramaFrame f = fitted_frame(in, m.yaw_deg);
    auto add = [&](const FitPoint& pt, const glm::dvec3& p) {
        FitResidual r;
        r.key = pt.key;
        r.marked = pt.px;
        r.fitted = scene_point_to_pixel(f, in.width, in.height, p);
        r.px = glm::length(residual_of(in, pt.px, r.fitted));
        res->residuals.push_back(r);
    };
    for (size_t k = 0; k < in.floor.size(); ++k) add(in.floor[k], box_corner(m.room, m.floor_corner[k], m.room.min.y));
    for (size_t k = 0; k < in.ceiling.size(); ++k)
        add(in.ceiling[k], box_corner(m.room, m.ceiling_corner[k], m.room.max.y));
    for (size_t w = 0; w < res->scene.windows.size(); ++w)
        for (size_t k = 0; k < in.windows[w].corners.size(); ++k)
            add(in.windows[w].corners[k], res->scene.windows[w].corners[k]);
    double sq = 0.0;
    res->worst = -1;
    for (size_t i = 0; i < res->residuals.size(); ++i) {
        sq += res->residuals[i].px * res->residuals[i].px;
        if (res->worst < 0 || res->residuals[i].px > res->residuals[static_cast<size_t>(res->worst)].px)
            res->worst = static_cast<int>(i);
    }
    res->rms_px = res->residuals.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(res->residuals.size()));
}

unsigned line_of_key(const FitInput& in, const std::string& key) {
    for (const std::vector<FitPoint>* list : {&in.floor, &in.ceiling})
        for (const FitPoint& p : *list)
            if (p.key == key) return p.line;
    for (const FitWindowMarks& w : in.windows)
        for (const FitPoint& p : w.corners)
            if (p.key == key) return p.line;
    return 1;
}

bool check_bound(const FitInput& in, const FitOptions& options, const FitResult& result, std::string* error) {
    if (result.worst < 0) return true;
    const FitResidual& w = result.residuals[static_cast<size_t>(result.worst)];
    if (w.px <= options.max_residual_px) return true;
    return fail(in, line_of_key(in, w.key), w.key,
                "no room fits the points: this one is " + num(w.px, "%.2f") + " px from the fitted room " +
                    px_str(w.fitted) + " (bound --max-residual-px " + num(options.max_residual_px) + ")",
                error);
}

// The scene as written must load: the loader's window rules (convex, no three corners in a line)
// also hold for marks that are not a rectangle. A rejection names the points file's window.
bool check_scene_loads(const FitInput& in, const FitResult& result, std::string* error) {
    Scene check;
    std::string why;
    if (parse_scene(fit_scene_toml(result, "image.jpg", ""), "fitted.toml", &check, &why, false)) return true;
    const size_t at = why.find("key 'window[");
    if (at != std::string::npos) {
        const size_t w = std::strtoul(why.c_str() + at + 12, nullptr, 10);
        const size_t colon = why.find("': ", at);
        if (w < in.windows.size() && colon != std::string::npos)
            return fail(in, in.windows[w].line, in.windows[w].key,
                        "the fitted window is no scene window: " + why.substr(colon + 3) +
                            " (are the corners in order around the opening?)",
                        error);
    }
    return fail(in, 1, "fit", "the fitted scene does not load: " + why, error);
}

} // namespace

glm::dvec2 scene_point_to_pixel(const PanoramaFrame& frame, int width, int height, const glm::dvec3& p) {
    const glm::dvec2 uv = direction_to_uv(frame, p);
    return {uv.x * width, uv.y * height};
}

bool fit_room(const FitInput& in, const FitOptions& options, FitResult* result, std::string* error) {
    *result = FitResult{};
    if (in.width <= 0 || in.height <= 0) return fail(in, in.image_line, "fit.image", "the image has no pixels", error);
    if (!check_marks(in, error)) return false;
    BoxModel m;
    if (!fit_box(in, &m, error)) return false;
    Scene& s = result->scene;
    s.panorama.image = in.image;
    s.panorama.frame = fitted_frame(in, m.yaw_deg);
    s.room = m.room;
    // The box first: its own marks within the bound, its walls clear of the eye.
    collect_residuals(in, m, result);
    if (!check_bound(in, options, *result, error)) return false;
    for (Face f : all_faces) {
        if (std::fabs(face_value(m.room, f)) >= kMinWallDistance) continue;
        return fail(in, in.floor.front().line, "fit.floor_corners",
                    std::string("no room fits the points: the fitted wall ") + face_name(f) + " is " +
                        num(std::fabs(face_value(m.room, f)), "%.3f") +
                        " m from the camera (do two marks name one room corner?)",
                    error);
    }
    for (const FitWindowMarks& w : in.windows) {
        Window win;
        if (!fit_window(in, m, w, &win, error)) {
            collect_residuals(in, m, result);
            return false;
        }
        s.windows.push_back(std::move(win));
    }
    collect_residuals(in, m, result);
    if (!check_bound(in, options, *result, error)) return false;
    return check_scene_loads(in, *result, error);
}

std::string fit_scene_toml(const FitResult& r, const std::string& image, const std::string& comment) {
    const Scene& s = r.scene;
    auto m = [](double v) { return num(v, "%.6f"); };
    auto vec = [&](const glm::dvec3& v) { return "[" + m(v.x) + ", " + m(v.y) + ", " + m(v.z) + "]"; };
    std::string t = comment.empty() ? "" : "# " + comment + "\n";
    t += "\n[panorama]\nimage = \"" + image + "\"\n";
    if (s.panorama.frame.projection == Projection::cylindrical)
        t += "projection = \"cylindrical\"\ntop = " + num(s.panorama.frame.top, "%.17g") +
             "\nbottom = " + num(s.panorama.frame.bottom, "%.17g") + "\n";
    else
        t += "projection = \"equirectangular\"\n";
    t += "yaw_deg = " + num(s.panorama.frame.yaw_deg, "%.6f") +
         "          # the scene-frame azimuth of the image's centre column\n";
    t += "\n[room]                  # the walls' inner faces; the eye is at the origin\nmin = " + vec(s.room.min) +
         "\nmax = " + vec(s.room.max) + "\n";
    for (const Window& w : s.windows) {
        t += "\n[[window]]              # on wall " + std::string(face_name(w.face)) + "\ncorners = [";
        for (size_t k = 0; k < w.corners.size(); ++k) t += (k ? ", " : "") + vec(w.corners[k]);
        t += "]\n";
    }
    t += "\n# [light] is left to you (default: a sun at azimuth 180, elevation 10, in the scene frame)\n";
    return t;
}

} // namespace pl
