// sd_link and its gradient: a torus in xy stretched along y by le.
vec4 sdg_link(vec3 p, float le, float r1, float r2) {
  vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
  vec2 profile = vec2(length(q.xy) - r1, q.z);
  vec2 g = unit_or_zero(profile);
  vec2 out_xy = unit_or_zero(q.xy);  // q.y is 0 along the straight part: no y component there
  return vec4(length(profile) - r2, g.x * out_xy.x, g.x * out_xy.y * sign_or_one(p.y), g.y);
}
