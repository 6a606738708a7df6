#version 330 core
// The surface pass writes each sample's eye-space normal (the lookup happens once per pixel, later, in
// shade_fs, which normalises the mean of a pixel's samples): with a dense mesh many triangles cover each
// pixel, and shading them all costs more than the rasterization itself. The second output is the sample's
// part, plus one (0: no surface), for figures whose parts have maps of their own and for picking; where no
// buffer is bound to it, it is dropped. The third is the surface's own color (vertex colors times its base
// color texture), for a look that colors its map by them. Each output beyond the normal is compiled in only
// where the frame draws it (PARTS, COLORS: 0 or 1, defined by the renderer), as are the varyings it needs.
in vec3 v_eye_normal;
layout(location = 0) out vec4 frag_normal;
#if PARTS
flat in uint v_part;
layout(location = 1) out uint frag_part;
#endif
#if COLORS
in vec4 v_color;
in vec3 v_texture;
uniform sampler2DArray u_textures;
layout(location = 2) out vec4 frag_surface_color;
#endif
void main() {
  frag_normal = vec4(gl_FrontFacing ? v_eye_normal : -v_eye_normal, 1.0);  // a back face: an open mesh's inside
#if PARTS
  frag_part = v_part + 1u;
#endif
#if COLORS
  vec3 c = v_color.rgb;
  if (v_texture.z >= 0.0) c *= texture(u_textures, v_texture).rgb;
  frag_surface_color = vec4(c, 1.0);
#endif
}
