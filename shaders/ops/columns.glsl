// Union with `count` round columns of total size r along the seam (hg_sdf's
// fOpUnionColumns, whose n makes n - 1 columns: n = count + 1): in the (a, b)
// plane turned by 45°, circles repeated along the seam's diagonal. Only near
// both surfaces (a, b < r); elsewhere min.
float columns_union(float a, float b, float r, float count) {
  float n = count + 1.0;
  if (a < r && b < r) {
    float column_radius = r * sqrt(2.0) / ((n - 1.0) * 2.0 + sqrt(2.0));
    vec2 p = vec2(a + b, b - a) * sqrt(0.5);
    p.x += column_radius * sqrt(2.0) - sqrt(0.5) * r;
    if (mod(n, 2.0) == 1.0) p.y += column_radius;
    p.y -= 2.0 * column_radius * floor(p.y / (2.0 * column_radius) + 0.5);
    float result = min(length(p) - column_radius, p.x);
    return min(min(result, a), b);
  }
  return min(a, b);
}
