#version 450 core
// From the HDR frame's luminance to display values: exposure, the soft shoulder 1 - exp(-x) and
// the sRGB curve (the solver's tone mapping for its PNG renderings), read from a table over
// sqrt(x / tone_top) instead of evaluated per pixel.
in vec2 v_ndc;
uniform sampler2D hdr;
uniform samplerBuffer tone;  // tone_size entries: display value at x = tone_top (i / (n - 1))^2
uniform int tone_size;
uniform float tone_top;
uniform float exposure;
layout(location = 0) out vec4 colour;

float toneOf(float x) {
  float u = sqrt(clamp(x / tone_top, 0.0, 1.0)) * float(tone_size - 1);
  return texelFetch(tone, int(u + 0.5)).r;
}

void main() {
  vec3 x = max(texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * exposure, vec3(0.0));
  colour = vec4(toneOf(x.r), toneOf(x.g), toneOf(x.b), 1.0);
}
