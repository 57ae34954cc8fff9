// view_mesh.frag.glsl: the view mesh's pixels (render/view_mesh.h): one plain texture fetch, and on
// the pieces inside the light map's lit rectangle only, the light map composited over the photo.
PL_VARYING vec2 v_tc;
uniform sampler2D u_photo;
#ifdef PL_LIGHT
PL_VARYING vec2 v_ltc;
uniform sampler2D u_light;
uniform float u_light_gain;
uniform vec3 u_light_colour;  // alpha-blend mode: the colour blended in
#endif
void main() {
    vec4 colour = PL_TEX(u_photo, v_tc);
#ifdef PL_LIGHT
    // The light map is grey (one channel where the GPU renders to R8).
    float light = PL_TEX(u_light, v_ltc).r;
#ifdef PL_LIGHT_ALPHA
    colour.rgb = mix(colour.rgb, u_light_colour, clamp(light * u_light_gain, 0.0, 1.0));
#else
    // photo * (1 + gain * light) in linear light, applied to the gamma-2.2 encoded photo.
    colour.rgb *= pow(1.0 + u_light_gain * light, 1.0 / 2.2);
#endif
#endif
    PL_FRAG_COLOUR = vec4(colour.rgb, 1.0);
}
