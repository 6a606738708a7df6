#version 330 core
// Shared by the line passes: an edge, given in clip space, becomes a screen-space quad `width` pixels wide
// (plus one pixel each side for antialiasing). `along` is 0 or 1, `side` -1 or +1; `across` returns the
// signed distance in pixels from the centre line and `center` the clip position of the centre line there,
// which the fragment shader tests against the surface's depth.
uniform mat4 u_mvp;
uniform vec2 u_viewport;

vec4 line_corner(vec4 c0, vec4 c1, float along, float side, float width, out float across, out vec4 center) {
  vec2 s0 = c0.xy / c0.w * 0.5 * u_viewport;
  vec2 s1 = c1.xy / c1.w * 0.5 * u_viewport;
  vec2 dir = s1 - s0;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float half_width = 0.5 * width + 1.0;
  vec4 c = mix(c0, c1, along);
  center = c;
  vec2 offset = nrm * side * half_width + dir * (2.0 * along - 1.0) * 0.5;
  c.xy += offset / (0.5 * u_viewport) * c.w;
  across = side * half_width;
  return c;
}
