// Moller and Trumbore, "Fast, Minimum Storage Ray-Triangle Intersection",
// Journal of Graphics Tools 2(1), 1997: Cramer's rule with scalar triple
// products, an epsilon test on the determinant and u + v <= 1 as third edge.
#pragma once

#include <optional>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "kernels/kernel.h"

namespace wtcheck {

template <class Real>
struct MollerTrumboreRay {
  Vec3<Real> org, dir;
  Real tnear = 0, tfar = 0;
};

template <class Real>
std::optional<KernelHit> moller_trumbore_intersect(const MollerTrumboreRay<Real>& r,
                                                   const Triangle& tri, KernelStats&) {
  // The published constant.
  const Real kEpsilon = Real(0.000001);
  // Two edges sharing vertex 0.
  const Vec3<Real> v0(tri[0]);
  const Vec3<Real> edge1 = Vec3<Real>(tri[1]) - v0;
  const Vec3<Real> edge2 = Vec3<Real>(tri[2]) - v0;
  // Determinant; near zero means the ray lies in (or near) the triangle's plane.
  const Vec3<Real> pvec = cross(r.dir, edge2);
  const Real det = dot(edge1, pvec);
  if (det > -kEpsilon && det < kEpsilon) return std::nullopt;
  const Real inv_det = Real(1) / det;
  // First barycentric coordinate and its bounds.
  const Vec3<Real> tvec = r.org - v0;
  const Real u = dot(tvec, pvec) * inv_det;
  if (u < Real(0) || u > Real(1)) return std::nullopt;
  // Second barycentric coordinate; the third edge is tested as u + v <= 1.
  const Vec3<Real> qvec = cross(tvec, edge1);
  const Real v = dot(r.dir, qvec) * inv_det;
  if (v < Real(0) || u + v > Real(1)) return std::nullopt;
  // Distance; the 1997 code returns it unchecked, the harness applies the ray's open range.
  const Real t = dot(edge2, qvec) * inv_det;
  if (!(t > r.tnear && t < r.tfar)) return std::nullopt;
  return KernelHit{float(t), float(u), float(v), float(Real(1) - u - v)};
}

template <class Real>
struct MollerTrumbore {
  static MollerTrumboreRay<Real> prepare(const Ray& ray) {
    return {Vec3<Real>(ray.org), Vec3<Real>(ray.dir), Real(ray.tnear), Real(ray.tfar)};
  }
  static std::optional<KernelHit> intersect(const MollerTrumboreRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return moller_trumbore_intersect(r, tri, stats);
  }
};

}  // namespace wtcheck
