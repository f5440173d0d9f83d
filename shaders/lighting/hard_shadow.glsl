// 0 when a surface lies between `ro` and distance `max_t` along `rd`, else 1.
float hard_shadow(vec3 ro, vec3 rd, float max_t) {
  float t = 0.0;
  for (uint i = 0u; i < kMaxSteps; ++i) {
    float d = scene_distance(ro + rd * t);
    if (d < kEpsilon) return 0.0;
    t += d * kStepScale;
    if (t >= max_t) return 1.0;
  }
  return 1.0;  // out of steps without reaching a surface: lit
}
