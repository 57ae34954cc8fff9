// view_mesh.frag.glsl: the view mesh's pixels (render/view_mesh.h): one texture fetch, its row
// corrected by a few multiply-adds (no square root), and on the pieces inside the light map's lit
// rectangle only, the light map composited over the photo.
PL_VARYING vec4 v_tc;  // tx, ty, s, ks
PL_VARYING vec2 v_row; // p, kq
uniform sampler2D u_photo;
#ifdef PL_LIGHT
PL_VARYING vec4 v_ltc;
uniform sampler2D u_light;
uniform float u_light_gain;
uniform vec3 u_light_colour;  // alpha-blend mode: the colour blended in
#endif
void main() {
    // s (1 - s): the chord's sag, 0 at the cell's columns; p (1 - p): the parabola between rows.
    vec2 k = vec2(v_tc.z - v_tc.z * v_tc.z, v_row.x - v_row.x * v_row.x);
#if defined(PL_PROBE_NO_CORRECTION)
    vec4 colour = PL_TEX(u_photo, v_tc.xy); // bench render's probe: rows off by the sag
#elif defined(PL_PROBE_NO_TEXTURE)
    vec4 colour = vec4(fract(v_tc.x), v_tc.y + v_tc.w * k.x + v_row.y * k.y, 0.5, 1.0); // probe: no fetch
#else
    vec4 colour = PL_TEX(u_photo, vec2(v_tc.x, v_tc.y + v_tc.w * k.x + v_row.y * k.y));
#endif
#ifdef PL_LIGHT
    // The light map is grey (one channel where the GPU renders to R8).
    float light = PL_TEX(u_light, vec2(v_ltc.x, v_ltc.y + dot(v_ltc.zw, k))).r;
#ifdef PL_LIGHT_ALPHA
    colour.rgb = mix(colour.rgb, u_light_colour, clamp(light * u_light_gain, 0.0, 1.0));
#else
    // photo * (1 + gain * light) in linear light, applied to the gamma-2.2 encoded photo.
    colour.rgb *= pow(1.0 + u_light_gain * light, 1.0 / 2.2);
#endif
#endif
    PL_FRAG_COLOUR = vec4(colour.rgb, 1.0);
}
