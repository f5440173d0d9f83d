// Exact signed distance to the plane through the origin with unit normal n.
float sd_plane(vec3 p, vec3 n) {
  return dot(p, n);
}
