// The extremes suite's cases: scenes at the edges of what 32-bit floats and
// sphere tracing handle, each with what the user must get.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace sdfc::extremes {

enum class Expect {
  Match,   // renders like the converged double-precision reference (within `bound`)
  Warn,    // compiles with a warning containing `message`; the picture is not held to a bound
  Refuse,  // does not compile; the error contains `message`
};

struct ExtremeCase {
  std::string name;   // a gtest name: letters, digits, underscores
  std::string group;  // the heading: offsets, scales, blends, ...
  std::string scene;
  Expect expect = Expect::Match;
  std::string message;        // expected warning or error (a substring)
  double bound = 0.005;       // Match: the largest share of pixels more than one pixel off
  std::string same_as;        // offsets: the case it must render like (within `bound`), shaded colour
};

std::vector<ExtremeCase> extreme_cases();

// gtest prints a case by its name.
inline void PrintTo(const ExtremeCase& c, std::ostream* os) { *os << c.name; }

}  // namespace sdfc::extremes
