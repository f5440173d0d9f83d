// Bound (1-Lipschitz; exact inside): a prism along y, centred, on an equilateral triangle with
// apothem h.x (one corner on +z, a flat side facing -z) and half height h.y.
float sd_tri_prism(vec3 p, vec2 h) {
  // The farthest of the five face planes; under the distance off the edges.
  return max(abs(p.y) - h.y, max(abs(p.x) * 0.8660254 + p.z * 0.5, -p.z) - h.x);
}
