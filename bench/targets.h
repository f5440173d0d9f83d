// The performance targets of issue 4, checked against one run's results and
// printed after the table: each with its measured value, "met" / "missed", or
// "not measured" when the run lacked the scenes, sizes or variants it needs.
#pragma once
#include <cstdio>
#include <vector>

#include "results.h"

namespace sdfc::bench {

void print_targets(std::FILE* out, const std::vector<Result>& results);

}  // namespace sdfc::bench
