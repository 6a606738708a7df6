#version 330 core
// Shows the frame (linear, premultiplied) in a plain 8-bit window: composite over the window's background
// and encode to sRGB, as the PNG writer does.
in vec2 v_uv;
uniform sampler2D u_frame;
uniform vec3 u_background;  // linear
out vec4 frag_color;
vec3 to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  vec4 p = texture(u_frame, v_uv);
  frag_color = vec4(to_srgb(p.rgb + (1.0 - p.a) * u_background), 1.0);
}
