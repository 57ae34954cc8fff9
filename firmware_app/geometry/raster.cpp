// raster.cpp: edge-function triangle rasterization at texel centres with the top-left rule.
#include "geometry/raster.h"
#include <algorithm>
#include <cmath>

namespace pl {

namespace {

void raster_triangle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, int width, int height, unsigned char* mask) {
    auto edge = [](const glm::dvec2& p, const glm::dvec2& q, double x, double y) {
        return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
    };
    const double area = edge(a, b, c.x, c.y);
    if (!(std::fabs(area) > 0.0) || !std::isfinite(area)) return;
    if (area < 0.0) std::swap(b, c);
    // Top edge (horizontal, interior below in y-down pixels) or left edge: a centre on it counts.
    auto owns = [](const glm::dvec2& p, const glm::dvec2& q) {
        const double dx = q.x - p.x, dy = q.y - p.y;
        return dy < 0.0 || (dy == 0.0 && dx > 0.0);
    };
    const bool o0 = owns(a, b), o1 = owns(b, c), o2 = owns(c, a);
    const double xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
    const double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
    const int i0 = std::max(0, static_cast<int>(std::floor(xmin - 0.5)));
    const int i1 = std::min(width - 1, static_cast<int>(std::ceil(xmax - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor(ymin - 0.5)));
    const int j1 = std::min(height - 1, static_cast<int>(std::ceil(ymax - 0.5)));
    for (int j = j0; j <= j1; ++j) {
        const double y = j + 0.5;
        unsigned char* row = mask + static_cast<size_t>(j) * static_cast<size_t>(width);
        for (int i = i0; i <= i1; ++i) {
            const double x = i + 0.5;
            const double e0 = edge(a, b, x, y), e1 = edge(b, c, x, y), e2 = edge(c, a, x, y);
            if ((e0 > 0.0 || (e0 == 0.0 && o0)) && (e1 > 0.0 || (e1 == 0.0 && o1)) && (e2 > 0.0 || (e2 == 0.0 && o2)))
                row[i] = 255;
        }
    }
}

} // namespace

void rasterize_quads(const std::vector<PanoQuad>& quads, int width, int height, std::vector<unsigned char>* mask) {
    if (width <= 0 || height <= 0 || mask->size() < static_cast<size_t>(width) * static_cast<size_t>(height)) return;
    for (const PanoQuad& q : quads) {
        raster_triangle(q.v[0].px, q.v[1].px, q.v[2].px, width, height, mask->data());
        raster_triangle(q.v[0].px, q.v[2].px, q.v[3].px, width, height, mask->data());
    }
}

std::vector<unsigned char> rasterize_highlight(const Highlight& h, int width, int height) {
    std::vector<unsigned char> mask(static_cast<size_t>(std::max(0, width)) * static_cast<size_t>(std::max(0, height)), 0);
    for (const HighlightPiece& p : h.pieces) rasterize_quads(p.quads, width, height, &mask);
    return mask;
}

} // namespace pl
