// The binary operators on (distance, gradient) pairs, for the operators the
// scene uses: each picks or blends its operands' gradients as the distance
// formula in ops/ picks or blends their distances.

// ops/smooth.glsl's smooth_min with its gradient: inside the band the weight
// h moves with both operands, dh = (grad b - grad a) / 2k.
vec4 smooth_min_gradient(vec4 a, vec4 b, float k) {
  float h = smooth_weight(a.x, b.x, k);
  vec4 blended = mix(b, a, h);
  blended.x -= k * h * (1.0 - h);
  if (h > 0.0 && h < 1.0) blended.yzw += (a.x - b.x - k * (1.0 - 2.0 * h)) * (b.yzw - a.yzw) / (2.0 * k);
  return blended;
}
