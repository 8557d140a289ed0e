// Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013,
// Section 3 and Appendix A: translate, shear and scale so that the ray becomes
// the unit z ray, then decide with 2D edge functions that are sign-conservative
// in floating point; optionally resolve exact-zero edge values in a wider type.
#pragma once

#include <cmath>
#include <optional>

#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/triangle.h"
#include "kernels/kernel.h"

namespace wtcheck {

// The type whose products of two `Real`s are exact (53 >= 2 * 24 for float).
template <class Real>
struct WiderThan {
  using type = long double;
};
template <>
struct WiderThan<float> {
  using type = double;
};

// Per-ray constants: axis permutation and shear (computed once per ray).
template <class Real>
struct WatertightRay {
  Vec3<Real> org;
  int kx = 0, ky = 1, kz = 2;
  Real Sx = 0, Sy = 0, Sz = 1;
  Real tnear = 0, tfar = 0;
};

template <class Real>
WatertightRay<Real> watertight_prepare(const Ray& ray) {
  WatertightRay<Real> r;
  const Vec3<Real> dir(ray.dir);
  r.org = Vec3<Real>(ray.org);
  r.tnear = Real(ray.tnear);
  r.tfar = Real(ray.tfar);
  // Dimension where the ray direction is maximal; kx, ky swapped to preserve the winding.
  const ShearAxes axes = shear_axes(dir);
  r.kx = axes.kx;
  r.ky = axes.ky;
  r.kz = axes.kz;
  // Shear constants.
  r.Sx = dir[r.kx] / dir[r.kz];
  r.Sy = dir[r.ky] / dir[r.kz];
  r.Sz = Real(1) / dir[r.kz];
  return r;
}

// The per-triangle test. `Cull` rejects back faces (U, V, W must all be >= 0);
// `Fallback` recomputes all three edge functions in the wider type when any is 0.
template <class Real, bool Cull, bool Fallback>
std::optional<KernelHit> watertight_intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                              KernelStats& stats) {
  using Wide = typename WiderThan<Real>::type;
  // Vertices relative to the ray origin.
  const Vec3<Real> A = Vec3<Real>(tri[0]) - r.org;
  const Vec3<Real> B = Vec3<Real>(tri[1]) - r.org;
  const Vec3<Real> C = Vec3<Real>(tri[2]) - r.org;
  // Shear and scale of the vertices.
  const Real Ax = A[r.kx] - r.Sx * A[r.kz];
  const Real Ay = A[r.ky] - r.Sy * A[r.kz];
  const Real Bx = B[r.kx] - r.Sx * B[r.kz];
  const Real By = B[r.ky] - r.Sy * B[r.kz];
  const Real Cx = C[r.kx] - r.Sx * C[r.kz];
  const Real Cy = C[r.ky] - r.Sy * C[r.kz];
  // Scaled barycentric coordinates (2D edge functions).
  Real U = Cx * By - Cy * Bx;
  Real V = Ax * Cy - Ay * Cx;
  Real W = Bx * Ay - By * Ax;
  // Fall back to the wider type, where each product is exact, when an edge is exactly 0.
  if constexpr (Fallback) {
    if (U == Real(0) || V == Real(0) || W == Real(0)) {
      ++stats.fallbacks;
      U = Real(Wide(Cx) * Wide(By) - Wide(Cy) * Wide(Bx));
      V = Real(Wide(Ax) * Wide(Cy) - Wide(Ay) * Wide(Cx));
      W = Real(Wide(Bx) * Wide(Ay) - Wide(By) * Wide(Ax));
    }
  }
  // Edge tests: a zero edge value counts as inside, on both sides of the triangle.
  if constexpr (Cull) {
    if (U < Real(0) || V < Real(0) || W < Real(0)) return std::nullopt;
  } else {
    if ((U < Real(0) || V < Real(0) || W < Real(0)) && (U > Real(0) || V > Real(0) || W > Real(0)))
      return std::nullopt;
  }
  // Determinant; zero when the ray is in the triangle's plane or the triangle is degenerate.
  const Real det = U + V + W;
  if (det == Real(0)) return std::nullopt;
  // Scaled z-coordinates of the vertices and the scaled hit distance.
  const Real Az = r.Sz * A[r.kz];
  const Real Bz = r.Sz * B[r.kz];
  const Real Cz = r.Sz * C[r.kz];
  const Real T = U * Az + V * Bz + W * Cz;
  // Depth test on the open range (tnear, tfar) without dividing: sign-correct T and det.
  const Real sT = det < Real(0) ? -T : T;
  const Real sdet = det < Real(0) ? -det : det;
  if (sT <= r.tnear * sdet || sT >= r.tfar * sdet) return std::nullopt;
  // Normalise; u, v and w weight b, c and a.
  const Real rcpDet = Real(1) / det;
  return KernelHit{float(T * rcpDet), float(V * rcpDet), float(W * rcpDet), float(U * rcpDet)};
}

template <class Real, bool Cull, bool Fallback>
struct Watertight {
  static WatertightRay<Real> prepare(const Ray& ray) { return watertight_prepare<Real>(ray); }
  static std::optional<KernelHit> intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return watertight_intersect<Real, Cull, Fallback>(r, tri, stats);
  }
};

}  // namespace wtcheck
