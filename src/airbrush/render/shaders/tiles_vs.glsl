#version 330 core
// Rectangles of the frame for a full-screen pass that runs on some tiles alone (internal/tile_quads.h):
// corners already in clip space.
layout(location = 0) in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
