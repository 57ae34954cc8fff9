// overlay.cpp: the scene's model as lines over its photo (see overlay.h). In the panorama a room
// edge is a curve, so each edge is sampled densely and cut at the seam; in a pinhole view it is a
// straight segment clipped to the half-space in front of the eye.
#include "geometry/overlay.h"
#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include "scene/room_box.h"
#include "base/units.h"

namespace pl {
namespace {

using Segment3 = std::pair<glm::dvec3, glm::dvec3>;

// The box's twelve edges.
std::vector<Segment3> room_edges(const Room& r) {
    std::vector<Segment3> e;
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int sb = 0; sb < 2; ++sb)
            for (int sc = 0; sc < 2; ++sc) {
                glm::dvec3 p0, p1;
                p0[a] = r.min[a];
                p1[a] = r.max[a];
                p0[b] = p1[b] = sb ? r.max[b] : r.min[b];
                p0[c] = p1[c] = sc ? r.max[c] : r.min[c];
                e.push_back({p0, p1});
            }
    }
    return e;
}

std::vector<std::pair<OverlayKind, Segment3>> model_segments(const Scene& scene, bool room) {
    std::vector<std::pair<OverlayKind, Segment3>> out;
    if (!room) return out;
    for (const Segment3& s : room_edges(scene.room)) out.push_back({OverlayKind::room_edge, s});
    for (const Window& w : scene.windows)
        for (size_t k = 0; k < w.corners.size(); ++k)
            out.push_back({OverlayKind::window, {w.corners[k], w.corners[(k + 1) % w.corners.size()]}});
    return out;
}

glm::dvec2 pano_pixel(const PanoramaFrame& f, int width, int height, const glm::dvec3& p) {
    const glm::dvec2 uv = direction_to_uv(f, p);
    return {uv.x * width, std::clamp(uv.y * height, -1e6, 1e6)};
}

// A curve given by samples in panorama pixels, cut where it jumps across the seam; each cut end
// is carried on to the image's edge.
void add_wrapped(OverlayKind kind, const std::vector<glm::dvec2>& pts, double width, std::vector<OverlayLine>* out) {
    OverlayLine cur{kind, {}};
    for (size_t i = 0; i < pts.size(); ++i) {
        if (i > 0 && std::fabs(pts[i].x - pts[i - 1].x) > 0.5 * width) {
            const glm::dvec2 a = pts[i - 1];
            glm::dvec2 b = pts[i];
            const bool leaves_right = a.x > b.x; // a near W, b near 0
            b.x += leaves_right ? width : -width;
            const double edge = leaves_right ? width : 0.0;
            const double f = (edge - a.x) / (b.x - a.x);
            const double y = a.y + (b.y - a.y) * f;
            cur.points.push_back({edge, y});
            if (cur.points.size() > 1) out->push_back(cur);
            cur.points = {{width - edge, y}};
        }
        cur.points.push_back(pts[i]);
    }
    if (cur.points.size() > 1) out->push_back(cur);
}

glm::dvec3 camera_coords(const ViewBasis& v, const glm::dvec3& p) {
    const double a = glm::dot(p, v.forward);
    return {glm::dot(p, v.right) / glm::dot(v.right, v.right), glm::dot(p, v.up) / glm::dot(v.up, v.up), a};
}

glm::dvec2 view_pixel(const glm::dvec3& c, int width, int height) {
    return {(c.x / c.z + 1.0) * 0.5 * width, (1.0 - c.y / c.z) * 0.5 * height};
}

// Distance from point p to segment ab.
double segment_distance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + ab * t));
}

// Coverage (0..255) of every pixel whose centre is within `radius` + 0.5 of the segment, kept as
// the maximum over segments so that joints are not drawn twice.
void cover_segment(const glm::dvec2& a, const glm::dvec2& b, double radius, int width, int height,
                   std::vector<unsigned char>* cov) {
    const double pad = radius + 1.0;
    const int x0 = static_cast<int>(std::floor(std::max(0.0, std::min(a.x, b.x) - pad)));
    const int x1 = static_cast<int>(std::ceil(std::min(double(width), std::max(a.x, b.x) + pad)));
    const int y0 = static_cast<int>(std::floor(std::max(0.0, std::min(a.y, b.y) - pad)));
    const int y1 = static_cast<int>(std::ceil(std::min(double(height), std::max(a.y, b.y) + pad)));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const double d = segment_distance({x + 0.5, y + 0.5}, a, b);
            const double c = std::clamp(radius + 0.5 - d, 0.0, 1.0);
            unsigned char& o = (*cov)[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
            o = std::max(o, static_cast<unsigned char>(std::lround(c * 255.0)));
        }
}

