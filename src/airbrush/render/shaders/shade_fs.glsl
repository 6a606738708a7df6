#version 330 core
// Lit-sphere lookup, once per pixel, from the normals of the surface pass (their mean over the pixel's
// samples, read here from the multisampled target: alpha the coverage). Perspective-correct: the normal is expressed in a frame built
// around the view ray through this pixel (as Blender's workbench and three.js do), so the silhouette of any
// object, anywhere in a wide field of view, samples the rim of the map. Writes premultiplied color over the
// background. A figure whose parts have maps of their own looks up each pixel's part (one of its samples')
// in the part buffer, and that part's map among the layers.
//
// A map is one to four layers of the array (u_map_base, u_map_layers: one layer; diffuse and specular; RGBK).
// Its color is baked in, or (u_map_per_pixel) it comes from the surface pass's color target, the mesh's
// vertex colors or texture averaged over the pixel, and is applied here by the rules of map_color.h: D * c +
// S; r*R + g*G + b*B + (1 - r - g - b)*K; a one-layer map moved to c in OKLab (lightness scaled by c's over
// the map's mean, u_map_mean_lab, hue and chroma offsets kept). The depth cue (X-Toon's second axis) reads
// the map at a blurrier level and fades toward the background by the pixel's depth across the figure.
//
// Each feature is compiled in only where the frame uses it (the renderer defines these before compiling;
// shade_variant.h): llvmpipe runs both sides of every branch under a mask, so code a uniform turns off
// still costs every pixel. SAMPLES: the sample count. PER_PART, PER_PIXEL, DEPTH_CUE, ORTHOGRAPHIC: 0 or 1.
// PARAMETERIZATION, LAYERS: every map's, where they agree, else -1 (read per map from the uniforms).
// EYE_DEPTH: 1 where the strokes read the surface's depth: a second output, each pixel's eye-space distance
// (of its first sample, +infinity where that sees no surface), read back in place of a resolve of the depth.
uniform sampler2DMS u_normals;
uniform sampler2DArray u_maps;
const int kMaxMaps = 32;
uniform int u_parameterizations[kMaxMaps];  // per map: 0 orthographic, 1 equal-angle, 2 equal-area
uniform int u_map_base[kMaxMaps];           // per map: its first layer
uniform int u_map_layers[kMaxMaps];         // per map: 0 one layer, 1 diffuse and specular, 2 RGBK
uniform bool u_map_per_pixel[kMaxMaps];     // per map: colored by the surface's color target
uniform vec3 u_map_mean_lab[kMaxMaps];      // per map: its mean color in OKLab (one layer, per pixel)
uniform vec3 u_map_mean[kMaxMaps];          // per map: its mean color, linear (the depth cue's fade)
uniform sampler2DMS u_surface_colors;       // the surface's colors, multisampled (a map per pixel)
uniform sampler2DMS u_depth;  // the surface's depth, multisampled (its first sample: the depth cue, EYE_DEPTH)
uniform vec2 u_near_far;      // the camera's clip planes (EYE_DEPTH)
uniform vec4 u_cue;         // strength, near, far, focus (a negative focus: by depth)
uniform vec2 u_cue_range;   // the eye distances of the figure's front and its depth
uniform float u_cue_max_lod;
uniform usampler2D u_parts;              // part + 1 per pixel, 0 where none (u_per_part)
uniform usamplerBuffer u_layer_of_part;  // the map layer of each part (u_per_part)
uniform mat4 u_inverse_projection;
uniform vec2 u_viewport;
noperspective in vec4 v_ray;
uniform vec4 u_background;  // premultiplied
layout(location = 0) out vec4 frag_color;
#if EYE_DEPTH
layout(location = 1) out float frag_eye_depth;
#endif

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

vec3 linear_to_oklab(vec3 c) {
  c = max(c, vec3(0.0));
  vec3 lms = mat3(0.4122214708, 0.2119034982, 0.0883024619, 0.5363325363, 0.6806995451, 0.2817188376,
                  0.0514459929, 0.1073969566, 0.6299787005) * c;
  lms = pow(lms, vec3(1.0 / 3.0));
  return mat3(0.2104542553, 1.9779984951, 0.0259040371, 0.7936177850, -2.4285922050, 0.7827717662,
              -0.0040720468, 0.4505937099, -0.8086757660) * lms;
}

vec3 oklab_to_linear(vec3 lab) {
  vec3 lms = mat3(1.0, 1.0, 1.0, 0.3963377774, -0.1055613458, -0.0894841775, 0.2158037573, -0.0638541728,
                  -1.2914855480) * lab;
  lms = lms * lms * lms;
  return max(mat3(4.0767416621, -1.2684380046, -0.0041960863, -3.3077115913, 2.6097574011, -0.7034186147,
                  0.2309699292, -0.3413193965, 1.7076147010) * lms, vec3(0.0));
}

