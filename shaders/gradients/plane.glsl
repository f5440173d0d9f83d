// sd_plane and its gradient, the plane's normal.
vec4 sdg_plane(vec3 p, vec3 n) {
  return vec4(dot(p, n), n);
}
