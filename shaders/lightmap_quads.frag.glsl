// lightmap_quads.frag.glsl: the paper's light texture: irradiance x diffuse light texture x
// window alpha (mullions, soft edge), looked up where the light ray crossed the window.
// Mask mode: 1 wherever a quad covers the texel centre (the rasteriser's own rule). PL_PLAIN:
// window alpha none, so the light texture's white is all there is.
PL_VARYING vec2 v_window_uv;
PL_VARYING float v_irradiance;
uniform sampler2D u_diffuse;
uniform sampler2D u_alpha;
void main() {
#ifdef PL_MASK
    PL_FRAG_COLOUR = vec4(1.0);
#elif defined(PL_PLAIN)
    // No window alpha and white diffuse light: the irradiance alone (no texture fetch per texel).
    PL_FRAG_COLOUR = vec4(vec3(v_irradiance), 1.0);
#else
    vec3 diffuse = PL_TEX(u_diffuse, v_window_uv).rgb;
    float alpha = PL_TEX(u_alpha, v_window_uv).a;
    PL_FRAG_COLOUR = vec4(diffuse * (v_irradiance * alpha), 1.0);
#endif
}
