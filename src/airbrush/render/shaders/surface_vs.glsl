#version 330 core
// The surface pass: positions to clip space, smooth normals to eye space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_part;  // the vertex's part (each vertex belongs to one)
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
out vec3 v_eye_normal;
flat out uint v_part;
void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_eye_normal = u_normal_matrix * a_normal;
  v_part = a_part;
  gl_Position = u_projection * p;
}
