#version 330 core
// Lit-sphere lookup, once per pixel, from the normals of the surface pass (their mean over the pixel's
// samples, read here from the multisampled target: alpha the coverage). Perspective-correct: the normal is expressed in a frame built
// around the view ray through this pixel (as Blender's workbench and three.js do), so the silhouette of any
// object, anywhere in a wide field of view, samples the rim of the map. Writes premultiplied color over the
// background. A figure whose parts have maps of their own looks up each pixel's part (one of its samples')
// in the part buffer, and that part's map among the layers.
uniform sampler2DMS u_normals;
uniform int u_samples;
uniform sampler2DArray u_maps;
const int kMaxMaps = 32;
uniform int u_parameterizations[kMaxMaps];  // per layer: 0 orthographic, 1 equal-angle, 2 equal-area
uniform bool u_per_part;
uniform usampler2D u_parts;              // part + 1 per pixel, 0 where none (u_per_part)
uniform usamplerBuffer u_layer_of_part;  // the map layer of each part (u_per_part)
uniform bool u_orthographic;
uniform mat4 u_inverse_projection;
uniform vec2 u_viewport;
uniform vec4 u_background;  // premultiplied
out vec4 frag_color;

const float kHalfPi = 1.57079632679;

vec2 to_uv(vec3 n, int parameterization) {
  if (n.z < 0.0) n = vec3(normalize(n.xy + vec2(1e-12)), 0.0);  // below the horizon: the rim
  float s = length(n.xy);
  vec2 d = n.xy;
  if (parameterization != 0 && s > 0.0) {
    float theta = atan(s, n.z);
    float r = parameterization == 1 ? theta / kHalfPi : sqrt(2.0) * sin(0.5 * theta);
    d = n.xy * (min(r, 1.0) / s);
  }
  return vec2(0.5 * (d.x + 1.0), 0.5 * (1.0 - d.y));
}

void main() {
  vec4 g = vec4(0.0);
  for (int s = 0; s < u_samples; ++s) g += texelFetch(u_normals, ivec2(gl_FragCoord.xy), s);
  g /= float(u_samples);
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
  int layer = 0;
  if (u_per_part) {
    uint part = texelFetch(u_parts, ivec2(gl_FragCoord.xy), 0).r;
    if (part > 0u) layer = int(texelFetch(u_layer_of_part, int(part) - 1).r);
  }
  vec3 color = texture(u_maps, vec3(to_uv(local, u_parameterizations[layer]), float(layer))).rgb;
  frag_color = vec4(color * coverage, coverage) + (1.0 - coverage) * u_background;
}