void cover_lines(const std::vector<OverlayLine>& lines, const OverlayKind* kind, double radius, int width, int height,
                 std::vector<unsigned char>* cov) {
    std::fill(cov->begin(), cov->end(), 0);
    for (const OverlayLine& l : lines) {
        if (kind && l.kind != *kind) continue;
        for (size_t i = 1; i < l.points.size(); ++i) {
            // Long segments in short pieces, so each covers a small box of pixels.
            const glm::dvec2 a = l.points[i - 1], b = l.points[i];
            if (!std::isfinite(a.x + a.y + b.x + b.y)) continue;
            const int n = std::clamp(static_cast<int>(glm::length(b - a) / 32.0) + 1, 1, 4096);
            for (int k = 0; k < n; ++k)
                cover_segment(a + (b - a) * (double(k) / n), a + (b - a) * (double(k + 1) / n), radius, width, height,
                              cov);
        }
    }
}

void blend(const std::vector<unsigned char>& cov, glm::dvec3 colour, double opacity, std::vector<unsigned char>* rgba) {
    for (size_t i = 0; i < cov.size(); ++i) {
        if (!cov[i]) continue;
        const double a = opacity * cov[i] / 255.0;
        unsigned char* p = rgba->data() + i * 4;
        for (int c = 0; c < 3; ++c) p[c] = static_cast<unsigned char>(std::lround(p[c] * (1.0 - a) + colour[c] * a));
    }
}

} // namespace

glm::ivec3 overlay_colour(OverlayKind kind) {
    switch (kind) {
    case OverlayKind::room_edge: return {255, 0, 255};
    case OverlayKind::window: return {0, 255, 255};
    case OverlayKind::horizon: return {255, 230, 0};
    }
    return {255, 255, 255};
}

std::vector<OverlayLine> overlay_panorama_lines(const Scene& scene, int width, int height, bool room) {
    std::vector<OverlayLine> out;
    const PanoramaFrame& f = scene.panorama.frame;
    const double hv = f.projection == Projection::cylindrical ? f.top / (f.top - f.bottom) : 0.5;
    out.push_back({OverlayKind::horizon, {{0.0, hv * height}, {double(width), hv * height}}});
    for (const auto& [kind, seg] : model_segments(scene, room)) {
        // Enough samples that the chords are well under a pixel off the curve.
        const int n = std::clamp(width / 4, 64, 2048);
        std::vector<glm::dvec2> pts;
        for (int i = 0; i <= n; ++i)
            pts.push_back(pano_pixel(f, width, height, seg.first + (seg.second - seg.first) * (double(i) / n)));
        add_wrapped(kind, pts, width, &out);
    }
    return out;
}

std::vector<OverlayLine> overlay_view_lines(const Scene& scene, const ViewBasis& view, int width, int height,
                                            bool room) {
    constexpr double kNear = 1e-3;
    std::vector<OverlayLine> out;
    // The horizon: the plane y = 0 through the eye, a straight line in a level pinhole or not.
    OverlayLine hz{OverlayKind::horizon, {}};
    for (int i = 0; i <= 720; ++i) {
        const double phi = i * kPi / 360.0;
        const glm::dvec3 c = camera_coords(view, {std::sin(phi), 0.0, -std::cos(phi)});
        if (c.z > kNear) {
            hz.points.push_back(view_pixel(c, width, height));
        } else if (hz.points.size() > 1) {
            out.push_back(hz);
            hz.points.clear();
        } else {
            hz.points.clear();
        }
    }
    if (hz.points.size() > 1) out.push_back(hz);
    for (const auto& [kind, seg] : model_segments(scene, room)) {
        glm::dvec3 a = camera_coords(view, seg.first), b = camera_coords(view, seg.second);
        if (a.z <= kNear && b.z <= kNear) continue;
        if (a.z < kNear) a = a + (b - a) * ((kNear - a.z) / (b.z - a.z));
        if (b.z < kNear) b = b + (a - b) * ((kNear - b.z) / (a.z - b.z));
        out.push_back({kind, {view_pixel(a, width, height), view_pixel(b, width, height)}});
    }
    return out;
}

void draw_overlay(const std::vector<OverlayLine>& lines, int width, int height, double line_px,
                  std::vector<unsigned char>* rgba) {
    if (width <= 0 || height <= 0 || rgba->size() < size_t(width) * size_t(height) * 4) return;
    std::vector<unsigned char> cov(static_cast<size_t>(width) * static_cast<size_t>(height));
    const double r = 0.5 * line_px;
    cover_lines(lines, nullptr, r + 1.0, width, height, &cov);
    blend(cov, glm::dvec3(0.0), 0.5, rgba);
    for (OverlayKind k : {OverlayKind::horizon, OverlayKind::room_edge, OverlayKind::window}) {
        cover_lines(lines, &k, r, width, height, &cov);
        blend(cov, glm::dvec3(overlay_colour(k)), 1.0, rgba);
    }
}

} // namespace pl
