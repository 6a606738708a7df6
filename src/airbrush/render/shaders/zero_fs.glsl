#version 330 core
// Zero, drawn over a layer's tiles (blending off) to clear those alone.
out vec4 frag_color;
void main() { frag_color = vec4(0.0); }
