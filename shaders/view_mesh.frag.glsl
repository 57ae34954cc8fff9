// view_mesh.frag.glsl: the view mesh's pixels (render/view_mesh.h): one texture fetch, its
// coordinates corrected by a few multiply-adds (no square root), and on the pieces inside the light map's lit
// rectangle only, the light map composited over the photo.
#if defined(PL_GLES3) && !defined(PL_PROBE_INTERPOLATED)
// GLES 3: three interpolated components; the row terms' coefficients and the light map's
// coordinates are affine in them with per-cell constants (flat: MeshVertex), which llvmpipe does
// not interpolate per pixel.
in vec3 v_tc;       // tx, ty, s
flat in vec4 v_kf;  // ks = x + y ty, kq = z + w ty
flat in vec2 v_pf;  // p = x + y ty
flat in vec2 v_ck;  // ku, kc
#ifdef PL_LIGHT
flat in vec4 v_lf;  // light map: x + y x, z + w t (the photo's coordinates, corrected)
#endif
#else
PL_VARYING vec4 v_tc;  // tx, ty, s, ks
PL_VARYING vec2 v_row; // p, kq
PL_VARYING vec3 v_ck;  // ku, kc, lku
#ifdef PL_LIGHT
PL_VARYING vec4 v_ltc;
#endif
#endif
uniform sampler2D u_photo;
#ifdef PL_LIGHT
uniform sampler2D u_light;
uniform float u_light_gain;
uniform vec3 u_light_colour;  // alpha-blend mode: the colour blended in
#endif
void main() {
#if defined(PL_GLES3) && !defined(PL_PROBE_INTERPOLATED)
    float p = v_pf.x + v_pf.y * v_tc.y;
    vec2 kc = vec2(v_kf.x + v_kf.y * v_tc.y, v_kf.z + v_kf.w * v_tc.y);
#else
    float p = v_row.x;
    vec2 kc = vec2(v_tc.w, v_row.y);
#endif
    // k = s (1 - s), 0 at the cell's columns; p (1 - p): the parabola between rows (view_mesh.h).
    vec2 k = vec2(v_tc.z - v_tc.z * v_tc.z, p - p * p);
    // The chord's sag, to second order (g), and its azimuth error, odd in 2 s - 1 (a).
    float g = k.x + v_ck.y * k.x * k.x;
    float a = (v_tc.z + v_tc.z - 1.0) * k.x;
    float x = v_tc.x + v_ck.x * a;
#ifdef PL_NO_ROWS
    // A cylindrical panorama's v is linear in height: kq is 0 on every vertex (view_mesh.h), so
    // its row term is left out (issue 12's seventh round: 0.3-0.5 ms of a 1080p view on llvmpipe).
    float t = v_tc.y + kc.x * g;
#else
    float t = v_tc.y + dot(kc, vec2(g, k.y));
#endif
#if defined(PL_PROBE_NO_CORRECTION)
    vec4 colour = PL_TEX(u_photo, v_tc.xy); // bench render's probe: rows off by the sag
#elif defined(PL_PROBE_NO_TEXTURE)
    vec4 colour = vec4(fract(x), t, 0.5, 1.0); // probe: no fetch
#else
    vec4 colour = PL_TEX(u_photo, vec2(x, t));
#endif
#ifdef PL_LIGHT
    // The light map is grey (one channel where the GPU renders to R8).
#if defined(PL_GLES3) && !defined(PL_PROBE_INTERPOLATED)
    float light = PL_TEX(u_light, vec2(v_lf.x + v_lf.y * x, v_lf.z + v_lf.w * t)).r;
#else
#ifdef PL_NO_ROWS
    float light = PL_TEX(u_light, vec2(v_ltc.x + v_ck.z * a, v_ltc.y + v_ltc.z * g)).r;
#else
    float light = PL_TEX(u_light, vec2(v_ltc.x + v_ck.z * a, v_ltc.y + dot(v_ltc.zw, vec2(g, k.y)))).r;
#endif
#endif
#ifdef PL_LIGHT_ALPHA
    colour.rgb = mix(colour.rgb, u_light_colour, clamp(light * u_light_gain, 0.0, 1.0));
#else
    // photo * (1 + gain * light) in linear light, applied to the gamma-2.2 encoded photo.
    colour.rgb *= pow(1.0 + u_light_gain * light, 1.0 / 2.2);
#endif
#endif
    PL_FRAG_COLOUR = vec4(colour.rgb, 1.0);
}
