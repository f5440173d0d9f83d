// Central differences (the seed's equation 2): 6 evaluations, error O(h^2).
// A zero gradient (a crease or a centre) gives "up" rather than NaN. A loop
// that is not unrolled, so the driver inlines scene_distance() here once
// rather than six times: on the NVIDIA driver pipeline creation grows with
// every inlined copy (grid256: 22 s with eight copies in the shader).
// g[axis] = d(p + h) - d(p - h), as written out, to the bit (0 + a = a, a + -b = a - b).
vec3 normal_central(vec3 p, float h) {
  vec3 g = vec3(0.0);
  [[dont_unroll]] for (int i = 0; i < 6; ++i) {
    int axis = i >> 1;
    float side = (i & 1) == 0 ? 1.0 : -1.0;
    vec3 offset = vec3(0.0);
    offset[axis] = side * h;
    g[axis] += side * scene_distance(p + offset);
  }
  float len = length(g);
  return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}
