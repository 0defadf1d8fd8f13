#version 450 core
in vec4 v_rgba;
in vec2 v_uv;
uniform int textured;
uniform sampler2D image;
layout(location = 0) out vec4 colour;
void main() { colour = textured == 1 ? texture(image, v_uv) * v_rgba : v_rgba; }
