// sd_rounded_cylinder and its gradient: as the cylinder's, with rounded rims.
vec4 sdg_rounded_cylinder(vec3 p, float ra, float h, float rb) {
  vec3 f = box_field_gradient(vec2(length(p.xz) - ra, abs(p.y) - h));
  vec2 out_xz = unit_or_zero(p.xz);
  return vec4(f.x - rb, f.y * out_xz.x, f.z * sign_or_one(p.y), f.y * out_xz.y);
}
