// Exact distance to a cylinder along y with rounded rims: a core cylinder (radius ra, half
// height h, centred) grown by rb.
float sd_rounded_cylinder(vec3 p, float ra, float h, float rb) {
  vec2 d = vec2(length(p.xz) - ra, abs(p.y) - h);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0)) - rb;
}
