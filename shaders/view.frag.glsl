// view.frag.glsl: the panorama view per pixel, where the view mesh (view_mesh.vert.glsl with
// PL_EXACT) cannot carry it: the caps around the poles. Per pixel: ray -> panorama uv
// (projection.glsl) -> this tile's texel -> explicit-gradient sample, then the light map
// composited over the photo.
// Explicit gradients; the caps are drawn once per tile, each pixel belongs to exactly one tile's
// core (half-open ranges in panorama pixels), the others discard.
PL_VARYING vec3 v_ray;
uniform sampler2D u_photo;
uniform vec3 u_ray_dx;        // ray step per pixel to the right
uniform vec3 u_ray_dy;        // ray step per pixel up
uniform vec4 u_frame;         // projection (see projection.glsl)
uniform vec2 u_pano_size;     // panorama W, H in pixels
uniform vec3 u_tile_map;      // x: tile centre column; y: texture x of that centre; z: texture y - panorama y
uniform vec2 u_tile_inv_size; // 1 / tile texture size
uniform vec4 u_tile_core;     // panorama pixel range [x, y) x [z, w) this tile draws
uniform vec3 u_view_dir;      // unit view direction: the mesh's point scaled onto the image plane
#ifdef PL_LIGHT
uniform sampler2D u_light;
uniform vec4 u_light_map;     // x, y: light map W, H (whole panorama); z, w: light-map texel of texture texel 0
uniform vec4 u_light_tex;     // x, y: texture size; z: centre column of the lit range (texture x); w: gain
uniform vec3 u_light_colour;  // alpha-blend mode: the colour blended in
#endif

void main() {
    vec2 uv, uvdx, uvdy;
    // The ray at the image plane's scale (forward component 1), as u_ray_dx/dy's steps are.
    vec3 ray = v_ray / dot(v_ray, u_view_dir);
    pl_dir_to_uv_grad(ray, u_ray_dx, u_ray_dy, u_frame, uv, uvdx, uvdy);
    vec4 colour;
    vec2 p = uv * u_pano_size;
    if (p.x < u_tile_core.x || p.x >= u_tile_core.y || p.y < u_tile_core.z || p.y >= u_tile_core.w) discard;
    // Column relative to the tile centre, wrapped into [-W/2, W/2): continuous over the tile and
    // its border even where the tile holds the azimuth seam.
    float rel = p.x - u_tile_map.x;
    rel -= u_pano_size.x * floor(rel / u_pano_size.x + 0.5);
    vec2 tc = vec2(rel + u_tile_map.y, p.y + u_tile_map.z) * u_tile_inv_size;
    // Footprint in panorama texels, from the analytic gradient (continuous at the seam and under
    // discard). Near an equirectangular pole a pixel spans many columns but few rows: an isotropic
    // level would average the whole image into a grey dot, so the column footprint is capped at
    // 8 times the row footprint (8:1 anisotropy).
    vec2 gdx = uvdx * u_pano_size, gdy = uvdy * u_pano_size;
    float ufoot = max(abs(gdx.x), abs(gdy.x));
    float cap = max(8.0 * max(abs(gdx.y), abs(gdy.y)), 1.0);
    if (ufoot > cap) {
        gdx.x *= cap / ufoot;
        gdy.x *= cap / ufoot;
    }
    // Mip level at most 4 (16 texels a pixel): tiles carry 16 texels of border, so levels 0-4
    // of a tile hold the same texels as an untiled texture's and tiled == untiled everywhere.
    float foot = max(length(gdx), length(gdy));
    if (foot > 16.0) {
        gdx *= 16.0 / foot;
        gdy *= 16.0 / foot;
    }
    colour = PL_TEXGRAD(u_photo, tc, gdx * u_tile_inv_size, gdy * u_tile_inv_size);
#ifdef PL_LIGHT
    // Light-map column, wrapped to within half a turn of the lit range's centre: inside the
    // texture where light is, outside (zero margin, clamped) elsewhere.
    float lx = uv.x * u_light_map.x - u_light_map.z;
    lx -= u_light_map.x * floor((lx - u_light_tex.z) / u_light_map.x + 0.5);
    vec2 ltc = vec2(lx, uv.y * u_light_map.y - u_light_map.w) / u_light_tex.xy;
    float light = PL_TEX(u_light, ltc).r;
#ifdef PL_LIGHT_ALPHA
    colour.rgb = mix(colour.rgb, u_light_colour, clamp(light * u_light_tex.w, 0.0, 1.0));
#else
    // photo * (1 + gain * light) in linear light, applied to the gamma-2.2 encoded photo.
    colour.rgb = colour.rgb * pow(1.0 + u_light_tex.w * light, 1.0 / 2.2);
#endif
#endif
    PL_FRAG_COLOUR = vec4(colour.rgb, 1.0);
}
