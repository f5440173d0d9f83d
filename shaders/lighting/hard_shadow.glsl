// 0 when a surface lies between `ro` and distance `max_t` along `rd`, else 1.
float hard_shadow(vec3 ro, vec3 rd, float max_t) {
  float t = 0.0;
  for (uint i = 0u; i < kMaxSteps; ++i) {
    vec3 p = ro + rd * t;
    float d = scene_distance(p);
    if (d < hit_tolerance(p)) return 0.0;
    t += d * kStepScale;
    if (t >= max_t) return 1.0;
  }
  // Out of steps without reaching a surface: lit, and counted.
  atomicAdd(out_image.stats[kStatShadowExhausted], 1u);
  return 1.0;
}
