// lightmap_quads.vert.glsl: highlight quads (panorama pixels, row 0 at the top) into the light
// map FBO. FBO row r holds light-map row y0 + r (texture t grows with v, like the photo), so y is
// not flipped; FBO column c holds light-map column x0 + c, and u_shift = -W, 0, +W places the
// quads wherever the lit rectangle (or a whole turn's wrapped border) reaches past the seam.
PL_ATTRIBUTE vec2 a_px;
PL_ATTRIBUTE vec2 a_window_uv;
PL_ATTRIBUTE float a_irradiance;
uniform vec4 u_map; // x, y: light-map texel of FBO texel (0, 0); z, w: the FBO's size
uniform float u_shift;
PL_VARYING vec2 v_window_uv;
PL_VARYING float v_irradiance;
void main() {
    float x = (a_px.x + u_shift - u_map.x) / u_map.z;
    float y = (a_px.y - u_map.y) / u_map.w;
    v_window_uv = a_window_uv;
    v_irradiance = a_irradiance;
    gl_Position = vec4(x * 2.0 - 1.0, y * 2.0 - 1.0, 0.0, 1.0);
}
