// The tetrahedral estimator: sum of k d(p + h k) over the corners k of a
// tetrahedron, (1,-1,-1), (-1,-1,1), (-1,1,-1), (1,1,1). 4 evaluations, and the
// even terms cancel as in central differences (error O(h^2)); its h is along
// the diagonals, so it is scaled by 1/sqrt(3) to sample as far as the others.
// A loop, not unrolled, for the reason normals/central.glsl gives.
vec3 normal_tetrahedral(vec3 p, float h) {
  vec3 g = vec3(0.0);
  float step_along = h * 0.57735027;
  [[dont_unroll]] for (int i = 0; i < 4; ++i) {
    vec3 k = 2.0 * vec3(float(((i + 3) >> 1) & 1), float((i >> 1) & 1), float(i & 1)) - 1.0;
    g += k * scene_distance(p + k * step_along);
  }
  float len = length(g);
  return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}
