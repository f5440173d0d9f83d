// Union with a 45-degree chamfer of size r where the surfaces meet (hg_sdf).
float chamfer_union(float a, float b, float r) {
  return min(min(a, b), (a - r + b) * sqrt(0.5));
}
