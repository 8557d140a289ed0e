// Plucker-coordinate edge tests in the style of Kin and Choi, "Efficient
// Ray-Triangle Intersection Using Plucker Coordinates" (1995), as described by
// Jones (2000): the side of the ray against each world-space edge line. Each
// edge test is anti-commutative, so shared edges are consistent, but the three
// edge lines need not meet exactly at a vertex (Woop et al. 2013, Figure 1).
#pragma once

#include <cstddef>
#include <optional>
#include <type_traits>

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/triangle_columns.h"
#include "kernels/kernel.h"
#include "geometry/one_branch.h"

namespace wtcheck {

template <class Real>
struct PluckerRay {
  Vec3<Real> org, dir;
  Vec3<Real> moment;  // org x dir, the ray line's second Plucker vector
  Real tnear = 0, tfar = 0;
};

// Permuted inner product of the ray line (direction, moment) with the edge line p -> q:
// dir . (p x q) + (q - p) . (org x dir). Negates exactly when p and q swap. For one value
// or for lanes of them (geometry/lanes.h).
template <class T>
[[gnu::always_inline]] inline T plucker_side(const Vec3<T>& dir, const Vec3<T>& moment, const Vec3<T>& p,
                                             const Vec3<T>& q) {
  return dot(dir, cross(p, q)) + dot(q - p, moment);
}

// The combined edge test's rejection: sides of opposite signs (the ray passes outside),
// or a zero sum (no plane to meet).
template <class T>
[[gnu::always_inline]] inline auto plucker_rejects(T sab, T sbc, T sca, T sum) {
  const auto any_neg = (sab < 0) | (sbc < 0) | (sca < 0);
  const auto any_pos = (sab > 0) | (sbc > 0) | (sca > 0);
  return (any_neg & any_pos) | (sum == 0);
}

// The edge tests are combined and decided by one branch; the plane's normal is made only
// for the pairs they let through.
template <class Real>
[[gnu::always_inline]] inline std::optional<KernelHit> plucker_intersect(const PluckerRay<Real>& r,
                                                                        const Triangle& tri, KernelStats&) {
  const Vec3<Real> a(tri[0]), b(tri[1]), c(tri[2]);
  // Side of the ray against each edge; opposite signs mean the ray passes outside.
  const Real sab = plucker_side(r.dir, r.moment, a, b);
  const Real sbc = plucker_side(r.dir, r.moment, b, c);
  const Real sca = plucker_side(r.dir, r.moment, c, a);
  const Real sum = sab + sbc + sca;
  if (one_branch(bool(plucker_rejects(sab, sbc, sca, sum)))) return std::nullopt;
  // Distance from the plane equation.
  const Vec3<Real> n = cross(b - a, c - a);
  const Real nd = dot(n, r.dir);
  if (nd == Real(0)) return std::nullopt;
  const Real t = dot(n, a - r.org) / nd;
  if (!(t > r.tnear && t < r.tfar)) return std::nullopt;
  // The weight of b is the side against the opposite edge c -> a, likewise for c and a.
  return KernelHit{float(t), float(sca / sum), float(sab / sum), float(sbc / sum)};
}

// The edge tests on four triangles at once (float): bit l is set when triangle i + l is
// rejected by them.
[[gnu::always_inline]] inline unsigned plucker_rejected_lanes(const PluckerRay<float>& r, const TriangleColumns& t,
                                                             std::size_t i) {
  using lanes::F4;
  const Vec3<F4> dir = lanes::splat<F4>(r.dir), moment = lanes::splat<F4>(r.moment);
  const Vec3<F4> a = lanes::load_vertex<F4>(t, 0, i), b = lanes::load_vertex<F4>(t, 1, i),
                 c = lanes::load_vertex<F4>(t, 2, i);
  const F4 sab = plucker_side(dir, moment, a, b);
  const F4 sbc = plucker_side(dir, moment, b, c);
  const F4 sca = plucker_side(dir, moment, c, a);
  return lanes::lane_bits(plucker_rejects(sab, sbc, sca, sab + sbc + sca));
}

template <class Real>
struct Plucker {
  static PluckerRay<Real> prepare(const Ray& ray) {
    PluckerRay<Real> r;
    r.org = Vec3<Real>(ray.org);
    r.dir = Vec3<Real>(ray.dir);
    r.moment = cross(r.org, r.dir);
    r.tnear = Real(ray.tnear);
    r.tfar = Real(ray.tfar);
    return r;
  }
  static unsigned rejected_lanes(const PluckerRay<Real>& r, const TriangleColumns& t, std::size_t i)
    requires std::is_same_v<Real, float>
  {
    return plucker_rejected_lanes(r, t, i);
  }
  static std::optional<KernelHit> intersect(const PluckerRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return plucker_intersect(r, tri, stats);
  }
};

}  // namespace wtcheck
