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

// The 2D stage of one triangle: the translated and sheared vertices and the edge
// functions, in `Real` and, after a fallback, in the wider type. The kernel below runs
// exactly this code; instrumented runs (the sign checks of `wtcheck verify` and of
// campaigns) read the intermediate values.
template <class Real>
struct WatertightEdges {
  using Wide = typename WiderThan<Real>::type;
  Vec3<Real> A, B, C;            // vertices relative to the ray origin
  Real Ax, Ay, Bx, By, Cx, Cy;   // sheared x and y
  Real U0, V0, W0;               // edge functions in Real
  bool fell_back = false;        // some edge function was exactly 0 in Real
  Wide Uw = 0, Vw = 0, Ww = 0;   // the fallback's values in the wider type
  Real U, V, W;                  // what the edge tests use
};

template <class Real, bool Fallback>
WatertightEdges<Real> watertight_edges(const WatertightRay<Real>& r, const Triangle& tri, KernelStats& stats) {
  using Wide = typename WiderThan<Real>::type;
  WatertightEdges<Real> e;
  // Vertices relative to the ray origin.
  e.A = Vec3<Real>(tri[0]) - r.org;
  e.B = Vec3<Real>(tri[1]) - r.org;
  e.C = Vec3<Real>(tri[2]) - r.org;
  // Shear and scale of the vertices.
  e.Ax = e.A[r.kx] - r.Sx * e.A[r.kz];
  e.Ay = e.A[r.ky] - r.Sy * e.A[r.kz];
  e.Bx = e.B[r.kx] - r.Sx * e.B[r.kz];
  e.By = e.B[r.ky] - r.Sy * e.B[r.kz];
  e.Cx = e.C[r.kx] - r.Sx * e.C[r.kz];
  e.Cy = e.C[r.ky] - r.Sy * e.C[r.kz];
  // Scaled barycentric coordinates (2D edge functions).
  e.U = e.U0 = e.Cx * e.By - e.Cy * e.Bx;
  e.V = e.V0 = e.Ax * e.Cy - e.Ay * e.Cx;
  e.W = e.W0 = e.Bx * e.Ay - e.By * e.Ax;
  // Fall back to the wider type, where each product is exact, when an edge is exactly 0.
  if constexpr (Fallback) {
    if (e.U0 == Real(0) || e.V0 == Real(0) || e.W0 == Real(0)) {
      ++stats.fallbacks;
      e.fell_back = true;
      e.Uw = Wide(e.Cx) * Wide(e.By) - Wide(e.Cy) * Wide(e.Bx);
      e.Vw = Wide(e.Ax) * Wide(e.Cy) - Wide(e.Ay) * Wide(e.Cx);
      e.Ww = Wide(e.Bx) * Wide(e.Ay) - Wide(e.By) * Wide(e.Ax);
      e.U = Real(e.Uw);
      e.V = Real(e.Vw);
      e.W = Real(e.Ww);
    }
  }
  return e;
}

// The per-triangle test. `Cull` rejects back faces (U, V, W must all be >= 0);
// `Fallback` recomputes all three edge functions in the wider type when any is 0.
template <class Real, bool Cull, bool Fallback>
std::optional<KernelHit> watertight_intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                              KernelStats& stats) {
  const WatertightEdges<Real> e = watertight_edges<Real, Fallback>(r, tri, stats);
  const Real U = e.U, V = e.V, W = e.W;
  const Vec3<Real>&A = e.A, &B = e.B, &C = e.C;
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
