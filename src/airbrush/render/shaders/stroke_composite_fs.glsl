#version 330 core
// Lays one kind's stroke layer over the frame (blending ONE, ONE_MINUS_SRC_ALPHA): its color the blend of
// the warm and cool colors by the layer's warm and cool parts, its alpha the coverage. The second output,
// unblended, is the layer itself: each pixel read is left zero for the next layer (a pixel discarded here
// is zero already).
uniform sampler2D u_layer;
uniform vec3 u_warm_color;
uniform vec3 u_cool_color;
layout(location = 0) out vec4 frag_color;
layout(location = 1) out vec4 frag_layer_cleared;
void main() {
  vec4 l = texelFetch(u_layer, ivec2(gl_FragCoord.xy), 0);
  if (l.x <= 0.0) discard;
  float parts = l.y + l.z;
  vec3 color = parts > 0.0 ? (l.y * u_warm_color + l.z * u_cool_color) / parts : u_cool_color;
  frag_color = vec4(color * l.x, l.x);
  frag_layer_cleared = vec4(0.0);
}
