// ops/stairs.glsl's stairs_union with its gradient: on each step the stair
// surface follows one operand or the other (mod has slope 1, abs flips it).
vec4 stairs_union_gradient(vec4 a, vec4 b, float r, float steps) {
  float s = r / (steps + 1.0);  // as ops/stairs.glsl
  vec4 u = b - vec4(r, 0.0, 0.0, 0.0);
  float w = mod(u.x - a.x + s, 2.0 * s) - s;
  vec4 stair = 0.5 * (u + a + (w < 0.0 ? -1.0 : 1.0) * (u - a));
  stair.x = 0.5 * (u.x + a.x + abs(w));
  vec4 nearer = b.x < a.x ? b : a;
  return stair.x < nearer.x ? stair : nearer;
}
