// Union with n steps of total size r along the seam (hg_sdf's fOpUnionStairs).
float stairs_union(float a, float b, float r, float n) {
  float s = r / n;
  float u = b - r;
  return min(min(a, b), 0.5 * (u + a + abs(mod(u - a + s, 2.0 * s) - s)));
}
