#version 330 core
// Lit-sphere lookup by the eye-space normal, perspective-correct: the normal is expressed in a frame built
// around the view ray through this fragment (as Blender's workbench and three.js do), so the silhouette of
// any object, anywhere in a wide field of view, samples the rim of the map.
in vec3 v_eye_position;
in vec3 v_eye_normal;
uniform sampler2D u_map;
uniform int u_parameterization;  // 0 orthographic, 1 equal-angle, 2 equal-area
uniform bool u_orthographic;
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
  vec3 n = normalize(v_eye_normal);
  if (!gl_FrontFacing) n = -n;  // the inside of an open mesh
  vec3 v = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_eye_position);
  vec3 x = normalize(vec3(v.z, 0.0, -v.x));
  vec3 y = cross(v, x);
  vec3 local = vec3(dot(x, n), dot(y, n), dot(v, n));
  frag_color = vec4(texture(u_map, to_uv(local)).rgb, 1.0);
}
