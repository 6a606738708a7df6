#version 330 core
// A soft line: full opacity near the centre, falling off smoothly to nothing at the edge; `softness` widens
// the falloff from a one-pixel antialiased edge (0) to the whole half width (1).
//
// Hidden-line removal tests the line's centre, not this fragment: the centre's depth against the farthest
// surface depth at the centre's pixel and its four neighbours, with a tolerance. A quad's inner half lies over surface that is
// nearer than the edge (the surface curves towards the viewer inside a silhouette), so a per-fragment depth
// test would cut every silhouette line in half.
in float v_across;
in vec4 v_center;
flat in int v_kind;
uniform vec3 u_color[6];
uniform float u_width[6];
uniform float u_opacity[6];
uniform float u_softness[6];
uniform sampler2D u_depth;
uniform vec2 u_near_far;
uniform bool u_orthographic;
uniform float u_depth_tolerance;  // eye-space units
out vec4 frag_color;

float eye_depth(float window_z) {
  float n = u_near_far.x, f = u_near_far.y;
  float z = 2.0 * window_z - 1.0;
  return u_orthographic ? 0.5 * (z * (f - n) + (f + n)) : 2.0 * n * f / (f + n - z * (f - n));
}

void main() {
  vec3 ndc = v_center.xyz / v_center.w;
  ivec2 size = textureSize(u_depth, 0);
  ivec2 pixel = ivec2((ndc.xy * 0.5 + 0.5) * vec2(size));
  ivec2 hi = size - 1;
  float surface = texelFetch(u_depth, clamp(pixel, ivec2(0), hi), 0).r;
  surface = max(surface, texelFetch(u_depth, clamp(pixel + ivec2(1, 0), ivec2(0), hi), 0).r);
  surface = max(surface, texelFetch(u_depth, clamp(pixel - ivec2(1, 0), ivec2(0), hi), 0).r);
  surface = max(surface, texelFetch(u_depth, clamp(pixel + ivec2(0, 1), ivec2(0), hi), 0).r);
  surface = max(surface, texelFetch(u_depth, clamp(pixel - ivec2(0, 1), ivec2(0), hi), 0).r);
  if (eye_depth(ndc.z * 0.5 + 0.5) > eye_depth(surface) + u_depth_tolerance) discard;

  float half_width = 0.5 * u_width[v_kind];
  float inner = half_width * (1.0 - u_softness[v_kind]);
  float a = u_opacity[v_kind] * (1.0 - smoothstep(inner - 0.5, half_width + 0.5, abs(v_across)));
  if (a <= 0.0) discard;
  frag_color = vec4(u_color[v_kind], a);
}
