// The penumbra estimate along the shadow ray from `ro` along `rd` up to
// max_t: min over the ray of kSoftness · d / t, in [0, 1] (0 where it hits a
// surface); larger kSoftness is a sharper edge. Sampling that minimum only at
// the march's points bands (rings on a floor around a lamp: where the ray
// passes an edge between two points, the phase of the points decides), so
// each step estimates the closest approach between its sphere and the
// previous one (Aaltonen's improved penumbra, in Quilez's soft-shadow
// article): the spheres' boundaries meet a distance y back along the ray, a
// radius `across` from it; and the last point is the ray's end. The same march as hard_shadow(), which it
// replaces for `shadows soft`, but never over-relaxed.
float soft_shadow(vec3 ro, vec3 rd, float max_t) {
  float t = 0.0;
  float lit = 1.0;
  float reach = reach_of(ro);
  float previous = 0.0, step_taken = 0.0;  // the last sphere's radius and the step since
  for (uint i = 0u; i < kShadowSteps; ++i) {
    float d = scene_distance(ro + rd * t);
    if (d < hit_tolerance(reach + t, g_hit_t)) return 0.0;
    if (t > 0.0) {
      float y = step_taken > 0.0 ? clamp((d * d - previous * previous + step_taken * step_taken) / (2.0 * step_taken), 0.0, step_taken) : 0.0;
      // Spheres that barely overlap (a field steeper than 1, with step_scale < 1) say nothing more.
      if (y >= d) y = 0.0;
      float across = sqrt(d * d - y * y);
      lit = min(lit, kSoftness * across / max(t - y, 1e-30));
    }
    if (t >= max_t) return lit;
    previous = d;
    // The last step lands on max_t: the minimum of d / t is often at the
    // ray's end (near the light), and where the march's last point falls
    // short of it depends on the phase of the steps — rings again.
    step_taken = min(d * kStepScale, max_t - t);
    t += step_taken;
  }
  atomicAdd(out_image.stats[kStatShadowExhausted], 1u);
  return lit;
}
