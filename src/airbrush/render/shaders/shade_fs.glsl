#version 330 core
// Lit-sphere lookup, once per pixel, from the resolved normals of the surface pass (their mean over the
// pixel's covered samples, alpha the coverage). Perspective-correct: the normal is expressed in a frame built
// around the view ray through this pixel (as Blender's workbench and three.js do), so the silhouette of any
// object, anywhere in a wide field of view, samples the rim of the map. Writes premultiplied color over the
// background.
uniform sampler2D u_normals;
uniform sampler2D u_map;
uniform int u_parameterization;  // 0 orthographic, 1 equal-angle, 2 equal-area
uniform bool u_orthographic;
uniform mat4 u_inverse_projection;
uniform vec2 u_viewport;
uniform vec4 u_background;  // premultiplied
out vec4 frag_color;

const float kHalfPi = 1.57079632679;

vec2 to_uv(vec3 n) {
  if (n.z < 0.0) n = vec3(normalize(n.xy + vec2(1e-12)), 0.0);  // below the horizon: the rim
  float s = length(n.xy);
  vec2 d = n.xy;
  if (u_parameterization != 0 && s > 0.0) {
    float theta = atan(s, n.z);
    float r = u_parameterization == 1 ? theta / kHalfPi : sqrt(2.0) * sin(0.5 * theta);
    d = n.xy * (min(r, 1.0) / s);
  }
  return vec2(0.5 * (d.x + 1.0), 0.5 * (1.0 - d.y));
}

void main() {
  vec4 g = texelFetch(u_normals, ivec2(gl_FragCoord.xy), 0);
  if (g.a <= 0.0) {
    frag_color = u_background;
    return;
  }
  vec3 n = dot(g.xyz, g.xyz) > 1e-12 ? normalize(g.xyz) : vec3(0.0, 0.0, 1.0);
  vec3 v = vec3(0.0, 0.0, 1.0);
  if (!u_orthographic) {
    vec4 ray = u_inverse_projection * vec4(gl_FragCoord.xy / u_viewport * 2.0 - 1.0, -1.0, 1.0);
    v = normalize(-ray.xyz / ray.w);
  }
  vec3 x = normalize(vec3(v.z, 0.0, -v.x));
  vec3 y = cross(v, x);
  vec3 local = vec3(dot(x, n), dot(y, n), dot(v, n));
  float coverage = min(g.a, 1.0);
  frag_color = vec4(texture(u_map, to_uv(local)).rgb * coverage, coverage) + (1.0 - coverage) * u_background;
}
