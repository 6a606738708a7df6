#version 330 core
flat in int v_kind;
uniform vec3 u_color[6];
uniform float u_opacity[6];
out vec4 frag_color;
void main() { frag_color = vec4(u_color[v_kind], u_opacity[v_kind]); }
