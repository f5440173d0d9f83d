// Exact distance to an infinite cylinder of radius r along the y axis.
float sd_infinite_cylinder(vec3 p, float r) {
  return length(p.xz) - r;
}
