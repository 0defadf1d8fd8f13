#version 450 core
in vec3 v_value;
in vec3 v_position;
layout(location = 0) out vec4 colour;
// The back of a single-sided surface gives off nothing.
void main() { colour = gl_FrontFacing ? vec4(v_value, 1.0) : vec4(0.0, 0.0, 0.0, 1.0); }
