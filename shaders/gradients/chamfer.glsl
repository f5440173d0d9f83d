// ops/chamfer.glsl's chamfer_union with its gradient: the chamfer plane's is
// the operands' sum scaled as its distance is.
vec4 chamfer_union_gradient(vec4 a, vec4 b, float r) {
  vec4 nearer = b.x < a.x ? b : a;
  vec4 chamfer = (a + b - vec4(r, 0.0, 0.0, 0.0)) * sqrt(0.5);
  return chamfer.x < nearer.x ? chamfer : nearer;
}
