#version 330 core
// The surface pass: positions to clip space, smooth normals to eye space (and, where surface_fs draws them,
// the part and the surface's own color: PARTS, COLORS).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_part;  // the vertex's part (each vertex belongs to one)
// The surface's own color, where a look draws it (per face corner, else the constant attribute values):
// its color, and its base color texture's coordinates and layer (z < 0: none).
layout(location = 3) in vec4 a_color;
layout(location = 4) in vec3 a_texture;
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
out vec3 v_eye_normal;
#if PARTS
flat out uint v_part;
#endif
#if COLORS
out vec4 v_color;
out vec3 v_texture;
#endif
void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_eye_normal = u_normal_matrix * a_normal;
#if PARTS
  v_part = a_part;
#endif
#if COLORS
  v_color = a_color;
  v_texture = a_texture;
#endif
  gl_Position = u_projection * p;
}
