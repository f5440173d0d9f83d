// Bound (1-Lipschitz) for an axis-aligned ellipsoid with semi-axes r. Not Quilez's
// k0 (k0 - 1) / k1: its gradient is unbounded (near the centre, and far off elongated ones) and
// inside it exceeds the distance. Both terms here are 1-Lipschitz lower bounds: the unit sphere's
// distance in the space p / r scaled by the smallest semi-axis, and the distance to the
// enclosing sphere (which makes the long axes' tips exact).
float sd_ellipsoid(vec3 p, vec3 r) {
  float squashed = (length(p / r) - 1.0) * min(r.x, min(r.y, r.z));
  return max(squashed, length(p) - max(r.x, max(r.y, r.z)));
}
