// Exact distance to a sphere of radius r at the origin.
float sd_sphere(vec3 p, float r) {
  return length(p) - r;
}
