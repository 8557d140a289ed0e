// The 2D stage of the watertight kernel at P bits as the bounded exhaustive search sees
// it, and the controls that change one thing about it (verify/exhaustive.cpp): the
// kernel's own values, or values computed here with the kernel's operation order and
// only the named change (fused products, a narrow fallback).
#pragma once

// Before anything that instantiates the kernel with LowFloat<P> (see exhaustive.cpp).
#include "verify/low_precision.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <boost/multiprecision/gmp.hpp>

#include "kernels/watertight.h"
#include "verify/exhaustive_lattice.h"

namespace wtcheck::search_detail {

using lattice::I64;
using lattice::slot_p;
using lattice::slot_q;
using lattice::sgn;
using Rational = boost::multiprecision::mpq_rational;

// P-bit values are judged as integer multiples of 2^-kFixBits (exactness checked).
constexpr int kFixBits = 48;

// The 2D stage as the judge sees it. For the kernel (and strict_edges, which only
// changes the decision) the values are the kernel's own, from watertight_edges; the
// controls that change the arithmetic (fma_edges, narrow_fallback) compute them here,
// with the kernel's operation order and only the named change.

enum class EdgeArith { rounded, fused };

template <class Real>
struct EdgeTrace {
  Real x[3], y[3];  // P-bit transformed vertices
  Real z[3];        // vertex depths relative to the origin along kz (P-bit)
  Real pre[3];      // P-bit edge values U, V, W
  Real fin[3];      // after the fallback
  int wide_sign[3] = {0, 0, 0};
  bool fallback = false;
};

template <class Real>
EdgeTrace<Real> from_kernel(const WatertightEdges<Real>& e) {
  EdgeTrace<Real> t;
  t.x[0] = e.Ax, t.x[1] = e.Bx, t.x[2] = e.Cx;
  t.y[0] = e.Ay, t.y[1] = e.By, t.y[2] = e.Cy;
  t.z[0] = e.Ak[2], t.z[1] = e.Bk[2], t.z[2] = e.Ck[2];
  t.pre[0] = e.U0, t.pre[1] = e.V0, t.pre[2] = e.W0;
  t.fin[0] = e.U, t.fin[1] = e.V, t.fin[2] = e.W;
  t.fallback = e.fell_back;
  if (e.fell_back) {
    t.wide_sign[0] = sgn(e.Uw);
    t.wide_sign[1] = sgn(e.Vw);
    t.wide_sign[2] = sgn(e.Ww);
  }
  return t;
}

template <class Real, class Wide, EdgeArith Arith>
EdgeTrace<Real> control_edges(const WatertightRay<Real>& r, const Triangle& tri) {
  EdgeTrace<Real> t;
  for (int i = 0; i < 3; ++i) {
    const Vec3<Real> A = Vec3<Real>(tri[i]) - r.org;
    t.x[i] = A[r.kx] - r.Sx * A[r.kz];
    t.y[i] = A[r.ky] - r.Sy * A[r.kz];
    t.z[i] = A[r.kz];
  }
  for (int k = 0; k < 3; ++k) {
    const int p = slot_p(k), q = slot_q(k);
    if constexpr (Arith == EdgeArith::rounded) {
      t.pre[k] = t.x[p] * t.y[q] - t.y[p] * t.x[q];
    } else {
      // One product exact (Wide has >= 2P bits), the other rounded: what a fused
      // multiply-add makes of the expression.
      t.pre[k] = Real(Wide(t.x[p]) * Wide(t.y[q]) - Wide(t.y[p] * t.x[q]));
    }
    t.fin[k] = t.pre[k];
  }
  if (t.pre[0] == Real(0) || t.pre[1] == Real(0) || t.pre[2] == Real(0)) {
    t.fallback = true;
    for (int k = 0; k < 3; ++k) {
      const int p = slot_p(k), q = slot_q(k);
      const Wide w = Wide(t.x[p]) * Wide(t.y[q]) - Wide(t.y[p]) * Wide(t.x[q]);
      t.wide_sign[k] = sgn(w);
      t.fin[k] = Real(w);
    }
  }
  return t;
}

// The kernel's decision from its edge values (two-sided: a zero counts as inside), or
// the strict control's (a zero counts as outside); then det != 0 and the depth test.
template <class Real, bool Strict>
bool decide(const WatertightRay<Real>& r, const EdgeTrace<Real>& t) {
  const Real &U = t.fin[0], &V = t.fin[1], &W = t.fin[2];
  if constexpr (Strict) {
    if (!((U > Real(0) && V > Real(0) && W > Real(0)) || (U < Real(0) && V < Real(0) && W < Real(0)))) return false;
  } else {
    if ((U < Real(0) || V < Real(0) || W < Real(0)) && (U > Real(0) || V > Real(0) || W > Real(0))) return false;
  }
  const Real det = U + V + W;
  if (det == Real(0)) return false;
  const Real T = U * (r.Sz * t.z[0]) + V * (r.Sz * t.z[1]) + W * (r.Sz * t.z[2]);
  const Real sT = det < Real(0) ? -T : T;
  const Real sdet = det < Real(0) ? -det : det;
  return !(sT <= r.tnear * sdet || sT >= r.tfar * sdet);
}

// A P-bit value (as a double: exact for P <= 23 bits and float's exponent range) as an
// integer multiple of 2^-kFixBits (exact, or the grid is wrong).
inline I64 to_fixed(double d) {
  const double s = std::ldexp(d, kFixBits);
  if (!(std::fabs(s) < 0x1p62) || s != std::trunc(s))
    throw std::runtime_error("exhaustive: a P-bit value outside the judge's fixed-point range");
  return I64(s);
}

template <class Real>
Rational to_rational(const Real& x) {
  return Rational(static_cast<double>(x));  // exact, see to_fixed
}

// Round to nearest, ties to even, of a normal double (or zero) to `digits` significant
// bits, on its bit pattern: drop the low 53 - digits significand bits, carry into the
// exponent when the significand overflows.
inline double round_to_digits(double v, int digits) {
  std::uint64_t b = std::bit_cast<std::uint64_t>(v);
  const int drop = 53 - digits;
  const std::uint64_t unit = std::uint64_t(1) << drop, low = b & (unit - 1), half = unit >> 1;
  b -= low;
  if (low > half || (low == half && (b & unit))) b += unit;
  return std::bit_cast<double>(b);
}

}  // namespace wtcheck::search_detail
