#version 450 core
// Glazing seen from inside: multiplies what lies behind by the pane's transmittance at the angle
// the view crosses it (a table of T against cos theta, tinted).
in vec3 v_value;
in vec3 v_position;
uniform vec3 eye;                 // relative to the scene origin
uniform float transmittance[33];  // T at cos theta = i / 32
uniform vec3 tint;
layout(location = 0) out vec4 colour;
void main() {
  vec3 n = normalize(cross(dFdx(v_position), dFdy(v_position)));
  float c = clamp(abs(dot(n, normalize(v_position - eye))), 0.0, 1.0);
  float x = c * 32.0;
  int i = min(int(x), 31);
  float t = mix(transmittance[i], transmittance[i + 1], x - float(i));
  colour = vec4(t * tint, 1.0);
}
