#version 450 core
// The walkthrough's surfaces: luminance (RGB, cd/m2) and illuminance (lux) per vertex,
// interpolated across elements like the radiosity solution itself. The outputs v_value and
// v_position are also what the library's glazing shader (view_glass.frag) reads.
layout(location = 0) in vec3 position;  // relative to the scene origin
layout(location = 1) in vec3 value;     // luminance, RGB cd/m2
layout(location = 2) in float illuminance;
uniform mat4 view_projection;
out vec3 v_value;
out vec3 v_position;
out float v_illuminance;
void main() {
  v_value = value;
  v_position = position;
  v_illuminance = illuminance;
  gl_Position = view_projection * vec4(position, 1.0);
}
