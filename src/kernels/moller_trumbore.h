// Moller and Trumbore, "Fast, Minimum Storage Ray-Triangle Intersection",
// Journal of Graphics Tools 2(1), 1997: Cramer's rule with scalar triple
// products, an epsilon test on the determinant and u + v <= 1 as third edge.
#pragma once

#include <cstddef>
#include <optional>
#include <type_traits>

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/triangle_columns.h"
#include "kernels/kernel.h"

namespace wtcheck {

template <class Real>
struct MollerTrumboreRay {
  Vec3<Real> org, dir;
  Real tnear = 0, tfar = 0;
};

// The published constant.
template <class Real>
Real moller_trumbore_epsilon() {
  return Real(0.000001);
}

// The tests, for one value or for lanes of them (geometry/lanes.h): a determinant near
// zero (the ray lies in or near the triangle's plane), u outside [0, 1], v < 0 or
// u + v > 1 (the third edge), t outside the ray's open range.
template <class T, class Real>
[[gnu::always_inline]] inline auto mt_det_rejects(T det) {
  const Real eps = moller_trumbore_epsilon<Real>();
  return (det > -eps) & (det < eps);
}
template <class T, class Real>
[[gnu::always_inline]] inline auto mt_u_rejects(T u) {
  return (u < Real(0)) | (u > Real(1));
}
template <class T, class Real>
[[gnu::always_inline]] inline auto mt_v_rejects(T u, T v) {
  return (v < Real(0)) | (u + v > Real(1));
}
template <class T, class Real>
[[gnu::always_inline]] inline auto mt_t_rejects(T t, Real tnear, Real tfar) {
  return lanes::negate((t > tnear) & (t < tfar));
}

template <class Real>
[[gnu::always_inline]] inline std::optional<KernelHit> moller_trumbore_intersect(const MollerTrumboreRay<Real>& r,
                                                                                const Triangle& tri, KernelStats&) {
  // Two edges sharing vertex 0.
  const Vec3<Real> v0(tri[0]);
  const Vec3<Real> edge1 = Vec3<Real>(tri[1]) - v0;
  const Vec3<Real> edge2 = Vec3<Real>(tri[2]) - v0;
  // Determinant; near zero means the ray lies in (or near) the triangle's plane.
  const Vec3<Real> pvec = cross(r.dir, edge2);
  const Real det = dot(edge1, pvec);
  if (mt_det_rejects<Real, Real>(det)) return std::nullopt;
  const Real inv_det = Real(1) / det;
  // First barycentric coordinate and its bounds.
  const Vec3<Real> tvec = r.org - v0;
  const Real u = dot(tvec, pvec) * inv_det;
  if (mt_u_rejects<Real, Real>(u)) return std::nullopt;
  // Second barycentric coordinate; the third edge is tested as u + v <= 1.
  const Vec3<Real> qvec = cross(tvec, edge1);
  const Real v = dot(r.dir, qvec) * inv_det;
  if (mt_v_rejects<Real, Real>(u, v)) return std::nullopt;
  // Distance; the 1997 code returns it unchecked, the harness applies the ray's open range.
  const Real t = dot(edge2, qvec) * inv_det;
  if (mt_t_rejects<Real, Real>(t, r.tnear, r.tfar)) return std::nullopt;
  return KernelHit{float(t), float(u), float(v), float(Real(1) - u - v)};
}

// The same values for the triangles from i on, as many as lanes of `L` (F4 for float, D2
// for double), every test applied to every lane: bit l is set when triangle i + l is
// rejected.
template <class Real, class L>
[[gnu::always_inline]] inline unsigned moller_trumbore_rejected_lanes(const MollerTrumboreRay<Real>& r,
                                                                     const TriangleColumns& t, std::size_t i) {
  const Vec3<L> dir = lanes::splat<L>(r.dir), org = lanes::splat<L>(r.org);
  const Vec3<L> v0 = lanes::load_vertex<L>(t, 0, i);
  const Vec3<L> edge1 = lanes::load_vertex<L>(t, 1, i) - v0;
  const Vec3<L> edge2 = lanes::load_vertex<L>(t, 2, i) - v0;
  const Vec3<L> pvec = cross(dir, edge2);
  const L det = dot(edge1, pvec);
  const L inv_det = Real(1) / det;
  const Vec3<L> tvec = org - v0;
  const L u = dot(tvec, pvec) * inv_det;
  const Vec3<L> qvec = cross(tvec, edge1);
  const L v = dot(dir, qvec) * inv_det;
  const L tt = dot(edge2, qvec) * inv_det;
  return lanes::lane_bits(mt_det_rejects<L, Real>(det) | mt_u_rejects<L, Real>(u) | mt_v_rejects<L, Real>(u, v) |
                          mt_t_rejects<L, Real>(tt, r.tnear, r.tfar));
}

template <class Real>
struct MollerTrumbore {
  static MollerTrumboreRay<Real> prepare(const Ray& ray) {
    return {Vec3<Real>(ray.org), Vec3<Real>(ray.dir), Real(ray.tnear), Real(ray.tfar)};
  }
  static unsigned rejected_lanes(const MollerTrumboreRay<Real>& r, const TriangleColumns& t, std::size_t i)
    requires std::is_same_v<Real, float> || std::is_same_v<Real, double>
  {
    if constexpr (std::is_same_v<Real, float>) {
      return moller_trumbore_rejected_lanes<Real, lanes::F4>(r, t, i);
    } else {
      return moller_trumbore_rejected_lanes<Real, lanes::D2>(r, t, i) |
             moller_trumbore_rejected_lanes<Real, lanes::D2>(r, t, i + 2) << 2;
    }
  }
  static std::optional<KernelHit> intersect(const MollerTrumboreRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return moller_trumbore_intersect(r, tri, stats);
  }
};

}  // namespace wtcheck
