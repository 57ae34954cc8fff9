// fullscreen.vert.glsl: one triangle over the whole target; v_ray is the camera ray, exact under
// linear interpolation because a pinhole ray is linear in screen position (w = 1 everywhere).
PL_ATTRIBUTE vec2 a_ndc;
uniform vec3 u_forward;  // unit view direction
uniform vec3 u_right;    // right * tan(hfov / 2)
uniform vec3 u_up;       // up * tan(vfov / 2)
PL_VARYING vec3 v_ray;
PL_VARYING vec2 v_uv;    // [0,1]^2 over the target, for the blit and the panorama-space passes
void main() {
    v_ray = u_forward + a_ndc.x * u_right + a_ndc.y * u_up;
    v_uv = a_ndc * 0.5 + 0.5;
    gl_Position = vec4(a_ndc, 0.0, 1.0);
}
