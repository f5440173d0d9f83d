// A forward-mode automatic-differentiation number: a value and its gradient
// with respect to the three coordinates of the evaluation point. The reference
// evaluates the SDF in this type to get exact gradients, independent of the
// GPU's central differences.
#pragma once
#include <array>
#include <cmath>
#include <compare>

namespace sdfc::reference {

struct Dual {
  double value = 0;
  std::array<double, 3> grad{};  // d value / d (x, y, z)

  constexpr Dual() = default;
  // A constant (zero gradient); implicit so literals and IR parameters mix in.
  constexpr Dual(double v) : value(v) {}
  constexpr Dual(double v, std::array<double, 3> g) : value(v), grad(g) {}
  // The coordinate `axis` (0, 1, 2) of the point being differentiated at.
  static constexpr Dual variable(double v, int axis) {
    Dual d(v);
    d.grad[axis] = 1;
    return d;
  }

  friend constexpr Dual operator+(const Dual& a, const Dual& b) {
    return {a.value + b.value, {a.grad[0] + b.grad[0], a.grad[1] + b.grad[1], a.grad[2] + b.grad[2]}};
  }
  friend constexpr Dual operator-(const Dual& a, const Dual& b) {
    return {a.value - b.value, {a.grad[0] - b.grad[0], a.grad[1] - b.grad[1], a.grad[2] - b.grad[2]}};
  }
  friend constexpr Dual operator-(const Dual& a) { return {-a.value, {-a.grad[0], -a.grad[1], -a.grad[2]}}; }
  friend constexpr Dual operator*(const Dual& a, const Dual& b) {
    return {a.value * b.value, {a.grad[0] * b.value + a.value * b.grad[0], a.grad[1] * b.value + a.value * b.grad[1],
                                a.grad[2] * b.value + a.value * b.grad[2]}};
  }
  friend constexpr Dual operator/(const Dual& a, const Dual& b) {
    double inv = 1 / b.value, q = a.value * inv;
    return {q, {(a.grad[0] - q * b.grad[0]) * inv, (a.grad[1] - q * b.grad[1]) * inv, (a.grad[2] - q * b.grad[2]) * inv}};
  }
  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  // Comparisons look at the value only: they pick branches, as in the shader.
  friend constexpr bool operator==(const Dual& a, const Dual& b) { return a.value == b.value; }
  friend constexpr std::partial_ordering operator<=>(const Dual& a, const Dual& b) { return a.value <=> b.value; }

  // At 0 the gradient is taken as 0 rather than infinite: length(0) occurs in
  // sdBox's interior (all of max(q, 0) clamped) and must not poison it with NaN.
  friend Dual sqrt(const Dual& a) {
    double r = std::sqrt(a.value);
    double k = r > 0 ? 0.5 / r : 0;
    return {r, {a.grad[0] * k, a.grad[1] * k, a.grad[2] * k}};
  }
  friend constexpr Dual abs(const Dual& a) { return a.value < 0 ? -a : a; }
  // GLSL's definitions, so ties take the same side's gradient as the GPU would.
  friend constexpr Dual min(const Dual& a, const Dual& b) { return b.value < a.value ? b : a; }
  friend constexpr Dual max(const Dual& a, const Dual& b) { return a.value < b.value ? b : a; }
};

}  // namespace sdfc::reference
