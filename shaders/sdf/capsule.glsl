// Exact distance to a capsule along y, centred: the segment from (0, -h, 0) to (0, h, 0) grown by r.
float sd_capsule(vec3 p, float h, float r) {
  p.y -= clamp(p.y, -h, h);
  return length(p) - r;
}
