// highlight.h: where the sun patch falls. The methods' shared output, read by the renderer
// (render/lightmap) and the `quads` command. No GL here.
#pragma once
#include <string>
#include <vector>
#include <glm/glm.hpp>
#include "scene/scene.h"

namespace pl {

enum class Method { paper, quads, exact };
const char* method_name(Method m);
bool parse_method(const std::string& s, Method* out);

// One vertex of a highlight quad in panorama pixel coordinates (x right, y down, the image's
// W x H pixels; texel (i, j) covers [i, i+1) x [j, j+1)).
struct QuadVertex {
    glm::dvec2 px;          // panorama pixel position
    glm::dvec2 window_uv;   // where the light ray through this point crosses the window, in the
                            // window's own [0,1]^2 frame (for the alpha / mullion texture)
    double irradiance;      // cosine of incidence (sun); cos / d^2 with d in metres (point: the cosine at 1 m)
};

// A quad with corners in order (two triangles 0-1-2, 0-2-3). A triangle repeats a corner.
struct PanoQuad {
    QuadVertex v[4];
};

// The lit region on one face through one window.
struct HighlightPiece {
    Face face{};
    int window = 0;                    // index into Scene::windows
    std::vector<glm::dvec3> polygon;   // convex lit polygon in room coordinates (on the face)
    std::vector<PanoQuad> quads;       // its tessellation, split at the seam, inside the image
};

struct TessOptions {
    int level = 0;            // > 0: fixed subdivision level; 0: adaptive by max_error_px
    double max_error_px = 0.2; // see docs/geometry.md: 0.2 px keeps IoU >= 0.995 on compact patches
    bool operator==(const TessOptions&) const = default;
};

struct Highlight {
    std::vector<HighlightPiece> pieces;
    int quad_count() const;
};

// Computes the highlight for `light` (not necessarily scene.light) in a panorama of
// width x height pixels. Method::exact returns the lit polygons without quads (the GPU and the
// CPU oracle evaluate it per texel). Never produces NaN; a light that cannot shine in gives
// no pieces.
Highlight compute_highlight(const Scene& scene, const Light& light, Method method,
                            int width, int height, const TessOptions& tess = {});

// The beam through one window: a point P inside the room is lit iff dot(n, P) + d >= 0 for every
// plane. Planes are normalised. These are what the `exact` shader receives as uniforms.
struct BeamPlane { glm::dvec3 n; double d; };
// The window-plane passes exactly through the window, so a point on the window's own face gives 0
// there; such points (texels that look out through the window, or at its wall) are never lit:
// test the face the view ray hit against `face` (the oracle does) or, in float, offset that
// plane's d by a small epsilon.
struct Beam {
    int window;
    std::vector<BeamPlane> planes;  // window-plane (room side) first, then one per window edge
    Face face = Face::z_min;        // the window's face: never lit by this beam
};
// Empty when the light cannot shine through (behind the wall, in its plane, inside the room).
std::vector<Beam> light_beams(const Scene& scene, const Light& light);

// True when room point `p`, found on face `hit_face` by a view ray from the eye, is inside `beam`
// (all planes >= 0, and `hit_face` is not the window's own face).
bool beam_contains(const Beam& beam, const glm::dvec3& p, Face hit_face);

// CPU oracle: 255 where texel (i, j)'s centre sees a lit room point, 0 elsewhere. Row-major,
// row 0 at the top, width * height bytes.
std::vector<unsigned char> oracle_mask(const Scene& scene, const Light& light, int width, int height);

} // namespace pl
