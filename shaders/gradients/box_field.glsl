// The field of a box about the origin, given q = |p| - half extents per axis,
// and its gradient with respect to q: outside, the direction from the nearest
// corner, edge or face; inside, the nearest face's axis. Used by every
// box-like gradient (box, round_box, cylinder, rounded_cylinder).
vec4 box_field_gradient(vec3 q) {
  float inner = max(q.x, max(q.y, q.z));
  if (inner > 0.0) {
    vec3 outside = max(q, 0.0);
    return vec4(length(outside), normalize(outside));
  }
  return vec4(inner, q.x == inner ? vec3(1.0, 0.0, 0.0) : q.y == inner ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
}

vec3 box_field_gradient(vec2 q) {
  float inner = max(q.x, q.y);
  if (inner > 0.0) {
    vec2 outside = max(q, 0.0);
    return vec3(length(outside), normalize(outside));
  }
  return vec3(inner, q.x == inner ? vec2(1.0, 0.0) : vec2(0.0, 1.0));
}

// d|x|/dx, taking 1 at 0 (either side is a valid subgradient there).
float sign_or_one(float x) { return x < 0.0 ? -1.0 : 1.0; }
vec3 sign_or_one(vec3 x) { return vec3(sign_or_one(x.x), sign_or_one(x.y), sign_or_one(x.z)); }

// d length(v) / dv, 0 at the origin, where no direction is better than another.
vec2 unit_or_zero(vec2 v) { float l = length(v); return l > 0.0 ? v / l : vec2(0.0); }
vec3 unit_or_zero(vec3 v) { float l = length(v); return l > 0.0 ? v / l : vec3(0.0); }
