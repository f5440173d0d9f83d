// The first operand with a carpenter's tongue along the second's surface,
// `height` high and 2·half_width wide (hg_sdf's fOpTongue). The second shape
// itself is not part of the result.
float tongue_union(float a, float b, float height, float half_width) {
  return min(a, max(a - height, abs(b) - half_width));
}
