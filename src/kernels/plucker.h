// Plucker-coordinate edge tests in the style of Kin and Choi, "Efficient
// Ray-Triangle Intersection Using Plucker Coordinates" (1995), as described by
// Jones (2000): the side of the ray against each world-space edge line. Each
// edge test is anti-commutative, so shared edges are consistent, but the three
// edge lines need not meet exactly at a vertex (Woop et al. 2013, Figure 1).
#pragma once

#include <optional>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "kernels/kernel.h"
#include "geometry/one_branch.h"

namespace wtcheck {

template <class Real>
struct PluckerRay {
  Vec3<Real> org, dir;
  Vec3<Real> moment;  // org x dir, the ray line's second Plucker vector
  Real tnear = 0, tfar = 0;
};

// Permuted inner product of the ray line with the edge line p -> q:
// dir . (p x q) + (q - p) . (org x dir). Negates exactly when p and q swap.
template <class Real>
Real plucker_side(const PluckerRay<Real>& r, const Vec3<Real>& p, const Vec3<Real>& q) {
  return dot(r.dir, cross(p, q)) + dot(q - p, r.moment);
}

// The edge tests are combined and decided by one branch; the plane's normal is made only
// for the pairs they let through.
template <class Real>
[[gnu::always_inline]] inline std::optional<KernelHit> plucker_intersect(const PluckerRay<Real>& r,
                                                                        const Triangle& tri, KernelStats&) {
  const Vec3<Real> a(tri[0]), b(tri[1]), c(tri[2]);
  // Side of the ray against each edge; opposite signs mean the ray passes outside.
  const Real sab = plucker_side(r, a, b);
  const Real sbc = plucker_side(r, b, c);
  const Real sca = plucker_side(r, c, a);
  const bool any_neg = (sab < Real(0)) | (sbc < Real(0)) | (sca < Real(0));
  const bool any_pos = (sab > Real(0)) | (sbc > Real(0)) | (sca > Real(0));
  const Real sum = sab + sbc + sca;
  if (one_branch((any_neg & any_pos) | (sum == Real(0)))) return std::nullopt;
  // Distance from the plane equation.
  const Vec3<Real> n = cross(b - a, c - a);
  const Real nd = dot(n, r.dir);
  if (nd == Real(0)) return std::nullopt;
  const Real t = dot(n, a - r.org) / nd;
  if (!(t > r.tnear && t < r.tfar)) return std::nullopt;
  // The weight of b is the side against the opposite edge c -> a, likewise for c and a.
  return KernelHit{float(t), float(sca / sum), float(sab / sum), float(sbc / sum)};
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
  static std::optional<KernelHit> intersect(const PluckerRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return plucker_intersect(r, tri, stats);
  }
};

}  // namespace wtcheck
