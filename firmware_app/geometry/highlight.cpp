// highlight.cpp: compute_highlight, the one entry point that runs a method (paper, quads,
// exact) for a light, plus the Method names used on command lines.
#include "geometry/highlight.h"
#include "geometry/clip.h"
#include "geometry/paper.h"
#include "geometry/room_box.h"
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
    return h;
}

} // namespace pl
