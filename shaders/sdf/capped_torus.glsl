// Exact distance to an arc of a torus in the XZ plane, symmetric about +z: ring radius ra, tube
// radius rb; sc is the sine and cosine of half the arc's angle.
float sd_capped_torus(vec3 p, vec2 sc, float ra, float rb) {
  vec2 q = vec2(abs(p.x), p.z);
  // Past the arc's end the nearest ring point is the end: dot(q, sc) measures towards it.
  float k = (sc.y * q.x > sc.x * q.y) ? dot(q, sc) : length(q);
  // |p - nearest ring point|^2; rounding can take it just below 0.
  return sqrt(max(dot(p, p) + ra * ra - 2.0 * ra * k, 0.0)) - rb;
}
