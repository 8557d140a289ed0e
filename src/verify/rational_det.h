// The exact 3x3 determinant of rows of doubles in GMP rationals (mpq_set_d converts a
// double exactly): the reference the oracle's own exact signs are checked against.
#pragma once

#include <boost/multiprecision/gmp.hpp>

namespace wtcheck {

using Rational = boost::multiprecision::mpq_rational;

inline int rational_sign(const Rational& q) { return q > 0 ? 1 : q < 0 ? -1 : 0; }

// det[a, b, c] = sum_i a_i (b_j c_k - b_k c_j), j = i + 1, k = i + 2 (mod 3).
inline Rational rational_det3(const double a[3], const double b[3], const double c[3]) {
  Rational v = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    v += Rational(a[i]) * (Rational(b[j]) * Rational(c[k]) - Rational(b[k]) * Rational(c[j]));
  }
  return v;
}

}  // namespace wtcheck