vec3 map_color(int map, vec2 uv, float lod, vec3 c) {
  int base = u_map_base[map];
  vec3 first = textureLod(u_maps, vec3(uv, float(base)), lod).rgb;
#if !PER_PIXEL
  return first;
#else
  if (!u_map_per_pixel[map]) return first;
#if LAYERS >= 0
  const int layers = LAYERS;
#else
  int layers = u_map_layers[map];
#endif
  if (layers == 1) return first * c + textureLod(u_maps, vec3(uv, float(base + 1)), lod).rgb;
  if (layers == 2) {
    vec3 out_color = first * (1.0 - c.r - c.g - c.b);
    for (int k = 0; k < 3; ++k) out_color += c[k] * textureLod(u_maps, vec3(uv, float(base + 1 + k)), lod).rgb;
    return out_color;
  }
  // recolored_oklab (post.h): lightness scaled, chroma the target's at that lightness plus the scaled offsets
  vec3 mean = u_map_mean_lab[map], goal = linear_to_oklab(c), lab = linear_to_oklab(first);
  bool darker = goal.x <= mean.x;
  float scale = darker ? (mean.x > 1e-4 ? goal.x / mean.x : 1.0) : (mean.x < 0.9999 ? (1.0 - goal.x) / (1.0 - mean.x) : 1.0);
  float l = clamp(darker ? lab.x * scale : 1.0 - (1.0 - lab.x) * scale, 0.0, 1.0);
  vec2 ab = (lab.yz - mean.yz) * (darker ? scale : 1.0) + goal.yz * (goal.x > 1e-4 ? l / goal.x : 1.0);
  return oklab_to_linear(vec3(l, ab));
#endif
}

// The depth cue at this pixel, 0 .. strength.
float depth_cue() {
  float d = texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r;
  vec4 eye = u_inverse_projection * vec4(gl_FragCoord.xy / u_viewport * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
  float t = (-eye.z / eye.w - u_cue_range.x) / u_cue_range.y;
  if (u_cue.w >= 0.0) t = abs(t - u_cue.w);
  return u_cue.x * smoothstep(u_cue.y, max(u_cue.z, u_cue.y + 1e-4), t);
}

// The eye-space distance of window depth d (1: no surface, +infinity), as the strokes' depth raster holds it.
float eye_distance(float d) {
  if (d >= 1.0) return uintBitsToFloat(0x7f800000u);
  float z = 2.0 * d - 1.0, n = u_near_far.x, f = u_near_far.y;
#if ORTHOGRAPHIC
  return 0.5 * (z * (f - n) + (f + n));
#else
  return 2.0 * n * f / (f + n - z * (f - n));
#endif
}

void main() {
#if EYE_DEPTH
  frag_eye_depth = eye_distance(texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r);
#endif
  vec4 g = vec4(0.0);
  for (int s = 0; s < SAMPLES; ++s) g += texelFetch(u_normals, ivec2(gl_FragCoord.xy), s);
  g *= 1.0 / float(SAMPLES);
  if (g.a <= 0.0) {
    frag_color = u_background;
    return;
  }
  vec3 n = dot(g.xyz, g.xyz) > 1e-12 ? normalize(g.xyz) : vec3(0.0, 0.0, 1.0);
#if ORTHOGRAPHIC
  vec3 local = n;
#else
  vec3 v = normalize(-v_ray.xyz / v_ray.w);  // the view ray through this pixel (shade_vs.glsl)
  vec3 x = normalize(vec3(v.z, 0.0, -v.x));
  vec3 y = cross(v, x);
  vec3 local = vec3(dot(x, n), dot(y, n), dot(v, n));
#endif
  float coverage = min(g.a, 1.0);
#if PER_PART
  int map = 0;
  uint part = texelFetch(u_parts, ivec2(gl_FragCoord.xy), 0).r;
  if (part > 0u) map = int(texelFetch(u_layer_of_part, int(part) - 1).r);
#else
  const int map = 0;
#endif
  vec3 c = vec3(1.0);
#if PER_PIXEL
  if (u_map_per_pixel[map]) {
    vec4 sum = vec4(0.0);
    for (int s = 0; s < SAMPLES; ++s) sum += texelFetch(u_surface_colors, ivec2(gl_FragCoord.xy), s);
    c = sum.a > 0.0 ? sum.rgb / sum.a : vec3(1.0);
  }
#endif
#if PARAMETERIZATION >= 0
  const int parameterization = PARAMETERIZATION;
#else
  int parameterization = u_parameterizations[map];
#endif
#if DEPTH_CUE
  float cue = depth_cue();
  vec3 color = map_color(map, to_uv(local, parameterization), cue * u_cue_max_lod, c);
  vec3 toward = u_background.a > 0.0 ? u_background.rgb / u_background.a : u_map_mean[map];
  color = mix(color, toward, cue);
#else
  vec3 color = map_color(map, to_uv(local, parameterization), 0.0, c);
#endif
  frag_color = vec4(color * coverage, coverage) + (1.0 - coverage) * u_background;
}
