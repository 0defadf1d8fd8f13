#version 450 core
// Overlays: text, legend, markers and panels. Positions arrive in clip space (the CPU puts
// pixels or projected scene points there), so 2D and depth-tested 3D marks share one shader.
layout(location = 0) in vec4 clip;
layout(location = 1) in vec4 rgba;
layout(location = 2) in vec2 uv;
out vec4 v_rgba;
out vec2 v_uv;
void main() {
  v_rgba = rgba;
  v_uv = uv;
  gl_Position = clip;
}
