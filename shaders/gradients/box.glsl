// sd_box and its gradient: the box field of |p| - b, mirrored back into p's octant.
vec4 sdg_box(vec3 p, vec3 b) {
  vec4 f = box_field_gradient(abs(p) - b);
  return vec4(f.x, f.yzw * sign_or_one(p));
}
