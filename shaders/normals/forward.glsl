// Forward differences: d(p + h e_axis) - d(p), 4 evaluations, error O(h).
// Tap 0 is d(p); a loop, not unrolled, for the reason normals/central.glsl gives.
vec3 normal_forward(vec3 p, float h) {
  vec3 g = vec3(0.0);
  float at_p = 0.0;
  [[dont_unroll]] for (int i = 0; i < 4; ++i) {
    vec3 offset = vec3(0.0);
    if (i > 0) offset[i - 1] = h;
    float d = scene_distance(p + offset);
    if (i == 0)
      at_p = d;
    else
      g[i - 1] = d - at_p;
  }
  float len = length(g);
  return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}
