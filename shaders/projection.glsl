// projection.glsl: the panorama projections of geometry/projection.h, in GLSL ES 1.00 / 3.00.
// u = atan(x, -z) / 2pi + 0.5, v = 0 at the image's top; cylindrical rows linear in
// t = y / sqrt(x^2 + z^2) from top (v = 0) to bottom (v = 1); equirectangular rows linear in
// elevation, +90 deg at v = 0. pl_frame: x = 1 cylindrical / 0 equirectangular, y = top, z = bottom,
// w = yaw (radians): the scene-frame azimuth of the image's centre column. Directions given to and
// returned by these functions are in the scene frame.
const float PL_PI = 3.14159265358979;

// Turns v about +y so that its azimuth grows by angle a (the identity at a = 0).
vec3 pl_turn(vec3 v, float a) {
    float c = cos(a), s = sin(a);
    return vec3(v.x * c - v.z * s, v.y, v.z * c + v.x * s);
}

// uv of direction r (need not be unit) and its gradient along the per-pixel ray steps rdx, rdy.
// The gradient is analytic (not dFdx) so it is continuous across the azimuth wrap: the mip level
// never jumps at the seam, and tiles can discard without helper-pixel derivative trouble.
void pl_dir_to_uv_grad(vec3 r, vec3 rdx, vec3 rdy, vec4 pl_frame, out vec2 uv, out vec2 uvdx, out vec2 uvdy) {
    r = pl_turn(r, -pl_frame.w); // into the image's frame (a rotation: the gradients turn with it)
    rdx = pl_turn(rdx, -pl_frame.w);
    rdy = pl_turn(rdy, -pl_frame.w);
    float rho2 = r.x * r.x + r.z * r.z;
    if (rho2 < 1e-14) { // at a pole: any azimuth, but never atan(0, 0)
        r.z -= 1e-7;
        rho2 = r.x * r.x + r.z * r.z;
    }
    float rho = sqrt(rho2);
    uv.x = atan(r.x, -r.z) * (0.5 / PL_PI) + 0.5;
    vec3 gu = vec3(-r.z, 0.0, r.x) * ((0.5 / PL_PI) / rho2);
    vec3 gv;
    if (pl_frame.x > 0.5) {
        float t = r.y / rho;
        float inv_span = 1.0 / (pl_frame.y - pl_frame.z);
        uv.y = (pl_frame.y - t) * inv_span;
        gv = vec3(-t * r.x / rho2, 1.0 / rho, -t * r.z / rho2) * (-inv_span);
    } else {
        float r2 = rho2 + r.y * r.y;
        uv.y = 0.5 - atan(r.y, rho) / PL_PI;
        gv = vec3(-r.y * r.x / rho, rho, -r.y * r.z / rho) * (-1.0 / (PL_PI * r2));
    }
    uvdx = vec2(dot(gu, rdx), dot(gv, rdx));
    uvdy = vec2(dot(gu, rdy), dot(gv, rdy));
}

// Unit direction of texture coordinate uv (the inverse of the above).
vec3 pl_uv_to_dir(vec2 uv, vec4 pl_frame) {
    float phi = (uv.x - 0.5) * (2.0 * PL_PI) + pl_frame.w; // scene-frame azimuth
    vec3 horizontal = vec3(sin(phi), 0.0, -cos(phi));
    if (pl_frame.x > 0.5) {
        float t = pl_frame.y + (pl_frame.z - pl_frame.y) * uv.y;
        return normalize(horizontal + vec3(0.0, t, 0.0));
    }
    float el = (0.5 - uv.y) * PL_PI;
    return vec3(horizontal.x * cos(el), sin(el), horizontal.z * cos(el));
}
