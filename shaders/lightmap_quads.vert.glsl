// lightmap_quads.vert.glsl: highlight quads (panorama pixels, row 0 at the top) into the light
// map FBO. FBO row r holds panorama row r (texture t = v, like the photo), so y is not flipped;
// columns are offset by the wrapped border, and u_shift = -W, 0, +W fills the border columns.
PL_ATTRIBUTE vec2 a_px;
PL_ATTRIBUTE vec2 a_window_uv;
PL_ATTRIBUTE float a_irradiance;
uniform vec3 u_target; // x: panorama-space width W, y: border columns, z: height H
uniform float u_shift;
PL_VARYING vec2 v_window_uv;
PL_VARYING float v_irradiance;
void main() {
    float x = (a_px.x + u_shift + u_target.y) / (u_target.x + 2.0 * u_target.y);
    float y = a_px.y / u_target.z;
    v_window_uv = a_window_uv;
    v_irradiance = a_irradiance;
    gl_Position = vec4(x * 2.0 - 1.0, y * 2.0 - 1.0, 0.0, 1.0);
}
