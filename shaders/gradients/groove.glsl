// ops/groove.glsl's groove_subtract with its gradient. GLSL's max(x, y) is
// x < y ? y : x and min(x, y) is y < x ? y : x: ties pick as the distance does.
vec4 groove_subtract_gradient(vec4 a, vec4 b, float depth, float half_width) {
  vec4 deeper = a + vec4(depth, 0.0, 0.0, 0.0);
  vec4 wall = vec4(half_width, 0.0, 0.0, 0.0) - (b.x < 0.0 ? -b : b);
  vec4 inner = wall.x < deeper.x ? wall : deeper;
  return a.x < inner.x ? inner : a;
}
