// lightmap_exact.frag.glsl: the `exact` method, one window per pass (additive). Per light-map
// texel: its centre's direction, the room-box exit point, and the beam's planes (lit iff
// dot(n, P) + d >= 0 for all, as geometry/highlight.h's light_beams and oracle_mask). Constant
// loop bound PL_MAX_PLANES for GLSL ES 1.00.
uniform vec4 u_frame;
uniform vec3 u_target;       // x: W, y: border columns, z: H
uniform vec3 u_room_min;
uniform vec3 u_room_max;
uniform vec4 u_planes[PL_MAX_PLANES];
uniform float u_plane_count;
uniform float u_window_face; // Face index of the window's wall: never lit (looking out)
uniform vec3 u_light;        // sun: unit vector to the sun; point: the light's position
uniform vec2 u_light_info;   // x: 1 point / 0 sun; y: point: squared distance light-window centre
uniform float u_soft;        // tan of the sun disc's half angle; 0: hard edges

vec3 face_normal_in(float face) {
    float axis = floor(face * 0.5);
    float s = face - 2.0 * axis > 0.5 ? -1.0 : 1.0; // max faces point inwards along -axis
    return vec3(axis < 0.5 ? s : 0.0, abs(axis - 1.0) < 0.5 ? s : 0.0, axis > 1.5 ? s : 0.0);
}

void main() {
    vec2 uv = vec2((gl_FragCoord.x - u_target.y) / u_target.x, gl_FragCoord.y / u_target.z);
    vec3 d = pl_uv_to_dir(uv, u_frame);
    // Where the ray from the eye leaves the box (ties go to the lower axis, as room_box.h).
    float t = 1e30;
    float face = -1.0;
    if (d.x > 0.0) { float tt = u_room_max.x / d.x; if (tt < t) { t = tt; face = 1.0; } }
    else if (d.x < 0.0) { float tt = u_room_min.x / d.x; if (tt < t) { t = tt; face = 0.0; } }
    if (d.y > 0.0) { float tt = u_room_max.y / d.y; if (tt < t) { t = tt; face = 3.0; } }
    else if (d.y < 0.0) { float tt = u_room_min.y / d.y; if (tt < t) { t = tt; face = 2.0; } }
    if (d.z > 0.0) { float tt = u_room_max.z / d.z; if (tt < t) { t = tt; face = 5.0; } }
    else if (d.z < 0.0) { float tt = u_room_min.z / d.z; if (tt < t) { t = tt; face = 4.0; } }
    vec3 p = d * t;
    float lit = abs(face - u_window_face) < 0.5 ? 0.0 : 1.0;
    float depth = 0.0; // distance from P back to the window plane, along the light
    for (int i = 0; i < PL_MAX_PLANES; ++i) {
        if (float(i) < u_plane_count) {
            float s = dot(u_planes[i].xyz, p) + u_planes[i].w;
#ifdef PL_MASK
            lit *= step(0.0, s);
#else
            if (i == 0) {
                lit *= step(0.0, s);
                depth = s / max(abs(dot(u_planes[0].xyz, u_light)), 1e-6);
            } else if (u_soft > 0.0) {
                // The sun's disc: a linear ramp across the penumbra, depth * tan(0.265 deg) each side.
                float w = max(depth * u_soft, 1e-5);
                lit *= clamp(0.5 + 0.5 * s / w, 0.0, 1.0);
            } else {
                lit *= step(0.0, s);
            }
#endif
        }
    }
#ifdef PL_MASK
    PL_FRAG_COLOUR = vec4(lit);
#else
    vec3 n = face_normal_in(face);
    float irradiance;
    if (u_light_info.x > 0.5) {
        vec3 to_light = u_light - p;
        float d2 = dot(to_light, to_light);
        irradiance = max(dot(n, to_light) * inversesqrt(d2), 0.0) * u_light_info.y / d2;
    } else {
        irradiance = max(dot(n, u_light), 0.0);
    }
    PL_FRAG_COLOUR = vec4(vec3(lit * irradiance), 1.0);
#endif
}
