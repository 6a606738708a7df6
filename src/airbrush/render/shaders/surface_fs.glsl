#version 330 core
// The surface pass writes each sample's eye-space normal (the lookup happens once per pixel, later, in
// shade_fs, which normalises the mean of a pixel's samples): with a dense mesh many triangles cover each
// pixel, and shading them all costs more than the rasterization itself.
in vec3 v_eye_normal;
out vec4 frag_normal;
void main() {
  frag_normal = vec4(gl_FrontFacing ? v_eye_normal : -v_eye_normal, 1.0);  // a back face: an open mesh's inside
}
