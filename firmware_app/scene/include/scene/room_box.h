// room_box.h: the room's six faces as planes and 2D frames, and the ray/box exit used by the
// oracle and the tessellator. Every geometry file shares these so a face means the same thing.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include "scene/scene.h"

namespace pl {

constexpr std::array<Face, 6> all_faces = {Face::x_min, Face::x_max, Face::y_min,
                                           Face::y_max, Face::z_min, Face::z_max};

// The coordinate a face fixes (0 = x, 1 = y, 2 = z) and whether it is the box's max side.
inline int face_axis(Face f) { return static_cast<int>(f) / 2; }
inline bool face_is_max(Face f) { return static_cast<int>(f) % 2 == 1; }
inline Face face_of(int axis, bool is_max) { return static_cast<Face>(axis * 2 + (is_max ? 1 : 0)); }

// The value of the fixed coordinate on the face.
inline double face_value(const Room& room, Face f) {
    return face_is_max(f) ? room.max[face_axis(f)] : room.min[face_axis(f)];
}

// Unit normal pointing out of the room.
inline glm::dvec3 face_outward_normal(Face f) {
    glm::dvec3 n(0.0);
    n[face_axis(f)] = face_is_max(f) ? 1.0 : -1.0;
    return n;
}

// The face's two in-plane axes, in increasing order (x<y<z with the fixed one left out).
inline int face_u_axis(Face f) { return face_axis(f) == 0 ? 1 : 0; }
inline int face_v_axis(Face f) { return face_axis(f) == 2 ? 1 : 2; }

// Where the ray from the eye (the origin, strictly inside) along `dir` leaves the box:
// the distance t (point = t * dir) and the face it leaves through. `dir` must be non-zero.
struct BoxExit {
    double t;
    Face face;
};
inline BoxExit ray_box_exit(const Room& room, const glm::dvec3& dir) {
    BoxExit best{INFINITY, Face::z_min};
    for (int a = 0; a < 3; ++a) {
        if (dir[a] > 0.0) {
            const double t = room.max[a] / dir[a];
            if (t < best.t) best = {t, face_of(a, true)};
        } else if (dir[a] < 0.0) {
            const double t = room.min[a] / dir[a];
            if (t < best.t) best = {t, face_of(a, false)};
        }
    }
    return best;
}

} // namespace pl
