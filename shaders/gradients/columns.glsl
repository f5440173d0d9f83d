// ops/columns.glsl's columns_union with its gradient: the 45° turn and the
// repetition along the diagonal are linear in (a, b) with slope 1, so each
// piece's gradient is the operands' combined as its value is. GLSL's min(x, y)
// is y < x ? y : x: ties pick as the distance does.
vec4 columns_union_gradient(vec4 a, vec4 b, float r, float count) {
  float n = count + 1.0;  // as ops/columns.glsl
  if (a.x < r && b.x < r) {
    float column_radius = r * sqrt(2.0) / ((n - 1.0) * 2.0 + sqrt(2.0));
    vec4 px = (a + b) * sqrt(0.5);
    vec4 py = (b - a) * sqrt(0.5);
    px.x += column_radius * sqrt(2.0) - sqrt(0.5) * r;
    if (mod(n, 2.0) == 1.0) py.x += column_radius;
    py.x -= 2.0 * column_radius * floor(py.x / (2.0 * column_radius) + 0.5);
    float along = length(vec2(px.x, py.x));
    vec4 column = vec4(along - column_radius, (px.x * px.yzw + py.x * py.yzw) / max(along, 1e-30));
    vec4 result = px.x < column.x ? px : column;
    result = a.x < result.x ? a : result;
    return b.x < result.x ? b : result;
  }
  return b.x < a.x ? b : a;
}
