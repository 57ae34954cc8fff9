// view_mesh.cpp: the view mesh (see view_mesh.h).
#include "render/view_mesh.h"
#include <algorithm>
#include <cmath>
#include "render/view_pass.h"
#include "base/units.h"

namespace pl {
namespace {


// What the view can see: u (unwrapped, u0 < u1, at most one turn) and cylinder height y, and
// whether it reaches past the caps' elevation above or below.
struct ViewRange {
    double u0 = 0, u1 = 0, y0 = 0, y1 = 0;
    bool cap_top = false, cap_bottom = false;
    double max_footprint = 0;
};

double wrap_half(double x) { return x - std::floor(x + 0.5); } // into [-0.5, 0.5)

glm::dvec3 ndc_ray(const CameraRays& rays, double x, double y) { return rays.forward + x * rays.right + y * rays.up; }

bool pole_in_view(const CameraRays& rays, double sign) {
    const glm::dvec3 f = glm::normalize(rays.forward), r = glm::normalize(rays.right), u = glm::normalize(rays.up);
    const double th = glm::length(rays.right), tv = glm::length(rays.up);
    const glm::dvec3 pole(0, sign, 0);
    const double z = glm::dot(pole, f);
    return z > 0 && std::abs(glm::dot(pole, r)) <= th * z * 1.1 + 1e-6 && std::abs(glm::dot(pole, u)) <= tv * z * 1.1 + 1e-6;
}

// The azimuth and height extremes of a pinhole view lie on the image's border unless a pole is
// inside it (the level lines of both are lines and conics through the poles' images), so the
// border is sampled densely and padded.
ViewRange view_range(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays, int width,
                     int height) {
    ViewRange v;
    const double y_cap = std::tan(kCapElevationDeg * kPi / 180.0);
    const glm::dvec3 f = rays.forward;
    const double uf = std::atan2(f.x, -f.z) / (2 * kPi) + 0.5;
    double dmin = 1, dmax = -1, ymin = 1e300, ymax = -1e300;
    constexpr int N = 128;
    for (int e = 0; e < 4; ++e)
        for (int k = 0; k <= N; ++k) {
            const double s = -1.0 + 2.0 * k / N;
            const double x = e == 0 ? s : e == 1 ? s : e == 2 ? -1.0 : 1.0;
            const double y = e == 0 ? -1.0 : e == 1 ? 1.0 : s;
            const glm::dvec3 d = ndc_ray(rays, x, y);
            const double rho = std::hypot(d.x, d.z);
            const double du = wrap_half(std::atan2(d.x, -d.z) / (2 * kPi) + 0.5 - uf);
            dmin = std::min(dmin, du);
            dmax = std::max(dmax, du);
            const double h = rho > 1e-300 ? d.y / rho : (d.y > 0 ? 1e300 : -1e300);
            ymin = std::min(ymin, h);
            ymax = std::max(ymax, h);
        }
    const bool top = pole_in_view(rays, 1.0), bottom = pole_in_view(rays, -1.0);
    if (top) ymax = 1e300;
    if (bottom) ymin = -1e300;
    const double pad_u = 0.02 * (dmax - dmin) + 2.0 / pano.width;
    if (top || bottom || dmax - dmin + 2 * pad_u >= 1.0) {
        // A whole turn, from a multiple of 1/4096 so that u0 and u1 = u0 + 1 are exact floats and
        // the vertex shader's fract() puts the closing column exactly onto the first.
        v.u0 = std::floor((uf - 0.5) * 4096.0) / 4096.0;
        v.u1 = v.u0 + 1.0;
    } else {
        v.u0 = uf + dmin - pad_u;
        v.u1 = uf + dmax + pad_u;
    }
    const double pad_y = 0.03 * std::min(ymax - ymin, 10.0) + 0.01;
    v.y0 = ymin - pad_y;
    v.y1 = ymax + pad_y;
    if (v.y1 > y_cap) {
        v.y1 = y_cap;
        v.cap_top = true;
    }
    if (v.y0 < -y_cap) {
        v.y0 = -y_cap;
        v.cap_bottom = true;
    }
    // The largest footprint in texels per pixel (GL's isotropic LOD: the longer of the two
    // screen-axis derivatives), on a 9 x 9 grid including the border.
    for (int j = 0; j <= 8; ++j)
        for (int i = 0; i <= 8; ++i) {
            const double x = -1.0 + i / 4.0, y = -1.0 + j / 4.0;
            const double ex = 2.0 / width, ey = 2.0 / height;
            const glm::dvec2 c = direction_to_uv(frame, ndc_ray(rays, x, y));
            const glm::dvec2 a = direction_to_uv(frame, ndc_ray(rays, x + ex, y));
            const glm::dvec2 b = direction_to_uv(frame, ndc_ray(rays, x, y + ey));
            const glm::dvec2 dx((wrap_half(a.x - c.x)) * pano.width, (a.y - c.y) * pano.height);
            const glm::dvec2 dy((wrap_half(b.x - c.x)) * pano.width, (b.y - c.y) * pano.height);
            v.max_footprint = std::max(v.max_footprint, std::max(glm::length(dx), glm::length(dy)));
        }
    return v;
}

// v's derivatives in y at height y (v as a function of the seen height t = y / rho).
void v_derivatives(const PanoramaFrame& frame, double y, double* d1, double* d2);

// The row band's coefficient kq at its row line y (the other at y_other, dy apart): with kq
// interpolated across the band, kq p (1 - p) is then the parabola and cubic of v between the two
// rows, exactly: v(y0 + p dy) minus its linear interpolation is -dy^2 p (1 - p) / 2 times
// (2 v''0 + v''1) / 3 (1 - p) + (v''0 + 2 v''1) / 3 p for any cubic (issue 12's sixth round; until
// then v''(y) at each row line, exact for the parabola alone, so rows had to be twice as dense).
double row_coefficient(const PanoramaFrame& frame, double y, double y_other, double dy) {
    double d1 = 0, d2 = 0, o1 = 0, o2 = 0;
    v_derivatives(frame, y, &d1, &d2);
    v_derivatives(frame, y_other, &o1, &o2);
    return -(2.0 * d2 + o2) / 6.0 * dy * dy;
}

// The largest |v - (linear interpolation + kq p (1 - p))| in panorama v over a row band y0..y1,
// at nine points across it (the remainder is quartic and smooth there), plus what the sag term
// misses there: its coefficient v'(y) y is interpolated linearly across the band, and the sag
// itself reaches e = c / 8 of the height (c: the columns' squared chord).
double row_remainder(const PanoramaFrame& frame, double y0, double y1, double e) {
    const double dy = y1 - y0, v0 = mesh_v_of_y(frame, y0), v1 = mesh_v_of_y(frame, y1);
    const double k0 = row_coefficient(frame, y0, y1, dy), k1 = row_coefficient(frame, y1, y0, dy);
    double d1 = 0, d2 = 0;
    v_derivatives(frame, y0, &d1, &d2);
    const double f0 = d1 * y0;
    v_derivatives(frame, y1, &d1, &d2);
    const double f1 = d1 * y1;
    double worst = 0;
    for (int i = 1; i < 10; ++i) {
        const double p = i / 10.0, y = y0 + p * dy;
        const double t = v0 + (v1 - v0) * p + (k0 + (k1 - k0) * p) * p * (1 - p);
        v_derivatives(frame, y, &d1, &d2);
        const double sag = std::abs(f0 + (f1 - f0) * p - d1 * y) * e;
        worst = std::max(worst, std::abs(t - mesh_v_of_y(frame, y)) + sag);
    }
    return worst;
}

// Rows: cylindrical v is linear in y, so rows only where cut. Equirectangular: rows at most as far
// apart as the columns, and nearer where the remainder of v = atan(y) past its cubic (corrected
// per pixel, row_coefficient) would pass eps texels: each step is the longest of max_step * 0.9^k
// whose remainder, evaluated, stays under eps.
std::vector<double> row_grid(const PanoramaTexture& pano, const PanoramaFrame& frame, const ViewRange& r, int n,
                             double eps) {
    std::vector<double> ys{r.y0};
    if (frame.projection == Projection::equirectangular) {
        const double max_step = 2 * kPi / n, e = (1.0 - std::cos(max_step)) / 4; // c / 8, c = 2 - 2 cos
        double th = std::atan(r.y0);
        const double th1 = std::atan(r.y1);
        while (th < th1) {
            double step = max_step;
            const double y0 = std::tan(th);
            while (step > 1e-4 && row_remainder(frame, y0, std::tan(std::min(th + step, 1.5697)), e) * pano.height > eps)
                step *= 0.9;
            th += step;
            if (th < th1) ys.push_back(std::tan(th));
        }
    }
    ys.push_back(r.y1);
    return ys;
}

// v's derivatives in y at height y (v as a function of the seen height t = y / rho).
void v_derivatives(const PanoramaFrame& frame, double y, double* d1, double* d2) {
    if (frame.projection == Projection::cylindrical) {
        *d1 = -1.0 / (frame.top - frame.bottom);
        *d2 = 0.0;
        return;
    }
    const double q = 1.0 + y * y;
    *d1 = -1.0 / (kPi * q);
    *d2 = 2.0 * y / (kPi * q * q);
}

void add_sorted(std::vector<double>* v, double x, double lo, double hi) {
    if (x > lo && x < hi) v->push_back(x);
}
void sort_unique(std::vector<double>* v) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end(), [](double a, double b) { return b - a < 1e-12; }), v->end());
}

