// Ambient occlusion from kAoSamples field samples along the normal n, at
// heights h_i = kAoDistance · i / kAoSamples: where the field grows slower
// than the height, other surfaces are near. Each sample's shortfall
// (h_i - d_i) / h_i, clamped to [0, 1], is weighted by 2^-i (nearer matters
// more); the result is 1 - their weighted mean, in [0, 1], and scales the
// ambient term. A loop, not unrolled (normals/central.glsl says why).
float ambient_occlusion(vec3 p, vec3 n) {
  float occlusion = 0.0;
  float weight = 1.0;
  float total = 0.0;
  [[dont_unroll]] for (uint i = 1u; i <= kAoSamples; ++i) {
    float h = kAoDistance * float(i) / float(kAoSamples);
    float d = scene_distance(p + n * h);
    occlusion += weight * clamp((h - d) / h, 0.0, 1.0);
    total += weight;
    weight *= 0.5;
  }
  return total > 0.0 ? 1.0 - occlusion / total : 1.0;
}
