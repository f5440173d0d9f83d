#include "dual.h"

#include <cmath>

#include <gtest/gtest.h>

namespace sdfc::reference {
namespace {

using std::array;

const Dual x = Dual::variable(2, 0), y = Dual::variable(3, 1), z = Dual::variable(1, 2);

void expect_grad(const Dual& d, array<double, 3> g) {
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(d.grad[i], g[i]) << "component " << i;
}

TEST(Dual, VariablesAndConstants) {
  expect_grad(x, {1, 0, 0});
  expect_grad(z, {0, 0, 1});
  expect_grad(Dual(5), {0, 0, 0});
  EXPECT_EQ(Dual(5).value, 5);
}

TEST(Dual, SumDifferenceAndNegation) {
  Dual s = x + 2 * y - z;
  EXPECT_DOUBLE_EQ(s.value, 7);
  expect_grad(s, {1, 2, -1});
  Dual n = -(x - y);
  EXPECT_DOUBLE_EQ(n.value, 1);
  expect_grad(n, {-1, 1, 0});
  Dual a = x;
  a += y;
  a -= 1;
  EXPECT_DOUBLE_EQ(a.value, 4);
  expect_grad(a, {1, 1, 0});
}

TEST(Dual, ProductAndQuotientRules) {
  Dual f = x * y / (z + 1);  // at (2, 3, 1)
  EXPECT_DOUBLE_EQ(f.value, 3);
  expect_grad(f, {1.5, 1, -1.5});
  Dual g = 1 / x;
  EXPECT_DOUBLE_EQ(g.value, 0.5);
  expect_grad(g, {-0.25, 0, 0});
  Dual h = x;
  h *= x;
  h /= y;
  EXPECT_DOUBLE_EQ(h.value, 4.0 / 3);
  expect_grad(h, {4.0 / 3, -4.0 / 9, 0});
}

TEST(Dual, SqrtAndItsZero) {
  Dual r = sqrt((x + 1) * (x + 1) + (y + 1) * (y + 1));  // |(3, 4)|
  EXPECT_DOUBLE_EQ(r.value, 5);
  expect_grad(r, {0.6, 0.8, 0});
  // length of a zero vector: zero gradient, never NaN.
  Dual zero = sqrt((x - 2) * (x - 2));
  EXPECT_EQ(zero.value, 0);
  expect_grad(zero, {0, 0, 0});
}

TEST(Dual, AbsFollowsTheSign) {
  expect_grad(abs(x - 5), {-1, 0, 0});
  expect_grad(abs(x), {1, 0, 0});
  EXPECT_DOUBLE_EQ(abs(x - 5).value, 3);
}

TEST(Dual, MinMaxSelectTheBranch) {
  expect_grad(min(x, y), {1, 0, 0});
  expect_grad(max(x, y), {0, 1, 0});
  expect_grad(min(y, x), {1, 0, 0});
  EXPECT_EQ(min(x, y).value, 2);
  EXPECT_EQ(max(x, y).value, 3);
  // GLSL's min(a, b) = b < a ? b : a and max(a, b) = a < b ? b : a: ties keep a.
  Dual tie = 2 * y - 4;  // also 2
  expect_grad(min(x, tie), {1, 0, 0});
  expect_grad(max(x, tie), {1, 0, 0});
  expect_grad(min(tie, x), {0, 2, 0});
}

TEST(Dual, ComparisonsUseTheValue) {
  Dual a(1, {5, 0, 0}), b(1, {0, 7, 0});
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a < b);
  EXPECT_TRUE(a <= b);
  EXPECT_TRUE(x < y);
  EXPECT_TRUE(y > 2.5);
  EXPECT_TRUE(x >= 2);
  EXPECT_FALSE(x != 2);
}

}  // namespace
}  // namespace sdfc::reference
