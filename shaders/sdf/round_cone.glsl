// Exact distance to a round cone along y: spheres of radius r1 at (0, y1, 0) and r2 at
// (0, y1 + h, 0) joined by the cone tangent to both; n = (sqrt(1 - b^2), b), b = (r1 - r2) / h,
// is the unit normal of that cone's side in (radial, y).
float sd_round_cone(vec3 p, float r1, float r2, float y1, float h, vec2 n) {
  vec2 q = vec2(length(p.xz), p.y - y1);
  float k = dot(q, vec2(-n.y, n.x));  // along the side, from the bottom sphere's tangent point
  if (k < 0.0) return length(q) - r1;
  if (k > n.x * h) return length(q - vec2(0.0, h)) - r2;
  return dot(q, n) - r1;
}
