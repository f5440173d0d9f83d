// 0 when a surface lies between `ro` and distance `max_t` along `rd`, else 1.
// Hit as the primary ray's tolerance at its hit (g_hit_t), so a shadow ray
// resolves what the picture shows.
// Over-relaxed as the primary march (relaxation.glsl).
float hard_shadow(vec3 ro, vec3 rd, float max_t) {
  float t = 0.0;
  float reach = reach_of(ro);
  Relaxation relax = start_relaxation();
  for (uint i = 0u; i < kShadowSteps; ++i) {
    float d = scene_distance(ro + rd * t);
    if (step_failed(relax, t, d * kStepScale)) continue;
    if (d < hit_tolerance(reach + t, g_hit_t)) return 0.0;
    t += next_step(relax, d * kStepScale);
    if (t >= max_t && !overshot(relax, t, max_t)) return 1.0;
  }
  // Out of steps without reaching a surface: lit, and counted.
  atomicAdd(out_image.stats[kStatShadowExhausted], 1u);
  return 1.0;
}