// An upper bound of the texels a pixel spans at cylinder height y: a pixel subtends at most the
// centre pixel's angle `alpha`, and an angle there covers at most max(W / (2 pi cos), H dv/dtheta)
// texels. It grows with |y|, so a row span's bound is at its end farther from the horizon.
double footprint_bound(const PanoramaTexture& pano, const PanoramaFrame& frame, double alpha, double y) {
    const double sec2 = 1.0 + y * y;
    const double horizontal = pano.width / (2 * kPi) * std::sqrt(sec2);
    const double vertical = frame.projection == Projection::cylindrical
                                ? pano.height * sec2 / std::abs(frame.top - frame.bottom)
                                : pano.height / kPi;
    return alpha * std::max(horizontal, vertical);
}

// Whether some pixel of one cell of the mesh (azimuths u0..u1, heights y0..y1) may span more than
// `limit` texels, from the footprint's closed form sampled on a 9 x 9 grid over the cell, rows
// farthest from the horizon first (where it is largest), stopping at the first sample over. A pixel at angle theta off
// the view axis moves its ray's direction by alpha cos(theta) times the part of `right` (or `up`)
// across it; in the panorama that is hor = W / (2 pi cos el) texels a radian eastwards and ver =
// H dv/d el northwards. With dphi the azimuth from the view's and no roll (right is level):
//   cos theta = cp cos el cos dphi + sp sin el,
//   along x: right . east = cos dphi, right . north = -sin el sin dphi,
//   along y: up . east = sp sin dphi, up . north = sp sin el cos dphi + cp cos el,
// (cp, sp: cos and sin of the pitch), GL's LOD being the longer of the two. The cell is widened by
// two pixels' angle (GL takes differences to the next pixel) and by the chord's sag (the height
// seen through the facet is y / rho); between the grid's points (under 1.5 degrees apart on the
// bench's cells) the footprint's curvature moves it by well under the 2% the caller allows. Points
// more than two pixels off the screen are left out (the mesh reaches past the view's edges).
bool cell_minifies(const PanoramaTexture& pano, const PanoramaFrame& frame, double alpha, const CameraRays& rays,
                   int width, int height, double u0, double u1, double y0, double y1, double limit) {
    const glm::dvec3& forward = rays.forward;
    const glm::dvec3 cx = rays.right / glm::dot(rays.right, rays.right), cy = rays.up / glm::dot(rays.up, rays.up);
    const double lx = 1.0 + 4.0 / width, ly = 1.0 + 4.0 / height;
    const double half = kPi * (u1 - u0), margin = 2.0 * alpha;
    double ya = std::min(y0, y1), yb = std::max(y0, y1);
    ya = std::min(ya, ya / std::cos(half));
    yb = std::max(yb, yb / std::cos(half));
    const double el0 = std::atan(ya) - margin, el1 = std::atan(yb) + margin;
    const double cp = std::hypot(forward.x, forward.z), sp = forward.y;
    const double phi_f = std::atan2(forward.x, -forward.z);
    const double widen = margin / std::cos(std::max(std::abs(el0), std::abs(el1)));
    const double d0 = std::remainder(2 * kPi * (u0 - 0.5) - phi_f, 2 * kPi) - widen;
    const double d1 = d0 + 2 * kPi * (u1 - u0) + 2 * widen;
    const bool cyl = frame.projection == Projection::cylindrical;
    const double texels_u = pano.width / (2 * kPi);
    const double texels_v = cyl ? pano.height / std::abs(frame.top - frame.bottom) : pano.height / kPi;
    constexpr int kSamples = 9;
    // The sines and cosines of the grid's azimuths, once (the mesh build called sincos and hypot
    // for every sample: 4 ms a frame for an equirectangular view 49 degrees down, issue 12's
    // seventh round); phi = phi_f + dphi by the angle-sum identities.
    double cds[kSamples], sds[kSamples], sins[kSamples], coss[kSamples];
    const double cf = std::cos(phi_f), sf = std::sin(phi_f);
    for (int i = 0; i < kSamples; ++i) {
        const double dphi = d0 + (d1 - d0) * i / (kSamples - 1);
        cds[i] = std::cos(dphi);
        sds[i] = std::sin(dphi);
        sins[i] = sf * cds[i] + cf * sds[i];
        coss[i] = cf * cds[i] - sf * sds[i];
    }
    const bool down = std::abs(el0) > std::abs(el1);
    for (int k = 0; k < kSamples; ++k) {
        const int j = down ? k : kSamples - 1 - k;
        const double el = el0 + (el1 - el0) * j / (kSamples - 1), ce = std::cos(el), se = std::sin(el);
        const double hor = texels_u / ce, ver = cyl ? texels_v / (ce * ce) : texels_v;
        for (int i = 0; i < kSamples; ++i) {
            const double cd = cds[i], sd = sds[i];
            const double cos_theta = cp * ce * cd + sp * se;
            if (cos_theta <= 0) continue;
            const glm::dvec3 d(ce * sins[i], se, -ce * coss[i]);
            const double w = glm::dot(d, forward);
            if (std::abs(glm::dot(d, cx)) > lx * w || std::abs(glm::dot(d, cy)) > ly * w) continue;
            const double ax = hor * cd, bx = ver * se * sd, ay = hor * sp * sd, by = ver * (sp * se * cd + cp * ce);
            // Squared lengths compared, one square root: no overflow or underflow at these sizes.
            if (alpha * cos_theta * std::sqrt(std::max(ax * ax + bx * bx, ay * ay + by * by)) > limit) return true;
        }
    }
    return false;
}

