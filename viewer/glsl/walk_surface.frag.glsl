#version 450 core
// RGB: luminance for the tone curve. Alpha: the scalar the false-colour view shows and the
// cursor reads: the vertex illuminance, or (compiled with PER_ELEMENT: teaching mode's form
// factors, unshot flux) a per-element value looked up through the triangle's element. Negative
// alpha means "no data".
in vec3 v_value;
in vec3 v_position;
in float v_illuminance;
layout(location = 0) out vec4 colour;
#ifdef PER_ELEMENT
uniform int first_triangle;  // of this draw, in the mesh's triangle order
uniform usamplerBuffer triangle_element;
uniform samplerBuffer element_value;
#endif
void main() {
#ifdef PER_ELEMENT
  uint e = texelFetch(triangle_element, first_triangle + gl_PrimitiveID).r;
  float scalar = e == 0xFFFFFFFFu ? -1.0 : texelFetch(element_value, int(e)).r;
  const float back = -1.0;
#else
  float scalar = v_illuminance;
  const float back = 0.0;
#endif
  // The back of a single-sided surface gives off nothing and receives nothing.
  colour = gl_FrontFacing ? vec4(v_value, scalar) : vec4(0.0, 0.0, 0.0, back);
}
