// How close counts as a hit, and the step for normals and shadow-ray
// offsets: from the render settings, the pixel footprint, and what a 32-bit
// float resolves at p. Shader coordinates are camera-relative (the compiler
// shifts the scene by the camera position), so |p| is about the distance from
// the camera and these floors stay small where the picture needs detail.
#ifdef SDFC_HALF_DISTANCE
// 'precision fp16': the distance resolves what a half-precision float does; 256
// such spacings would make the normal step a quarter of the distance.
const float kFloatSpacing = 9.765625e-4;  // 2^-10: half-precision spacing in [1, 2)
const float kNormalSpacings = 64.0;
const float kHitSpacings = 4.0;  // fewer than fp32's 16: each half spacing is coarse already
#else
const float kFloatSpacing = 1.1920929e-7;  // 2^-23: float spacing in [1, 2) (ir::kFloatSpacing)
const float kNormalSpacings = 256.0;
const float kHitSpacings = 16.0;            // ir::kHitSpacings
#endif

// The angle one pixel spans (2 tan(fov / 2) / height), and the primary ray's
// hit distance once it is known (for shadow rays): set by main().
float g_pixel_angle = 0.0;
float g_hit_t = 0.0;

// A hit: d below epsilon, below kEpsilonPixels pixel footprints at distance t
// from the camera (render { epsilon_pixels }), or below what the distance's
// rounding can resolve at a point whose largest coordinate is at most `reach`
// (for a ray from ro, |ro|'s largest coordinate + t), so that far rays
// converge rather than creep. `reach` bounds |p| from above, never below.
float hit_tolerance(float reach, float t) {
  float user = kEpsilonPixels > 0.0 ? max(kEpsilon, kEpsilonPixels * g_pixel_angle * t) : kEpsilon;
  return max(user, reach * (kHitSpacings * kFloatSpacing));
}

// The largest coordinate of p: its float spacing is about reach_of(p) * kFloatSpacing.
float reach_of(vec3 p) {
  vec3 a = abs(p);
  return max(max(a.x, a.y), a.z);
}

// The normal's difference step and the shadow ray's offset at a hit at p, t
// along a primary ray: epsilon, a tenth of the pixel footprint at t, kNormalSpacings
// float spacings at p (so the differences resolve), or the hit tolerance at
// t (so a shadow ray, which hits at that tolerance, starts clear of the
// surface it leaves), whichever is largest.
float surface_delta(vec3 p, float t) {
  float footprint = t * g_pixel_angle;
  float delta = max(kNormalDelta, max(0.1 * footprint, kNormalSpacings * kFloatSpacing * reach_of(p)));
  return kEpsilonPixels > 0.0 ? max(delta, hit_tolerance(reach_of(p), t)) : delta;
}
