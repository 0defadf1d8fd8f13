#version 450 core
// Picking: the triangle under a pixel, as its index in the mesh's triangle order plus one.
uniform int first_triangle;
layout(location = 0) out uint triangle;
void main() { triangle = uint(first_triangle + gl_PrimitiveID) + 1u; }
