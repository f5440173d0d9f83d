// Rotates a 2D vector by `angle` radians (counter-clockwise).
vec2 rotate2(vec2 v, float angle) {
  float c = cos(angle), s = sin(angle);
  return vec2(c * v.x - s * v.y, s * v.x + c * v.y);
}
