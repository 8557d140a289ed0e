#include "boost_oracle.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace wtcheck::crosscheck {
namespace {

using V = std::array<Rational, 3>;

V to_v(const Vec3f& p) { return {Rational(double(p[0])), Rational(double(p[1])), Rational(double(p[2]))}; }
V minus(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
// det[p, q, r] with p, q, r as columns.
Rational det3(const V& p, const V& q, const V& r) {
  return p[0] * (q[1] * r[2] - q[2] * r[1]) - q[0] * (p[1] * r[2] - p[2] * r[1]) +
         r[0] * (p[1] * q[2] - p[2] * q[1]);
}
int sign(const Rational& q) { return q.sign(); }

}  // namespace

float to_float_nearest(const Rational& q) {
  float f = float(q.convert_to<double>());
  if (std::isinf(f)) return f;
  auto mid = [](float a, float b) { return (Rational(double(a)) + Rational(double(b))) / 2; };
  for (;;) {
    const float lo = std::nextafter(f, -INFINITY), hi = std::nextafter(f, INFINITY);
    if (std::isfinite(lo) && q < mid(lo, f)) {
      f = lo;
    } else if (std::isfinite(hi) && q > mid(f, hi)) {
      f = hi;
    } else {
      // Ties go to the float with an even significand.
      if (std::isfinite(lo) && q == mid(lo, f) && (std::bit_cast<std::uint32_t>(f) & 1u)) return lo;
      if (std::isfinite(hi) && q == mid(f, hi) && (std::bit_cast<std::uint32_t>(f) & 1u)) return hi;
      return f;
    }
  }
}

BoostVerdict classify(const Ray& ray, const Triangle& tri) {
  BoostVerdict v;
  const V o = to_v(ray.org), d = to_v(ray.dir), a = to_v(tri[0]);
  const V e1 = minus(to_v(tri[1]), a), e2 = minus(to_v(tri[2]), a), s = minus(a, o);
  // Degenerate: the edge vectors are parallel (or zero).
  const bool degenerate = e1[1] * e2[2] - e1[2] * e2[1] == 0 && e1[2] * e2[0] - e1[0] * e2[2] == 0 &&
                          e1[0] * e2[1] - e1[1] * e2[0] == 0;
  const Rational det = det3(d, e1, e2);
  v.det_sign = sign(det);
  if (degenerate) {
    v.category = "degenerate";
    return v;
  }
  if (det == 0) {
    v.category = "parallel";
    return v;
  }
  // Cramer's rule for t d - beta e1 - gamma e2 = s.
  v.has_t = true;
  v.t = det3(s, e1, e2) / det;
  const Rational beta = -det3(d, s, e2) / det;
  const Rational gamma = -det3(d, e1, s) / det;
  const Rational alpha = 1 - beta - gamma;
  v.bary_sign[0] = sign(alpha);
  v.bary_sign[1] = sign(beta);
  v.bary_sign[2] = sign(gamma);
  if (v.bary_sign[0] < 0 || v.bary_sign[1] < 0 || v.bary_sign[2] < 0) {
    v.category = "outside";
    return v;
  }
  const bool in_range = v.t > Rational(double(ray.tnear)) &&
                        (std::isinf(ray.tfar) || v.t < Rational(double(ray.tfar)));
  if (!in_range) {
    v.category = "out_of_range";
    return v;
  }
  const int zeros = (v.bary_sign[0] == 0) + (v.bary_sign[1] == 0) + (v.bary_sign[2] == 0);
  v.category = zeros == 0 ? "interior" : zeros == 1 ? "edge" : "vertex";
  return v;
}

}  // namespace wtcheck::crosscheck
