#version 330 core
// The stencil line method: back faces drawn as wide lines, colored warm or cool by the light.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_mvp;
uniform vec3 u_light;  // mesh coordinates
flat out int v_kind;
void main() {
  gl_Position = u_mvp * vec4(a_position, 1.0);
  v_kind = dot(a_normal, u_light) > 0.0 ? 0 : 1;
}
