// Exact distance to a hexagonal prism along y, centred: h.x the hexagon's apothem (corners on
// the x axis, flat sides facing z), h.y the half height.
float sd_hex_prism(vec3 p, vec2 h) {
  const vec3 k = vec3(-0.8660254, 0.5, 0.57735027);  // (-cos 30°, sin 30°, tan 30°)
  p = abs(p);
  p.xz -= 2.0 * min(dot(k.xy, p.xz), 0.0) * k.xy;  // fold the slanted sides onto the flat one
  vec2 d = vec2(length(p.xz - vec2(clamp(p.x, -k.z * h.x, k.z * h.x), h.x)) * sign(p.z - h.x), p.y - h.y);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}
