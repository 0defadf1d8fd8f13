#version 450 core
// Renderings of the solved mesh: each vertex carries a value (luminance in cd/m2, or illuminance
// in lux), interpolated across elements like the radiosity solution itself.
layout(location = 0) in vec3 position;  // relative to the scene origin
layout(location = 1) in vec3 value;
uniform mat4 view_projection;
out vec3 v_value;
out vec3 v_position;
void main() {
  v_value = value;
  v_position = position;
  gl_Position = view_projection * vec4(position, 1.0);
}
