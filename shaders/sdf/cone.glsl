// Exact distance to a solid cone along y: base disc of radius r at y = 0, apex at (0, h, 0).
float sd_cone(vec3 p, float r, float h) {
  vec2 q = vec2(r, -h);                  // apex to the base rim, in (radial, y)
  vec2 w = vec2(length(p.xz), p.y - h);  // relative to the apex
  vec2 a = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);  // to the side
  vec2 b = w - q * vec2(clamp(w.x / q.x, 0.0, 1.0), 1.0);   // to the base
  float d = min(dot(a, a), dot(b, b));
  // Inside is below the side line and above the base (Quilez's sign(q.y) = -1 folded in).
  float s = max(w.y * q.x - w.x * q.y, q.y - w.y);
  return sqrt(d) * sign(s);
}
