// The CPU line method: one instance per extracted edge, four corners each.
layout(location = 0) in vec2 a_corner;  // (along, side)
layout(location = 1) in vec3 a_p0;
layout(location = 2) in vec3 a_p1;
uniform int u_kind;
uniform float u_width[6];
out float v_across;
out vec4 v_center;
flat out int v_kind;
void main() {
  gl_Position = line_corner(u_mvp * vec4(a_p0, 1.0), u_mvp * vec4(a_p1, 1.0), a_corner.x, a_corner.y,
                            u_width[u_kind], v_across, v_center);
  v_kind = u_kind;
}
