// highlight.cpp: compute_highlight, the one entry point that runs a method (paper, quads,
// exact) for a light, plus the Method names used on command lines.
#include "geometry/highlight.h"
#include <algorithm>
#include <cmath>
#include "geometry/clip.h"
#include "geometry/paper.h"
#include "scene/room_box.h"
#include "geometry/tessellate.h"

namespace pl {

const char* method_name(Method m) {
    switch (m) {
    case Method::paper: return "paper";
    case Method::quads: return "quads";
    case Method::exact: return "exact";
    }
    return "?";
}

bool parse_method(const std::string& s, Method* out) {
    for (Method m : {Method::paper, Method::quads, Method::exact}) {
        if (s == method_name(m)) {
            *out = m;
            return true;
        }
    }
    return false;
}

namespace {

QuadVertex lerp_vertex(const QuadVertex& a, const QuadVertex& b, double f) {
    return {a.px + (b.px - a.px) * f, a.window_uv + (b.window_uv - a.window_uv) * f,
            a.irradiance + (b.irradiance - a.irradiance) * f};
}

// The tessellator works in the scene frame with its seam at scene azimuth 180 (its slices must
// not cross the seam). A panorama turned by yaw has its seam elsewhere: every column moves by
// -yaw/360 * W, and a quad that then crosses the image's edge is cut there. Quads have vertical
// sides (v0, v3 on one column, v1, v2 on the other), so the cut is exact.
void turn_quads(double yaw_deg, int width, std::vector<PanoQuad>* quads) {
    const double W = width;
    const double shift = -yaw_deg / 360.0 * W;
    std::vector<PanoQuad> out;
    out.reserve(quads->size());
    for (PanoQuad q : *quads) {
        double lo = INFINITY;
        for (QuadVertex& v : q.v) {
            v.px.x += shift;
            lo = std::min(lo, v.px.x);
        }
        const double k = std::floor(lo / W); // bring the quad's left side into [0, W)
        double hi = -INFINITY;
        for (QuadVertex& v : q.v) {
            v.px.x -= k * W;
            hi = std::max(hi, v.px.x);
        }
        if (hi <= W || q.v[0].px.x == q.v[1].px.x) {
            out.push_back(q);
            continue;
        }
        const bool left_first = q.v[0].px.x < q.v[1].px.x; // v0 is on the left column
        const double f = (W - q.v[0].px.x) / (q.v[1].px.x - q.v[0].px.x);
        const QuadVertex a = lerp_vertex(q.v[0], q.v[1], f), b = lerp_vertex(q.v[3], q.v[2], f);
        PanoQuad first{{q.v[0], a, b, q.v[3]}}, second{{a, q.v[1], q.v[2], b}};
        PanoQuad& beyond = left_first ? second : first; // the part right of x = W wraps to the left edge
        for (QuadVertex& v : beyond.v) v.px.x = std::max(0.0, v.px.x - W);
        PanoQuad& inside = left_first ? first : second;
        for (QuadVertex& v : inside.v) v.px.x = std::min(W, v.px.x);
        out.push_back(first);
        out.push_back(second);
    }
    *quads = std::move(out);
}

} // namespace

int Highlight::quad_count() const {
    size_t n = 0;
    for (const HighlightPiece& p : pieces) n += p.quads.size();
    return static_cast<int>(n);
}

Highlight compute_highlight(const Scene& scene, const Light& light, Method method, int width, int height,
                            const TessOptions& tess) {
    if (method == Method::paper) return paper_highlight(scene, light, width, height);
    Highlight h;
    const std::vector<Beam> beams = light_beams(scene, light);
    for (const Beam& beam : beams) {
        const size_t first = h.pieces.size();
        for (Face f : all_faces) {
            std::vector<glm::dvec3> poly = lit_polygon(scene.room, f, beam);
            if (poly.empty()) continue;
            HighlightPiece piece;
            piece.face = f;
            piece.window = beam.window;
            piece.polygon = std::move(poly);
            h.pieces.push_back(std::move(piece));
        }
        if (method == Method::quads) // a beam's pieces together, so they meet without cracks
            tessellate_pieces(scene, light, width, height, tess,
                              std::span<HighlightPiece>(h.pieces).subspan(first));
    }
    if (method == Method::quads && scene.panorama.frame.yaw_deg != 0.0)
        for (HighlightPiece& p : h.pieces) turn_quads(scene.panorama.frame.yaw_deg, width, &p.quads);
    return h;
}

} // namespace pl
