// Summary statistics of a sample of timings.
#pragma once
#include <span>

namespace sdfc::rt {

struct Summary {
  int count = 0;
  double min = 0, median = 0, p90 = 0, mean = 0, max = 0;  // all NaN when count == 0
};

// Percentiles interpolate linearly between the closest ranks (numpy's default).
Summary summarize(std::span<const double> values);

// The q-quantile (0 <= q <= 1) of `values`, same interpolation; NaN when empty.
double quantile(std::span<const double> values, double q);

}  // namespace sdfc::rt
