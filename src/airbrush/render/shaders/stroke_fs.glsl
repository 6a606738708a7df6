#version 330 core
// A stroke's soft profile into its kind's layer, blended with MAX: (coverage, warm part, cool part), so a
// pixel that two triangles of a strip (or two strokes) cover keeps the stronger, never the sum.
in vec4 v_profile;
in float v_warm;
out vec4 frag_color;
void main() {
  float half_width = v_profile.y;
  float inner = half_width * (1.0 - v_profile.z);
  float a = v_profile.w * (1.0 - smoothstep(inner - 0.5, half_width + 0.5, abs(v_profile.x)));
  if (a <= 0.0) discard;
  frag_color = vec4(a, a * v_warm, a * (1.0 - v_warm), a);
}