// The height where the bound reaches one texel a pixel (0: everywhere above; 1e300: nowhere).
double magnified_limit(const PanoramaTexture& pano, const PanoramaFrame& frame, double alpha) {
    if (footprint_bound(pano, frame, alpha, 0.0) > 1.0) return 0.0;
    double lo = 0.0, hi = 1e3;
    if (footprint_bound(pano, frame, alpha, hi) <= 1.0) return 1e300;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (footprint_bound(pano, frame, alpha, mid) > 1.0 ? hi : lo) = mid;
    }
    return lo;
}

// A run of grid lines between two cuts, and what it samples.
struct Span {
    int first = 0, last = 0; // indices into the line list (inclusive)
    int tile = 0;            // tile column (or row) index
    double wrap = 0;         // u: the whole turns subtracted for the tile's texture
    bool lit = false;
    double light_wrap = 0;   // u: the whole turns subtracted for the light map
    bool minifies = false;   // rows: the footprint bound passes one texel a pixel somewhere
};

} // namespace

double mesh_v_of_y(const PanoramaFrame& frame, double y) {
    if (frame.projection == Projection::cylindrical) return (frame.top - y) / (frame.top - frame.bottom);
    return 0.5 - std::atan(y) / kPi;
}

double mesh_y_of_v(const PanoramaFrame& frame, double v) {
    if (frame.projection == Projection::cylindrical) return frame.top - v * (frame.top - frame.bottom);
    return std::tan((0.5 - v) * kPi);
}

