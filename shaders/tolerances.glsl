// How close counts as a hit, and the step for normals and shadow-ray
// offsets: from the render settings, the pixel footprint, and what a 32-bit
// float resolves at p. Shader coordinates are camera-relative (the compiler
// shifts the scene by the camera position), so |p| is about the distance from
// the camera and these floors stay small where the picture needs detail.
const float kFloatSpacing = 1.1920929e-7;  // 2^-23: float spacing in [1, 2) (ir::kFloatSpacing)
const float kHitSpacings = 16.0;            // ir::kHitSpacings

// A hit: d below epsilon, or below what the distance's rounding can resolve
// at a point whose largest coordinate is at most `reach` (for a ray from ro,
// |ro|'s largest coordinate + t), so that far rays converge rather than creep.
// Two operations a step; `reach` bounds |p| from above, never below.
float hit_tolerance(float reach) { return max(kEpsilon, reach * (kHitSpacings * kFloatSpacing)); }

// The largest coordinate of p: its float spacing is about reach_of(p) * kFloatSpacing.
float reach_of(vec3 p) {
  vec3 a = abs(p);
  return max(max(a.x, a.y), a.z);
}

// The normal's difference step and the shadow ray's offset at a hit at p, t
// along a primary ray: epsilon, a tenth of the pixel footprint at t, or 256
// float spacings at p (so the differences resolve), whichever is largest.
float surface_delta(vec3 p, float t) {
  float footprint = t * 2.0 * kTanHalfFov / float(pc.height);
  return max(kNormalDelta, max(0.1 * footprint, 256.0 * kFloatSpacing * reach_of(p)));
}
