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

template <class T>
Point<T> operator+(const Point<T>& a, const Point<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Point<T> operator-(const Point<T>& a, const Point<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
Point<T> operator*(const T& s, const Point<T>& v) {
  return {s * v.x, s * v.y, s * v.z};
}
template <class T>
T dot(const Point<T>& a, const Point<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
Point<T> cross(const Point<T>& a, const Point<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// GLSL's sign: -1, 0 or 1, a constant (zero gradient, as almost everywhere).
template <class T>
T sign(const T& v) {
  return T(v > T(0) ? 1.0 : v < T(0) ? -1.0 : 0.0);
}

}  // namespace sdfc::reference
