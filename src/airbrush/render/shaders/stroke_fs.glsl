#version 330 core
// A stroke's soft profile into its kind's layer, blended with MAX: (coverage, warm part, cool part), so a
// pixel that two triangles of a strip (or two strokes) cover keeps the stronger, never the sum.
in vec4 v_profile;
in float v_warm;
in float v_one_sided;
in vec2 v_dash;
// The look's stroke texture (x along the stroke, repeating every u_texture_period pixels of its parameter;
// y across it), on visible strokes (v_dash.y 0); compiled in only for a textured layer (TEXTURED 1, defined
// by the stroke pass: llvmpipe would fetch it for every fragment of every layer otherwise).
#if TEXTURED
uniform float u_texture_period;
uniform sampler2D u_texture;
#endif
out vec4 frag_color;
void main() {
  float half_width = v_profile.y;
  float a;
  if (v_one_sided > 0.5) {
    // Darkest on the line, fading over the full width towards the surface; a pixel of antialiasing outside.
    float across = v_profile.x, width = 2.0 * half_width;
    float fall = 1.0 - smoothstep(width * (1.0 - v_profile.z) - 0.5, width + 0.5, across);
    a = v_profile.w * (across < 0.0 ? clamp(1.0 + across, 0.0, 1.0) : fall);
  } else {
    float inner = half_width * (1.0 - v_profile.z);
    a = v_profile.w * (1.0 - smoothstep(inner - 0.5, half_width + 0.5, abs(v_profile.x)));
  }
  // Dashes: on for 60% of each period, their ends softened over a pixel.
  if (v_dash.y > 0.0) {
    float along = mod(v_dash.x, v_dash.y);
    a *= clamp(min(along, 0.6 * v_dash.y - along) + 0.5, 0.0, 1.0);
  }
#if TEXTURED
  if (v_dash.y == 0.0) {
    float across = clamp(0.5 + 0.5 * v_profile.x / max(half_width, 0.5), 0.0, 1.0);
    a *= texture(u_texture, vec2(v_dash.x / u_texture_period, across)).r;
  }
#endif
  if (a <= 0.0) discard;
  frag_color = vec4(a, a * v_warm, a * (1.0 - v_warm), a);
}
