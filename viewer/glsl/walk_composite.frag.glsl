#version 450 core
// From the HDR frame's scalar to false colour: through the colour map (a table of io/images'
// colourMap), linear or log between range_min and range_max, clamped to the ends; no data is the
// library's grey hatching.
in vec2 v_ndc;
uniform sampler2D hdr;
uniform sampler2D colour_map;  // 256 x 1, colourMap(i / 255) as 8-bit sRGB
uniform int log_scale;
uniform float range_min;
uniform float range_max;
uniform int frame_height;
layout(location = 0) out vec4 colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float a = texelFetch(hdr, p, 0).a;
  if (!(a >= 0.0)) {
    int y = frame_height - 1 - p.y;  // picture rows from the top, as images.cpp hatches
    float g = (p.x + y) % 8 < 2 ? 150.0 : 200.0;
    colour = vec4(vec3(g / 255.0), 1.0);
    return;
  }
  float t = log_scale == 0 ? (a - range_min) / (range_max - range_min)
                           : log(max(a, 1e-30) / range_min) / log(range_max / range_min);
  t = clamp(t, 0.0, 1.0);
  colour = vec4(texture(colour_map, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb, 1.0);
}
