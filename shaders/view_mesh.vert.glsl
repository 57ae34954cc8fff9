// view_mesh.vert.glsl: the view mesh (render/view_mesh.h): vertices on the unit cylinder around the
// eye, given as panorama u (azimuth) and height, projected through the camera. The texture
// coordinates come per vertex and are interpolated perspective-correct, which on a flat facet
// of the cylinder is the panorama's own mapping up to the chord's small azimuth and height errors,
// corrected per pixel (view_mesh.frag.glsl).
PL_ATTRIBUTE vec3 a_pos; // x: panorama u (unwrapped), y: height, z: radius (0 at a cap's centre)
PL_ATTRIBUTE vec4 a_tc;  // photo texture coordinates, chord parameter s, sag coefficient (MeshVertex)
PL_ATTRIBUTE vec4 a_ltc; // light-map texture coordinates and its sag and row coefficients
PL_ATTRIBUTE vec2 a_row; // row-band parameter p, the photo's row coefficient
PL_ATTRIBUTE vec4 a_kf;  // GLES 3: the cell's ks and kq as affine functions of ty (MeshVertex)
PL_ATTRIBUTE vec2 a_pf;  // ... its p
PL_ATTRIBUTE vec4 a_lf;  // ... its light-map coordinates, affine in the photo's
PL_ATTRIBUTE vec3 a_ck;  // the cell's azimuth and second-order sag terms ku, kc, and the light map's ku
uniform vec3 u_forward;  // unit view direction
uniform vec3 u_clip_x;   // right / |right|^2: clip x = dot(P, u_clip_x), w = dot(P, u_forward)
uniform vec3 u_clip_y;   // up / |up|^2
#ifdef PL_EXACT
PL_VARYING vec3 v_ray;
#elif defined(PL_GLES3) && !defined(PL_PROBE_INTERPOLATED)
out vec3 v_tc;           // tx, ty, s: the only components interpolated per pixel
flat out vec4 v_kf;
flat out vec2 v_pf;
flat out vec2 v_ck;
#ifdef PL_LIGHT
flat out vec4 v_lf;
#endif
#else
PL_VARYING vec4 v_tc;    // tx, ty, s, ks
PL_VARYING vec2 v_row;   // p, kq
PL_VARYING vec3 v_ck;    // ku, kc, lku (the same at a cell's four vertices)
#ifdef PL_LIGHT
PL_VARYING vec4 v_ltc;
#endif
#endif
void main() {
    // fract(): u and u + 1 give the same position bit for bit (a whole turn closes exactly).
    float phi = (fract(a_pos.x) - 0.5) * 6.28318530717959;
    vec3 p = vec3(a_pos.z * sin(phi), a_pos.y, -a_pos.z * cos(phi));
    float w = dot(p, u_forward);
#ifdef PL_EXACT
    v_ray = p;
#elif defined(PL_GLES3) && !defined(PL_PROBE_INTERPOLATED)
    v_tc = a_tc.xyz;
    v_kf = a_kf;
    v_pf = a_pf;
    v_ck = a_ck.xy;
#ifdef PL_LIGHT
    v_lf = a_lf;
#endif
#else
    v_tc = a_tc;
    v_row = a_row;
    v_ck = a_ck;
#ifdef PL_LIGHT
    v_ltc = a_ltc;
#endif
#endif
    // Near plane at w = 0.01 (z >= -w): the mesh is 1 or more away, so only what is behind goes.
    gl_Position = vec4(dot(p, u_clip_x), dot(p, u_clip_y), w - 0.02, w);
}
