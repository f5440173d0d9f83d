// Exact distance to a square pyramid along y: base of side w centred on the origin in the XZ
// plane, apex at (0, h w, 0). Quilez's formula for a unit base, scaled by w, plus the base he
// leaves out (his measures to the four sides only).
float sd_pyramid(vec3 p, float w, float h) {
  p /= w;
  if (p.y < 0.0) {  // below the base's plane the nearest point is on the base square
    vec2 e = max(abs(p.xz) - 0.5, 0.0);
    return w * length(vec3(e.x, p.y, e.y));
  }
  float m2 = h * h + 0.25;
  p.xz = abs(p.xz);
  p.xz = (p.z > p.x) ? p.zx : p.xz;
  p.xz -= 0.5;
  vec3 q = vec3(p.z, h * p.y - 0.5 * p.x, h * p.x + 0.5 * p.y);
  float s = max(-q.x, 0.0);
  float t = clamp((q.y - 0.5 * p.z) / (m2 + 0.25), 0.0, 1.0);
  float a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
  float b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
  float d2 = min(q.y, -q.x * m2 - q.y * 0.5) > 0.0 ? 0.0 : min(a, b);
  float sides = sqrt((d2 + q.z * q.z) / m2) * sign(q.z);
  return w * max(sides, -p.y);  // inside, the base may be nearer than the sides (the folds keep p.y)
}
