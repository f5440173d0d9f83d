// Where a shadow ray starts along the normal: twice the surface delta, clear
// of the hit tolerance it would otherwise meet at once. In half precision the
// delta is 16 hit tolerances (64 spacings against 4), and twice it lifted a
// floor point 14 units from the camera 1.75 above the floor, over the unit
// box beside it, whose shadow drew as a dash: there the ray starts twice the
// hit tolerance out (at the primary ray's hit distance, g_hit_t).
float shadow_offset(vec3 p, float h) {
#ifdef SDFC_HALF_DISTANCE
  return 2.0 * hit_tolerance(reach_of(p), g_hit_t);
#else
  return 2.0 * h;
#endif
}
