// ops/tongue.glsl's tongue_union with its gradient. GLSL's max(x, y) is
// x < y ? y : x and min(x, y) is y < x ? y : x: ties pick as the distance does.
vec4 tongue_union_gradient(vec4 a, vec4 b, float height, float half_width) {
  vec4 lower = a - vec4(height, 0.0, 0.0, 0.0);
  vec4 side = (b.x < 0.0 ? -b : b) - vec4(half_width, 0.0, 0.0, 0.0);
  vec4 outer = lower.x < side.x ? side : lower;
  return outer.x < a.x ? outer : a;
}