// Columns every 2 pi / n, so a facet's half-angle is h = pi / n and c = 4 sin^2 h. Left after the
// per-pixel terms (MeshVertex), in texels:
// - the azimuth: 0.0161 h^5 rad, W / (2 pi) texels a radian (0.0001 texel at 32 columns, W = 4096);
// - the sag's third-order part: 5 (c / 4)^3 / 16 of the seen height's relative change e, times
//   |v'(y) y| H, largest at the caps' elevation (0.001 texel on the bundled cylinder at 32);
// - equirectangular only: v's third-order change, under 0.08 e^3 H (e <= c / 8; the second order is
//   folded into kc, cell_vertex).
// The row's terms get a quarter of the budget, as the rows do (row_grid: llvmpipe's bilinear
// weights have 8 bits). The bound is the view's worst case, so the columns do not move with it.
int mesh_column_count(const PanoramaTexture& pano, const PanoramaFrame& frame, double max_error_texels) {
    const double y_cap = std::tan(kCapElevationDeg * kPi / 180.0);
    const bool cyl = frame.projection == Projection::cylindrical;
    // |v'(y) y| at its largest over |y| <= y_cap: y / (top - bottom) at the cap for the cylinder;
    // y / (pi (1 + y^2)) peaks at y = 1 for atan: 1 / (2 pi).
    const double vy = cyl ? y_cap / std::abs(frame.top - frame.bottom) : 1.0 / (2 * kPi);
    int n = 16;
    for (; n < 4096; n *= 2) {
        const double h = kPi / n, c = 4.0 * std::sin(h) * std::sin(h), e = c / 8;
        const double azimuth = 0.0161 * std::pow(h, 5) * pano.width / (2 * kPi);
        const double sag = 5.0 * std::pow(c / 4, 3) / 16 * vy * pano.height;
        const double third = cyl ? 0.0 : 0.08 * e * e * e * pano.height;
        if (azimuth <= max_error_texels && std::max(sag, third) <= max_error_texels / 4) break;
    }
    return n;
}

