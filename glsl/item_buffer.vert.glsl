#version 450 core
// Item buffer: each patch is drawn in its own 32-bit ID; where the pass asks for elements, the
// fragment shader resolves the element under the fragment from the patch's grid coordinates.
layout(location = 0) in vec3 position;  // relative to the scene origin, metres
layout(location = 1) in vec2 locate;    // grid coordinates of the vertex within its patch
layout(location = 2) in uint item;      // patch ID
layout(location = 3) in uint base;      // first element (quad) or table offset (triangle)
layout(location = 4) in uint divisions; // grid divisions: u | v << 16
layout(location = 5) in uint flags;     // role | 16 for a triangle grid
uniform mat4 view_projection;
flat out uint v_item;
flat out uint v_base;
flat out uint v_divisions;
flat out uint v_flags;
out vec2 v_locate;
void main() {
  v_item = item;
  v_base = base;
  v_divisions = divisions;
  v_flags = flags;
  v_locate = locate;
  gl_Position = view_projection * vec4(position, 1.0);
}
