// Union with `steps` steps of total size r along the seam: hg_sdf's
// fOpUnionStairs, whose n makes n - 1 steps, with n = steps + 1.
float stairs_union(float a, float b, float r, float steps) {
  float s = r / (steps + 1.0);
  float u = b - r;
  return min(min(a, b), 0.5 * (u + a + abs(mod(u - a + s, 2.0 * s) - s)));
}