namespace {

std::vector<Span> column_spans(const PanoramaTexture& pano, const LightLayer* light, const std::vector<double>& us,
                               const std::vector<char>& is_cut) {
    std::vector<Span> spans;
    int start = 0;
    for (int i = 1; i < int(us.size()); ++i) {
        if (!is_cut[size_t(i)] && i + 1 < int(us.size())) continue;
        Span s;
        s.first = start;
        s.last = i;
        const double mid = 0.5 * (us[size_t(start)] + us[size_t(i)]);
        s.wrap = std::floor(mid);
        const double px = (mid - s.wrap) * pano.width;
        for (int c = 0; c < pano.columns; ++c) {
            const TileRect& core = pano.tiles[size_t(c)].core;
            if (px >= core.x0 && px < core.x0 + core.w) s.tile = c;
        }
        if (light && !light->empty()) {
            const double lx = mid * light->width;
            const double k = std::floor((lx - light->lit_x0) / light->width);
            s.light_wrap = k;
            s.lit = lx - k * light->width < light->lit_x1;
        }
        spans.push_back(s);
        start = i;
    }
    return spans;
}

std::vector<Span> row_spans(const PanoramaTexture& pano, const PanoramaFrame& frame, const LightLayer* light,
                            double alpha, const std::vector<double>& ys, const std::vector<char>& is_cut) {
    std::vector<Span> spans;
    int start = 0;
    for (int i = 1; i < int(ys.size()); ++i) {
        if (!is_cut[size_t(i)] && i + 1 < int(ys.size())) continue;
        Span s;
        s.first = start;
        s.last = i;
        const double vmid = mesh_v_of_y(frame, 0.5 * (ys[size_t(start)] + ys[size_t(i)]));
        const double py = vmid * pano.height;
        s.tile = 0;
        for (int r = 1; r < pano.rows; ++r)
            if (py >= pano.tiles[size_t(r * pano.columns)].core.y0) s.tile = r;
        if (light && !light->empty()) {
            const double ly = vmid * light->height;
            s.lit = ly >= light->lit_y0 && ly < light->lit_y1;
        }
        const double far = std::max(std::abs(ys[size_t(start)]), std::abs(ys[size_t(i)]));
        s.minifies = footprint_bound(pano, frame, alpha, far) > 1.0 + 1e-9;
        spans.push_back(s);
        start = i;
    }
    return spans;
}

// One vertex of a cell: at column line c and row line r, with the cell's chord and row-band
// parameters s and p (0 or 1) and its coefficients (MeshVertex).
MeshVertex cell_vertex(const PanoramaTexture& pano, const PanoramaFrame& frame, const LightLayer* light,
                       const TextureTile& tile, const Span& cs, bool lit, double u, double y, double v, float s,
                       float p, double chord2, double dy) {
    double d1 = 0, d2 = 0;
    v_derivatives(frame, y, &d1, &d2);
    MeshVertex mv{};
    mv.u = float(u);
    mv.y = float(y);
    mv.r = 1.f;
    mv.s = s;
    mv.p = p;
    const double ts = pano.border == 0 ? 1.0 : double(pano.height) / tile.tex_height;
    if (pano.border == 0) {
        mv.tx = float(u - cs.wrap);
        mv.ty = float(v);
    } else {
        mv.tx = float(((u - cs.wrap) * pano.width - tile.core.x0 + pano.border) / tile.tex_width);
        mv.ty = float((v * pano.height - tile.core.y0 + tile.border_top) / tile.tex_height);
    }
    // The sag: 1 / rho - 1 = c k / 2 (1 + kc k), kc = 3 c / 4 (MeshVertex). The azimuth: the chord's
    // half-angle h, its error's least-maximum fit in radians, then in this tile's texture x.
    const double sag = 0.5 * chord2, h = std::asin(0.5 * std::sqrt(chord2));
    const double ku = 4.0 * (h * h * h / 3.0 + 0.057 * std::pow(h, 5)) / (2 * kPi);
    mv.ks = float(ts * d1 * y * sag);
    // v(y (1 + e)) - v(y) = v' y e + v'' y^2 e^2 / 2, e = c k / 2 (1 + 3 c k / 4): the second-order
    // part folds into kc as (c / 4) v'' y / v' (0 for the cylinder; -2 y^2 / (1 + y^2) for atan),
    // taken at the cell's middle row so that the cell's four vertices agree (flat on GLES 3).
    const double ym = p > 0.5f ? y - 0.5 * dy : y + 0.5 * dy;
    const double curve = frame.projection == Projection::cylindrical ? 0.0 : -2.0 * ym * ym / (1.0 + ym * ym);
    mv.kc = float(0.25 * chord2 * (3.0 + curve));
    mv.ku = float(pano.border == 0 ? ku : ku * pano.width / tile.tex_width);
    const double kq = row_coefficient(frame, y, p > 0.5f ? y - dy : y + dy, dy);
    mv.kq = float(ts * kq);
    if (lit) {
        const double ls = double(light->height) / light->tex_height;
        mv.lx = float(((u - cs.light_wrap) * light->width - light->x0) / light->tex_width);
        mv.ly = float((v * light->height - light->y0) / light->tex_height);
        mv.lks = float(ls * d1 * y * sag);
        mv.lku = float(ku * light->width / light->tex_width);
        mv.lkq = float(ls * kq);
    }
    return mv;
}

// The cell's flat constants (MeshVertex) from its four vertices, in their float values so that
// they give what interpolating ks, kq, p and the light map's coordinates gives. Along a cell ty,
// ks, kq, p and the light map's ly vary with the row parameter alone, the same at both columns;
// lx varies with u alone, as tx does.
void set_cell_constants(MeshVertex* v) {
    const double t0 = v[0].ty, t1 = v[2].ty, dt = t1 - t0;
    double ka = v[0].ks, kb = 0, qa = v[0].kq, qb = 0, pa = 0, pb = 0, lc = v[0].ly, ld = 0;
    if (dt != 0) {
        kb = (double(v[2].ks) - v[0].ks) / dt;
        ka = v[0].ks - kb * t0;
        qb = (double(v[2].kq) - v[0].kq) / dt;
        qa = v[0].kq - qb * t0;
        pb = 1.0 / dt;
        pa = -t0 * pb;
        ld = (double(v[2].ly) - v[0].ly) / dt;
        lc = v[0].ly - ld * t0;
    }
    const double x0 = v[0].tx, dx = double(v[1].tx) - x0;
    const double lb = dx != 0 ? (double(v[1].lx) - v[0].lx) / dx : 0.0, la = v[0].lx - lb * x0;
    for (int k = 0; k < 4; ++k) {
        v[k].ka = float(ka);
        v[k].kb = float(kb);
        v[k].qa = float(qa);
        v[k].qb = float(qb);
        v[k].pa = float(pa);
        v[k].pb = float(pb);
        v[k].la = float(la);
        v[k].lb = float(lb);
        v[k].lc = float(lc);
        v[k].ld = float(ld);
    }
}

// Whether light can fall on the cell between column lines c, c + 1 and row lines r, r + 1 of a lit
// span pair: its light-map extent, widened by the row corrections' largest shift (the sag and the
// parabola, a quarter of each coefficient) and 1.5 texels for the bilinear fetch, meets a lit cell.
bool cell_may_be_lit(const PanoramaFrame& frame, const LightLayer& light, const Span& cs,
                     const std::vector<double>& us, const std::vector<double>& ys, const std::vector<double>& vs,
                     int c, int r) {
    const double chord2 = 2.0 - 2.0 * std::cos(2 * kPi * (us[size_t(c + 1)] - us[size_t(c)]));
    const double sag = 0.5 * chord2 * (1.0 + 3.0 * chord2 / 16.0), dy = ys[size_t(r + 1)] - ys[size_t(r)];
    double shift = 0;
    for (int k = 0; k < 2; ++k) {
        double d1 = 0, d2 = 0;
        v_derivatives(frame, ys[size_t(r + k)], &d1, &d2);
        shift = std::max(shift, (std::abs(d1 * ys[size_t(r + k)] * sag) + std::abs(d2) / 2 * dy * dy) / 4);
    }
    const double my = 1.5 + shift * light.height, mx = 1.5;
    const double x0 = (us[size_t(c)] - cs.light_wrap) * light.width - light.lit_x0;
    const double x1 = (us[size_t(c + 1)] - cs.light_wrap) * light.width - light.lit_x0;
    const double ya = vs[size_t(r)] * light.height - light.lit_y0, yb = vs[size_t(r + 1)] * light.height - light.lit_y0;
    return light.may_be_lit(x0 - mx, x1 + mx, std::min(ya, yb) - my, std::max(ya, yb) + my);
}

// Whether the cell between azimuths u0..u1 and heights y0..y1 may cover a pixel of the screen:
// its facet (the planar rectangle through its four corners, as the vertex shader places them) is
// convex, so it misses the view's frustum if all four corners lie outside one of its planes: the
// four sides, widened by eight pixels, and the near plane (the shader clips at w = 0.01, and
// nothing nearer than w = 0 is kept here). A cell kept may still be off screen (a corner of the
// frustum), none dropped covers a pixel: the frame is the full mesh's bit for bit.
bool cell_on_screen(const CameraRays& rays, int width, int height, double u0, double u1, double y0, double y1) {
    const glm::dvec3 cx = rays.right / glm::dot(rays.right, rays.right), cy = rays.up / glm::dot(rays.up, rays.up);
    const double lx = 1.0 + 16.0 / width, ly = 1.0 + 16.0 / height;
    int outside[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < 4; ++k) {
        const double phi = (((k & 1) ? u1 : u0) - 0.5) * 2 * kPi;
        const glm::dvec3 p(std::sin(phi), (k >> 1) ? y1 : y0, -std::cos(phi));
        const double w = glm::dot(p, rays.forward), x = glm::dot(p, cx), y = glm::dot(p, cy);
        outside[0] += x > lx * w;
        outside[1] += -x > lx * w;
        outside[2] += y > ly * w;
        outside[3] += -y > ly * w;
        outside[4] += w <= 0.0;
    }
    for (const int n : outside)
        if (n == 4) return false;
    return true;
}

// Vertices and indices of the grid cells between column span `cs` and row span `rs`, four
// vertices a cell, in bands of at most 65536 vertices (16-bit indices, GLES 2). In a lit span
// pair the cells light can fall on go to one piece, the others to a plain one (whole_rect: all lit).
void emit_pieces(const PanoramaTexture& pano, const PanoramaFrame& frame, const LightLayer* light,
                 const std::vector<double>& us, const std::vector<double>& ys, const std::vector<double>& vs,
                 const Span& cs, const Span& rs, const MeshOptions& options, const CameraRays& rays, int width,
                 int height, ViewMesh* out) {
    const double alpha = 2.0 * glm::length(rays.up) / height;
    ViewMesh& mesh = *out;
    const int tile_index = rs.tile * pano.columns + cs.tile;
    const TextureTile& tile = pano.tiles[size_t(tile_index)];
    const int cells = cs.last - cs.first;
    const int band = std::max(1, 65535 / (4 * std::max(1, cells)));
    const bool span_lit = cs.lit && rs.lit;
    for (int r0 = rs.first; r0 < rs.last; r0 += band) {
        const int r1 = std::min(rs.last, r0 + band);
        // Per cell: lit or plain, trilinear or bilinear (a cell of a minifying row span whose own
        // bound stays under a texel a pixel samples bilinear: issue 12's fifth round).
        std::vector<char> cell_lit, cell_min, cell_off;
        for (int r = r0; r < r1; ++r)
            for (int c = cs.first; c < cs.last; ++c) {
                const bool off = options.cull && !cell_on_screen(rays, width, height, us[size_t(c)], us[size_t(c + 1)],
                                                         ys[size_t(r)], ys[size_t(r + 1)]);
                cell_off.push_back(off);
                if (off) {
                    cell_lit.push_back(0);
                    cell_min.push_back(0);
                    continue;
                }
                cell_lit.push_back(span_lit && (options.whole_rect || cell_may_be_lit(frame, *light, cs, us, ys, vs, c, r)));
                cell_min.push_back(rs.minifies && (options.span_trilinear || cell_minifies(pano, frame, alpha, rays, width, height,
                                                                                us[size_t(c)], us[size_t(c + 1)],
                                                                                ys[size_t(r)], ys[size_t(r + 1)], 0.98)));
            }
        for (const int kind : {3, 2, 1, 0}) {
            const bool lit = (kind & 2) != 0, minifies = (kind & 1) != 0;
            MeshPiece piece;
            piece.tile = tile_index;
            piece.lit = lit;
            piece.minifies = minifies;
            piece.first_vertex = int(mesh.vertices.size());
            piece.first_index = int(mesh.indices.size());
            size_t i = 0;
            for (int r = r0; r < r1; ++r) {
                const double dy = ys[size_t(r + 1)] - ys[size_t(r)];
                for (int c = cs.first; c < cs.last; ++c) {
                    const bool skip = cell_off[i] || bool(cell_lit[i]) != lit || bool(cell_min[i]) != minifies;
                    ++i;
                    if (skip) continue;
                    const double dphi = 2 * kPi * (us[size_t(c + 1)] - us[size_t(c)]);
                    const double chord2 = 2.0 - 2.0 * std::cos(dphi);
                    const auto a = static_cast<unsigned short>(mesh.vertices.size() - size_t(piece.first_vertex));
                    for (int k = 0; k < 4; ++k) {
                        const int dc = k & 1, dr = k >> 1;
                        mesh.vertices.push_back(cell_vertex(pano, frame, light, tile, cs, lit, us[size_t(c + dc)],
                                                            ys[size_t(r + dr)], vs[size_t(r + dr)], float(dc),
                                                            float(dr), chord2, dy));
                    }
                    set_cell_constants(&mesh.vertices[mesh.vertices.size() - 4]);
                    const auto b = static_cast<unsigned short>(a + 2);
                    mesh.indices.insert(mesh.indices.end(),
                                        {a, static_cast<unsigned short>(a + 1), b, static_cast<unsigned short>(a + 1),
                                         static_cast<unsigned short>(b + 1), b});
                }
            }
            piece.index_count = int(mesh.indices.size()) - piece.first_index;
            if (piece.index_count > 0) mesh.pieces.push_back(piece);
        }
    }
}

// A cap's vertex: a position only (the cap shader computes the rest per pixel).
MeshVertex cap_vertex(float u, float y, float r) {
    MeshVertex v{};
    v.u = u;
    v.y = y;
    v.r = r;
    return v;
}

} // namespace

