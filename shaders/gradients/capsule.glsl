// sd_capsule and its gradient: away from the nearest point of the core segment.
vec4 sdg_capsule(vec3 p, float h, float r) {
  p.y -= clamp(p.y, -h, h);
  return vec4(length(p) - r, unit_or_zero(p));
}
