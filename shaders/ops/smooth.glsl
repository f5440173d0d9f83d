// Polynomial smooth minimum (Quilez). The weight of `a` in the blend; k > 0.
float smooth_weight(float a, float b, float k) {
  return clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
}

// min(a, b) with the corner rounded over a band of width k. Its gradient is a
// convex combination of the operands', so it keeps their Lipschitz bound.
float smooth_min(float a, float b, float k) {
  float h = smooth_weight(a, b, k);
  return mix(b, a, h) - k * h * (1.0 - h);
}