ViewMesh build_view_mesh(const PanoramaTexture& pano, const PanoramaFrame& frame, const CameraRays& rays, int width,
                         int height, const LightLayer* light, const MeshOptions& options) {
    ViewMesh mesh;
    const ViewRange range = view_range(pano, frame, rays, width, height);
    mesh.max_footprint = range.max_footprint;
    const double eps = options.max_error_texels;
    const int n = options.columns > 0 ? options.columns : mesh_column_count(pano, frame, eps);
    // Column lines: the grid, the view's ends and every cut (seam, tile and light-map edges).
    std::vector<double> us{range.u0, range.u1}, cuts;
    for (int k = int(std::ceil(range.u0 * n)); k <= int(std::floor(range.u1 * n)); ++k) us.push_back(double(k) / n);
    for (int m = int(std::floor(range.u0)) - 1; m <= int(std::ceil(range.u1)); ++m) {
        add_sorted(&cuts, m, range.u0, range.u1);
        for (int c = 1; c < pano.columns; ++c)
            add_sorted(&cuts, m + double(pano.tiles[size_t(c)].core.x0) / pano.width, range.u0, range.u1);
        if (light && !light->empty() && !light->full_width()) {
            add_sorted(&cuts, m + double(light->lit_x0) / light->width, range.u0, range.u1);
            add_sorted(&cuts, m + double(light->lit_x1) / light->width, range.u0, range.u1);
        }
    }
    if (light && !light->empty() && light->full_width())
        for (int m = int(std::floor(range.u0)) - 1; m <= int(std::ceil(range.u1)); ++m)
            add_sorted(&cuts, m + double(light->lit_x0) / light->width, range.u0, range.u1);
    us.insert(us.end(), cuts.begin(), cuts.end());
    sort_unique(&us);
    sort_unique(&cuts);
    std::vector<char> ucut(us.size(), 0);
    for (size_t i = 0; i < us.size(); ++i) ucut[i] = std::binary_search(cuts.begin(), cuts.end(), us[i]) ? 1 : 0;

    // Rows to an eighth of the bound (1/512 texel for v's remainder past the cubic and the sag
    // term's, row_remainder): the worst row error is then 0.0020 texel (ViewMesh.RowCorrection...),
    // as the 64-column mesh's at eps / 16 (issue 12's sixth round), with 58% of its cells at the
    // test's first equirectangular view (483 against 839). The goldens need eps / 8 or finer.
    std::vector<double> ys = row_grid(pano, frame, range, n, eps / 8), ycuts;
    // Cut where the view stops magnifying, so the pieces nearer the horizon sample bilinear.
    const double alpha = 2.0 * glm::length(rays.up) / height;
    const double y_mag = magnified_limit(pano, frame, alpha);
    if (y_mag > 0 && y_mag < 1e300) {
        add_sorted(&ycuts, y_mag, range.y0, range.y1);
        add_sorted(&ycuts, -y_mag, range.y0, range.y1);
    }
    for (int r = 1; r < pano.rows; ++r)
        add_sorted(&ycuts, mesh_y_of_v(frame, double(pano.tiles[size_t(r * pano.columns)].core.y0) / pano.height),
                   range.y0, range.y1);
    if (light && !light->empty()) {
        add_sorted(&ycuts, mesh_y_of_v(frame, double(light->lit_y0) / light->height), range.y0, range.y1);
        add_sorted(&ycuts, mesh_y_of_v(frame, double(light->lit_y1) / light->height), range.y0, range.y1);
    }
    ys.insert(ys.end(), ycuts.begin(), ycuts.end());
    // No extra rows inside the lit rectangle for the lit cells: measured (issue 12's fourth round,
    // docs/performance.md), rows every 32 to 256 light-map rows cost the 1080p bench view as much
    // in partly covered blocks along each row line as the smaller composite saved.
    sort_unique(&ys);
    sort_unique(&ycuts);
    std::vector<char> ycut(ys.size(), 0);
    for (size_t i = 0; i < ys.size(); ++i) ycut[i] = std::binary_search(ycuts.begin(), ycuts.end(), ys[i]) ? 1 : 0;
    std::vector<double> vs(ys.size());
    for (size_t i = 0; i < ys.size(); ++i) vs[i] = mesh_v_of_y(frame, ys[i]);
    // At most every cell of the grid (culling drops some): no reallocation while emitting.
    const size_t grid_cells = us.size() > 1 && ys.size() > 1 ? (us.size() - 1) * (ys.size() - 1) : 0;
    mesh.vertices.reserve(4 * grid_cells);
    mesh.indices.reserve(6 * grid_cells);
    mesh.columns = int(us.size());
    mesh.rows = int(ys.size());

    const std::vector<Span> cols = column_spans(pano, light, us, ucut);
    const std::vector<Span> rows = row_spans(pano, frame, light, alpha, ys, ycut);
    for (const Span& rs : rows)
        for (const Span& cs : cols)
            emit_pieces(pano, frame, light, us, ys, vs, cs, rs, options, rays, width, height, &mesh);
    // Caps: a fan over the same column lines as the mesh's edge row, so no crack between them.
    for (int side = 0; side < 2; ++side) {
        if (!(side == 0 ? range.cap_top : range.cap_bottom)) continue;
        const float y = float(side == 0 ? range.y1 : range.y0);
        for (size_t c = 0; c + 1 < us.size(); ++c) {
            mesh.cap_vertices.push_back(cap_vertex(float(us[c]), y, 1.f));
            mesh.cap_vertices.push_back(cap_vertex(float(us[c + 1]), y, 1.f));
            mesh.cap_vertices.push_back(cap_vertex(float(0.5 * (us[c] + us[c + 1])), y, 0.f));
        }
    }
    return mesh;
}

} // namespace pl
