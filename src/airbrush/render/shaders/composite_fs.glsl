#version 330 core
// Lays a resolved, premultiplied overlay over the frame (with blending ONE, ONE_MINUS_SRC_ALPHA).
uniform sampler2D u_overlay;
out vec4 frag_color;
void main() { frag_color = texelFetch(u_overlay, ivec2(gl_FragCoord.xy), 0); }
