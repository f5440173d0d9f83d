// Quilez's penumbra estimate: how nearly the shadow ray from `ro` along `rd`
// was blocked before max_t, min over its march of kSoftness · d / t, in
// [0, 1] (0 where it hits a surface). Larger kSoftness is a sharper edge.
// The same march as hard_shadow(), which it replaces for `shadows soft`, but
// never over-relaxed: the estimate is the minimum over the points it visits.
float soft_shadow(vec3 ro, vec3 rd, float max_t) {
  float t = 0.0;
  float lit = 1.0;
  float reach = reach_of(ro);
  for (uint i = 0u; i < kShadowSteps; ++i) {
    float d = scene_distance(ro + rd * t);
    if (d < hit_tolerance(reach + t, g_hit_t)) return 0.0;
    if (t > 0.0) lit = min(lit, kSoftness * d / t);
    t += d * kStepScale;
    if (t >= max_t) return lit;
  }
  atomicAdd(out_image.stats[kStatShadowExhausted], 1u);
  return lit;
}
