// blit.frag.glsl: a bare textured copy, the benchmark's yardstick for the view pass.
PL_VARYING vec2 v_uv;
uniform sampler2D u_image;
void main() {
    PL_FRAG_COLOUR = PL_TEX(u_image, v_uv);
}
