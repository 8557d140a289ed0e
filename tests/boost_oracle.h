// An independent exact classifier, used only to cross-check the CGAL oracle:
// Boost.Multiprecision rationals (GMP backend) and a different derivation
// (Cramer's rule for o + t d = a + beta (b - a) + gamma (c - a)), sharing no
// code with oracle/.
#pragma once

#include <string>

#include <boost/multiprecision/gmp.hpp>

#include "geometry/ray.h"
#include "geometry/triangle.h"

namespace wtcheck::crosscheck {

using Rational = boost::multiprecision::mpq_rational;

struct BoostVerdict {
  std::string category;  // same names as oracle::to_string
  int bary_sign[3] = {0, 0, 0};  // signs of (alpha, beta, gamma), alpha = 1 - beta - gamma
  int det_sign = 0;              // sign of d . ((b - a) x (c - a))
  bool has_t = false;            // false for degenerate and parallel
  Rational t;
};

BoostVerdict classify(const Ray& ray, const Triangle& tri);

// Correctly rounded (to nearest, ties to even) conversion of a rational to float.
float to_float_nearest(const Rational& q);

}  // namespace wtcheck::crosscheck
