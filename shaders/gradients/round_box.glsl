// sd_round_box and its gradient: the shrunk box's, the distance grown back by r.
vec4 sdg_round_box(vec3 p, vec3 b, float r) {
  vec4 f = box_field_gradient(abs(p) - b + r);
  return vec4(f.x - r, f.yzw * sign_or_one(p));
}
