// sd_sphere and its gradient (box_field.glsl's helpers): (distance, gradient).
vec4 sdg_sphere(vec3 p, float r) {
  return vec4(length(p) - r, unit_or_zero(p));
}
