// sd_infinite_cylinder and its gradient: away from the y axis.
vec4 sdg_infinite_cylinder(vec3 p, float r) {
  vec2 g = unit_or_zero(p.xz);
  return vec4(length(p.xz) - r, g.x, 0.0, g.y);
}
