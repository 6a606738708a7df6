#version 330 core
// The shade pass's rectangles (tiles_vs.glsl), with the view ray through each corner: the inverse
// projection of the point on the near plane, homogeneous. It is linear across the screen, so interpolated
// without perspective it is each pixel's own (shade_fs divides it out), and the pass does not multiply a
// matrix per pixel.
layout(location = 0) in vec2 a_position;
uniform mat4 u_inverse_projection;
noperspective out vec4 v_ray;
void main() {
  v_ray = u_inverse_projection * vec4(a_position, -1.0, 1.0);
  gl_Position = vec4(a_position, 0.0, 1.0);
}
