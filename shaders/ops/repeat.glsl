// Domain repetition on one axis with period c: the seed's formula in its
// correct form, mod(x + c/2, c) - c/2, written with floor so that ties go the
// same way on every device (GLSL leaves round()'s ties open).
float repeat_axis(float x, float c) {
  return x - c * floor(x / c + 0.5);
}

// Limited repetition: n copies centred on the origin, spaced c apart.
float repeat_axis_limited(float x, float c, float n) {
  float half_span = 0.5 * (n - 1.0);
  return x - c * (clamp(floor(x / c + 0.5 + half_span), 0.0, n - 1.0) - half_span);
}
