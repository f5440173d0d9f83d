// Transcendental and rounding functions for Dual, used by the distortions and
// repetition. Found by ADL alongside dual.h's arithmetic.
#pragma once
#include <cmath>

#include "dual.h"

namespace sdfc::reference {

inline Dual sin(const Dual& a) {
  double c = std::cos(a.value);
  return {std::sin(a.value), {a.grad[0] * c, a.grad[1] * c, a.grad[2] * c}};
}

inline Dual cos(const Dual& a) {
  double s = -std::sin(a.value);
  return {std::cos(a.value), {a.grad[0] * s, a.grad[1] * s, a.grad[2] * s}};
}

// Piecewise constant: zero gradient, as the derivative almost everywhere.
inline Dual floor(const Dual& a) { return Dual(std::floor(a.value)); }

}  // namespace sdfc::reference
