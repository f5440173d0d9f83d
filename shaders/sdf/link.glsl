// Exact distance to a chain link in the XY plane: straight sides of half length le along y,
// ring radius r1 (to the middle of the tube), tube radius r2.
float sd_link(vec3 p, float le, float r1, float r2) {
  vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
  return length(vec2(length(q.xy) - r1, q.z)) - r2;
}
