#version 450 core
// Perspective-correct interpolation makes v_locate the exact grid coordinates of the point the
// fragment's centre sees, so the element found here is the one a ray through the cell centre
// would meet.
flat in uint v_item;
flat in uint v_base;
flat in uint v_divisions;
flat in uint v_flags;
in vec2 v_locate;
uniform uint resolve_roles;
uniform usamplerBuffer triangle_table;
// Coincident surfaces tie in depth, and rounding would pick either. Of two facing opposite ways
// (a floor on the ceiling below, the two faces of a party wall) the one whose front faces the eye
// is the one seen: back faces are pushed `back_push` metres further along the view (reversed Z,
// so further is smaller depth). Of two facing the same way, the pass's yielding roles lose (an
// outer skin left on an inner floor loses to the floor inside): their front faces are pushed
// half as far. Perspective views: depth = near / d, with d = 1 / w; parallel views: depth falls
// by ortho_depth_per_metre per metre.
uniform float back_push;
uniform uint yielding_roles;
uniform float ortho_depth_per_metre;  // 0 for a perspective view
layout(depth_less) out float gl_FragDepth;
layout(location = 0) out uint item_id;
void main() {
  uint role = v_flags & 15u;
  bool yields = (yielding_roles & (1u << role)) != 0u;
  float push = gl_FrontFacing ? (yields ? 0.5 * back_push : 0.0) : back_push;
  float depth = gl_FragCoord.z;
  if (ortho_depth_per_metre > 0.0) {
    depth -= push * ortho_depth_per_metre;
  } else {
    float d = 1.0 / gl_FragCoord.w;
    depth *= d / (d + push);
  }
  gl_FragDepth = depth;
  if ((resolve_roles & (1u << role)) == 0u) {
    item_id = v_item;
    return;
  }
  uint du = v_divisions & 65535u;
  uint dv = v_divisions >> 16;
  if ((v_flags & 16u) == 0u) {
    uint i = min(uint(max(v_locate.x, 0.0)), du - 1u);
    uint j = min(uint(max(v_locate.y, 0.0)), dv - 1u);
    item_id = v_base + i * dv + j + 1u;
    return;
  }
  // Triangle grid of n x n: cell (i, j) holds an up triangle and, below the diagonal, a down one.
  uint n = du;
  float fa = clamp(v_locate.x, 0.0, float(n));
  float fb = clamp(v_locate.y, 0.0, float(n));
  uint i = min(uint(fa), n - 1u);
  uint j = min(uint(fb), n - 1u);
  bool down = (fa - float(i)) + (fb - float(j)) > 1.0;
  if (i + j > n - 1u) {
    j = n - 1u - i;
    down = false;
  } else if (i + j == n - 1u) {
    down = false;
  }
  item_id = texelFetch(triangle_table, int(v_base + (i * n + j) * 2u + (down ? 1u : 0u))).r + 1u;
}
