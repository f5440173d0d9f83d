// Exact distance to a box with half extents b whose edges are rounded by r (r <= min(b)).
float sd_round_box(vec3 p, vec3 b, float r) {
  vec3 q = abs(p) - b + r;  // the box shrunk by r, then grown back by r
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}
