// The oracle's exact determinant signs (oracle/exact_det.h) against exact rationals
// (Boost.Multiprecision over GMP), on inputs built to be zero or within an ulp of zero,
// where the double filter cannot decide and the expansion does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "oracle/exact_det.h"
#include "verify/rational_det.h"

namespace wtcheck {
namespace {

namespace ed = oracle::exact_det;

// A float of random sign, significand and exponent in [lo, hi], as the oracle's inputs are.
struct Inputs {
  std::mt19937_64 rng{20261218};
  double fl(int lo, int hi) {
    std::uniform_int_distribution<int> e(lo, hi);
    std::uniform_int_distribution<std::uint32_t> m(0x800000u, 0xffffffu);
    const double v = std::ldexp(double(m(rng)), e(rng) - 23);
    return rng() & 1 ? -v : v;
  }
  // A difference of two floats, exact in double (as a vertex minus the origin is).
  double diff(int lo, int hi) { return double(float(fl(lo, hi))) - double(float(fl(lo, hi))); }
  double nudge(double x) { return rng() & 1 ? std::nextafter(x, INFINITY) : std::nextafter(x, -INFINITY); }
};

TEST(ExactDet, Det3SignIsExactOnDegenerateAndNearDegenerateInputs) {
  Inputs in;
  int zeros = 0, near = 0, double_wrong = 0, checked = 0;
  for (int it = 0; it < 200000; ++it) {
    // Wide exponents (the expansion), a moderate spread and a narrow one (128-bit integers).
    const int lo = it % 3 == 0 ? -149 : it % 3 == 1 ? -20 : -4, hi = it % 3 == 0 ? 127 : it % 3 == 1 ? 20 : 4;
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; ++k) {
      b[k] = in.diff(lo, hi);
      c[k] = in.fl(lo, hi);
    }
    const int kind = it % 4;
    for (int k = 0; k < 3; ++k) {
      if (kind == 0) a[k] = b[k];                      // a repeated row: exactly zero
      else if (kind == 1) a[k] = std::ldexp(c[k], 3);  // a row times a power of two: zero
      else if (kind == 2) a[k] = b[k] + c[k];          // the sum of the others, rounded: near zero
      else a[k] = in.diff(lo, hi);                     // general
    }
    if (kind < 2 && (it / 4) % 2 == 1) a[it % 3] = in.nudge(a[it % 3]);  // one ulp off zero
    bool in_range = true;
    for (int k = 0; k < 3; ++k) in_range = in_range && ed::in_range(a[k]) && ed::in_range(b[k]) && ed::in_range(c[k]);
    const std::optional<int> s = ed::det3(a, b, c);
    ASSERT_EQ(s.has_value(), in_range);
    if (!s) continue;
    const Rational exact = rational_det3(a, b, c);
    ASSERT_EQ(*s, rational_sign(exact)) << "iteration " << it;
    ++checked;
    zeros += exact == 0;
    near += kind < 2 && exact != 0;
    // The plain double determinant, for contrast: the inputs must be hard for it.
    double plain = 0.0;
    for (int i = 0; i < 3; ++i) plain += a[i] * (b[(i + 1) % 3] * c[(i + 2) % 3] - b[(i + 2) % 3] * c[(i + 1) % 3]);
    double_wrong += (plain > 0 ? 1 : plain < 0 ? -1 : 0) != rational_sign(exact);
  }
  EXPECT_GT(checked, 150000);
  EXPECT_GT(zeros, 40000);
  EXPECT_GT(near, 20000);
  EXPECT_GT(double_wrong, 1000);  // the filter is needed, and so is the expansion
}

TEST(ExactDet, Cross2AndDot2SignsAreExact) {
  Inputs in;
  int zeros = 0, double_wrong = 0;
  for (int it = 0; it < 200000; ++it) {
    const int w = it % 8 < 4 ? 180 : 10;  // wide (the expansion) or narrow (128-bit integers)
    const double x = in.fl(-w, w), y = in.fl(-w, w);
    double ax = x, ay = in.fl(-w, w), bx = ay, by = y;  // ax by - ay bx = x y - ay^2
    if (it % 2 == 0) ay = bx = x, by = x;                   // equal products: zero
    if (it % 4 == 2) ax = x, by = y, ay = in.nudge(x), bx = x * y / ay;  // within rounding of zero
    if (!(ed::in_range(ax) && ed::in_range(ay) && ed::in_range(bx) && ed::in_range(by))) continue;
    const Rational cross = Rational(ax) * Rational(by) - Rational(ay) * Rational(bx);
    const Rational dot = Rational(ax) * Rational(bx) + Rational(ay) * Rational(by);
    ASSERT_EQ(ed::cross2(ax, ay, bx, by).value(), rational_sign(cross)) << it;
    ASSERT_EQ(ed::dot2(ax, ay, bx, by).value(), rational_sign(dot)) << it;
    zeros += cross == 0;
    const double plain = ax * by - ay * bx;
    double_wrong += (plain > 0 ? 1 : plain < 0 ? -1 : 0) != rational_sign(cross);
  }
  EXPECT_GE(zeros, 50000);
  EXPECT_GT(double_wrong, 100);
}

// Zeros among the inputs take no part in their common scale: a zero's exponents are out
// of reach, and its integer is 0. Narrow inputs (the 128-bit integers) with one to nine
// zeros, among them rows that are zero and a determinant that is zero by them alone.
TEST(ExactDet, ZeroInputsTakeNoPartInTheScale) {
  Inputs in;
  int zeros = 0, nonzero = 0;
  for (int it = 0; it < 100000; ++it) {
    double m[9];
    for (double& x : m) x = in.diff(-6, 6);
    const int zeroed = 1 + it % 9;
    for (int z = 0; z < zeroed; ++z) m[(it / 9 + 4 * z) % 9] = 0.0;
    if (it % 5 == 0)
      for (int k = 0; k < 3; ++k) m[k] = m[3 + k];  // a repeated row among the zeros
    const double a[3] = {m[0], m[1], m[2]}, b[3] = {m[3], m[4], m[5]}, c[3] = {m[6], m[7], m[8]};
    const int exact = rational_sign(rational_det3(a, b, c));
    ASSERT_EQ(ed::det3(a, b, c).value(), exact) << "iteration " << it;
    ASSERT_EQ(ed::cross2(m[0], m[1], m[3], m[4]).value(),
              rational_sign(Rational(m[0]) * Rational(m[4]) - Rational(m[1]) * Rational(m[3])))
        << "iteration " << it;
    zeros += exact == 0;
    nonzero += exact != 0;
  }
  EXPECT_GT(zeros, 30000);
  EXPECT_GT(nonzero, 30000);
}

// Parallel vectors, exactly: a float direction times a float (each product exact in
// double), with zeros among the components, is parallel; one ulp off in one or two
// components, or two of the cross product's components zero but not the third, is not.
TEST(ExactDet, ParallelIsExactCrossProductZero) {
  Inputs in;
  int parallel = 0, not_parallel = 0;
  for (int it = 0; it < 100000; ++it) {
    double d[3], p[3];
    for (int k = 0; k < 3; ++k) d[k] = double(float(in.fl(-20, 20)));
    if (it % 3 == 0) d[it % 9 / 3] = 0.0;
    const double s = double(float(in.fl(-10, 10)));  // a float: d[k] * s is exact in double
    for (int k = 0; k < 3; ++k) p[k] = d[k] * s;
    // One ulp off (a zero component becomes 1: a nudged zero is out of range).
    const auto off = [&](double x) { return x == 0.0 ? 1.0 : in.nudge(x); };
    const int kind = it % 4;
    if (kind == 1) p[it % 3] = off(p[it % 3]);
    if (kind == 2) p[it % 3] += d[it % 3] == 0.0 ? 1.0 : 0.0;  // off the line where d is 0
    if (kind == 3) p[(it + 1) % 3] = off(p[(it + 1) % 3]), p[(it + 2) % 3] = off(p[(it + 2) % 3]);
    Rational c[3];
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      c[i] = Rational(d[j]) * Rational(p[k]) - Rational(d[k]) * Rational(p[j]);
    }
    const bool exact = c[0] == 0 && c[1] == 0 && c[2] == 0;
    ASSERT_EQ(ed::parallel(d, p).value(), exact) << "iteration " << it;
    parallel += exact;
    not_parallel += !exact;
  }
  EXPECT_GT(parallel, 30000);
  EXPECT_GT(not_parallel, 30000);
  // Two components of the cross product zero, the third not: (0, 0, 1) x (1, 0, 5).
  const double z[3] = {0, 0, 1}, q[3] = {1, 0, 5};
  EXPECT_FALSE(ed::parallel(z, q).value());
  const double zero[3] = {0, 0, 0};
  EXPECT_TRUE(ed::parallel(z, zero).value());
}

TEST(ExactDet, OutsideTheRangeItDeclines) {
  const double one[3] = {1, 0, 0}, two[3] = {0, 1, 0};
  for (double bad : {0x1p-201, 0x1p201, double(INFINITY), double(NAN), 0x1p-1074}) {
    const double c[3] = {0, 0, bad};
    EXPECT_FALSE(ed::det3(one, two, c).has_value()) << bad;
    EXPECT_FALSE(ed::cross2(1, bad, 1, 1).has_value()) << bad;
  }
  const double edge[3] = {0, 0, 0x1p-200}, top[3] = {0, 0, 0x1p200};
  EXPECT_EQ(ed::det3(one, two, edge), 1);
  EXPECT_EQ(ed::det3(one, two, top), 1);
}

}  // namespace
}  // namespace wtcheck
