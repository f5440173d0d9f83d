// The first operand with a carpenter's groove cut along the second's surface,
// `depth` deep and 2·half_width wide (hg_sdf's fOpGroove). The second shape
// itself is not part of the result.
float groove_subtract(float a, float b, float depth, float half_width) {
  return max(a, min(a + depth, half_width - abs(b)));
}
