#version 450 core
// Item buffer: each element is drawn in its own 32-bit ID (element index + 1; 0 means nothing).
layout(location = 0) in vec3 position;  // relative to the scene origin, metres
layout(location = 1) in uint item;
uniform mat4 view_projection;
flat out uint v_item;
void main() {
  v_item = item;
  gl_Position = view_projection * vec4(position, 1.0);
}
