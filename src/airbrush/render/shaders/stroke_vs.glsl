#version 330 core
// Strokes: triangle strips built on the CPU (lines/stroke_strips.h), positions in pixels with y down.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_profile;  // across, half width, softness, opacity
layout(location = 2) in float a_warm;
layout(location = 3) in float a_one_sided;
layout(location = 4) in vec2 a_dash;  // pixels along the stroke, dash period (0: solid)
uniform vec2 u_viewport;
out vec4 v_profile;
out float v_warm;
out float v_one_sided;
out vec2 v_dash;
void main() {
  v_one_sided = a_one_sided;
  v_dash = a_dash;
  v_profile = a_profile;
  v_warm = a_warm;
  gl_Position = vec4(a_position.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_position.y / u_viewport.y * 2.0, 0.0, 1.0);
}
