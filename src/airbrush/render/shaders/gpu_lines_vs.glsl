#version 330 core
// The geometry-shader line method: positions pass through in mesh coordinates.
layout(location = 0) in vec3 a_position;
out vec3 v_position;
void main() { v_position = a_position; }
