// sd_cylinder and its gradient: a 2D box field in (radius, y), turned back
// into xyz by the radial direction and p.y's sign.
vec4 sdg_cylinder(vec3 p, float r, float h) {
  vec3 f = box_field_gradient(abs(vec2(length(p.xz), p.y)) - vec2(r, h));
  vec2 out_xz = unit_or_zero(p.xz);
  return vec4(f.x, f.y * out_xz.x, f.z * sign_or_one(p.y), f.y * out_xz.y);
}
