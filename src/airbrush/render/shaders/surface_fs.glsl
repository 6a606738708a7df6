#version 330 core
// The surface pass writes each sample's eye-space normal (the lookup happens once per pixel, later, in
// shade_fs): with a dense mesh many triangles cover each pixel, and shading them all costs more than the
// rasterization itself.
in vec3 v_eye_normal;
out vec4 frag_normal;
void main() {
  vec3 n = normalize(v_eye_normal);
  frag_normal = vec4(gl_FrontFacing ? n : -n, 1.0);  // a back face is the inside of an open mesh
}
