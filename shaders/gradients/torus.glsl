// sd_torus and its gradient: the distance to the core circle's nearest point,
// the radial direction in xz carrying the profile's first component.
vec4 sdg_torus(vec3 p, vec2 t) {
  float radial = length(p.xz);
  vec2 q = vec2(radial - t.x, p.y);
  vec2 g = unit_or_zero(q);
  vec2 out_xz = unit_or_zero(p.xz);
  return vec4(length(q) - t.y, g.x * out_xz.x, g.y, g.x * out_xz.y);
}
