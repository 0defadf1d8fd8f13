#version 450 core
// The sky above the horizon and the virtual ground below it, from an equirectangular table of
// luminance over all directions (scene frame, +Y up). `sky_alpha` marks the sky's pixels: the
// viewer sets -1 (no surface there, so no illuminance to read or show in false colour).
in vec2 v_ndc;
uniform mat4 inverse_view_projection;
uniform sampler2D sky;
uniform float sky_alpha;  // 0 unless set
layout(location = 0) out vec4 colour;
void main() {
  vec4 far = inverse_view_projection * vec4(v_ndc, 0.5, 1.0);
  vec4 near = inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
  float u = atan(d.x, -d.z) / 6.28318530718 + 0.5;
  float v = asin(clamp(d.y, -1.0, 1.0)) / 3.14159265359 + 0.5;
  colour = vec4(texture(sky, vec2(u, v)).rgb, sky_alpha);
}
