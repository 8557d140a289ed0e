// Exact rational vectors for the oracle's exact paths (CGAL's Exact_rational). Internal
// to the oracle's translation units.
#pragma once

#include <CGAL/Exact_rational.h>

#include <array>

#include "geometry/vec3.h"

namespace wtcheck::oracle {

using Q = CGAL::Exact_rational;
using V3Q = std::array<Q, 3>;

inline V3Q to_q(const Vec3f& v) { return {Q(double(v[0])), Q(double(v[1])), Q(double(v[2]))}; }
inline V3Q sub(const V3Q& a, const V3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3Q add(const V3Q& a, const V3Q& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3Q scale(const Q& s, const V3Q& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline V3Q crs(const V3Q& a, const V3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Q dt(const V3Q& a, const V3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline int sgn(const Q& q) { return int(CGAL::sign(q)); }

}  // namespace wtcheck::oracle
