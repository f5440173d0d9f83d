// A point generic over the scalar (double or Dual), for the reference evaluator.
#pragma once
#include <cmath>

#include "dual.h"

namespace sdfc::reference {

// Unqualified calls resolve to these for double and to Dual's friends by ADL.
using std::abs;
using std::max;
using std::min;
using std::sqrt;

template <class T>
struct Point {
  T x, y, z;
};

template <class T>
T length(const Point<T>& v) {
  return sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

template <class T>
T length2(const T& x, const T& y) {
  return sqrt(x * x + y * y);
}

template <class T>
T clamp(const T& v, const T& lo, const T& hi) {
  return min(max(v, lo), hi);
}

}  // namespace sdfc::reference
