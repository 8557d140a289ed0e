// Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013,
// Section 3 and Appendix A: translate, shear and scale so that the ray becomes
// the unit z ray, then decide with 2D edge functions that are sign-conservative
// in floating point; optionally resolve exact-zero edge values in a wider type.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/triangle.h"
#include "geometry/triangle_columns.h"
#include "kernels/kernel.h"
#include "geometry/one_branch.h"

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
  Vec3<Real> org_k;  // org's components in the order kx, ky, kz
  Real Sx = 0, Sy = 0, Sz = 1;
  typename WiderThan<Real>::type Sz_wide = 1;  // 1 / Dz in the wider type (FallbackMode::wide)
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
  r.org_k = Vec3<Real>(r.org[r.kx], r.org[r.ky], r.org[r.kz]);
  // Shear constants.
  r.Sx = dir[r.kx] / dir[r.kz];
  r.Sy = dir[r.ky] / dir[r.kz];
  r.Sz = Real(1) / dir[r.kz];
  r.Sz_wide = 1 / typename WiderThan<Real>::type(dir[r.kz]);
  return r;
}

// The 2D stage of one triangle: the translated and sheared vertices and the edge
// functions, in `Real` and, after a fallback, in the wider type. The kernel below runs
// exactly this code; instrumented runs (the sign checks of `wtcheck verify` and of
// campaigns) read the intermediate values.
template <class Real>
struct WatertightEdges {
  using Wide = typename WiderThan<Real>::type;
  Vec3<Real> Ak, Bk, Ck;         // vertices relative to the ray origin, in the order kx, ky, kz
  Real Ax, Ay, Bx, By, Cx, Cy;   // sheared x and y
  Real U0, V0, W0;               // edge functions in Real
  bool fell_back = false;        // some edge function was exactly 0 in Real
  Wide Uw = 0, Vw = 0, Ww = 0;   // the fallback's values in the wider type
  Real U, V, W;                  // what the edge tests use
};

// The steps of the 2D stage, for one value or for lanes of them (geometry/lanes.h).
// A coordinate of a vertex relative to the origin, sheared: x - S z.
template <class T, class S>
[[gnu::always_inline]] inline T sheared(T x, T z, S s) {
  return x - s * z;
}
// The edge function of the directed edge p -> q at the origin: p.x q.y - p.y q.x
// (U: C -> B, V: A -> C, W: B -> A).
template <class T>
[[gnu::always_inline]] inline T edge_value(T px, T py, T qx, T qy) {
  return px * qy - py * qx;
}
// Whether an edge value is exactly zero (the fallback's condition).
template <class T>
[[gnu::always_inline]] inline auto any_zero(T U, T V, T W) {
  return (U == 0) | (V == 0) | (W == 0);
}
// The edge tests' rejection: a zero edge value counts as inside, on both sides of the
// triangle; front faces only (`Cull`) reject any negative value.
template <bool Cull, class T>
[[gnu::always_inline]] inline auto edge_test_rejects(T U, T V, T W) {
  const auto any_negative = (U < 0) | (V < 0) | (W < 0);
  if constexpr (Cull) {
    return any_negative;
  } else {
    return any_negative & ((U > 0) | (V > 0) | (W > 0));
  }
}

template <class Real, bool Fallback>
[[gnu::always_inline]] inline WatertightEdges<Real> watertight_edges(const WatertightRay<Real>& r, const Triangle& tri, KernelStats& stats) {
  using Wide = typename WiderThan<Real>::type;
  WatertightEdges<Real> e;
  // Vertices relative to the ray origin, each component read in the shear's axis order.
  const auto relative = [&r](const Vec3f& p) {
    return Vec3<Real>(Real(p[r.kx]) - r.org_k[0], Real(p[r.ky]) - r.org_k[1], Real(p[r.kz]) - r.org_k[2]);
  };
  e.Ak = relative(tri[0]);
  e.Bk = relative(tri[1]);
  e.Ck = relative(tri[2]);
  // Shear and scale of the vertices.
  e.Ax = sheared(e.Ak[0], e.Ak[2], r.Sx);
  e.Ay = sheared(e.Ak[1], e.Ak[2], r.Sy);
  e.Bx = sheared(e.Bk[0], e.Bk[2], r.Sx);
  e.By = sheared(e.Bk[1], e.Bk[2], r.Sy);
  e.Cx = sheared(e.Ck[0], e.Ck[2], r.Sx);
  e.Cy = sheared(e.Ck[1], e.Ck[2], r.Sy);
  // Scaled barycentric coordinates (2D edge functions).
  e.U = e.U0 = edge_value(e.Cx, e.Cy, e.Bx, e.By);
  e.V = e.V0 = edge_value(e.Ax, e.Ay, e.Cx, e.Cy);
  e.W = e.W0 = edge_value(e.Bx, e.By, e.Ax, e.Ay);
  // Fall back to the wider type, where each product is exact, when an edge is exactly 0.
  if constexpr (Fallback) {
    if (one_branch(any_zero(e.U0, e.V0, e.W0))) {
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

// What follows an accepted edge test, in the type `S` of the edge values: the
// determinant, the depth test and the normalisation. `Az`, `Bz`, `Cz` are the vertices'
// z relative to the origin, `Sz` the scale 1 / Dz in `S`.
template <class S, class Real>
[[gnu::always_inline]] inline std::optional<KernelHit> watertight_finish(S U, S V, S W, Real Az, Real Bz, Real Cz, S Sz, S tnear, S tfar) {
  // Determinant; zero when the ray is in the triangle's plane or the triangle is degenerate.
  const S det = U + V + W;
  if (det == S(0)) return std::nullopt;
  // Scaled z-coordinates of the vertices and the scaled hit distance.
  const S z0 = Sz * S(Az), z1 = Sz * S(Bz), z2 = Sz * S(Cz);
  const S T = U * z0 + V * z1 + W * z2;
  // Depth test on the open range (tnear, tfar) without dividing: sign-correct T and det.
  const S sT = det < S(0) ? -T : T;
  const S sdet = det < S(0) ? -det : det;
  if (sT <= tnear * sdet || sT >= tfar * sdet) return std::nullopt;
  // Normalise; u, v and w weight b, c and a.
  const S rcpDet = S(1) / det;
  return KernelHit{float(T * rcpDet), float(V * rcpDet), float(W * rcpDet), float(U * rcpDet)};
}

// The decision after the 2D stage: the edge tests, then `watertight_finish`.
template <class S, bool Cull, class Real>
[[gnu::always_inline]] inline std::optional<KernelHit> watertight_decide(S U, S V, S W, Real Az, Real Bz, Real Cz, S Sz, S tnear, S tfar) {
  // Edge tests; one branch decides (most pairs are misses).
  if (one_branch(bool(edge_test_rejects<Cull>(U, V, W)))) return std::nullopt;
  return watertight_finish(U, V, W, Az, Bz, Cz, Sz, tnear, tfar);
}

// What the fallback hands to the decision (Appendix A casts its values back to `Real`).
enum class FallbackMode {
  none,  // no fallback: exact-zero edge values stay zero
  cast,  // Appendix A: recompute in the wider type, cast back to `Real`
  wide,  // recompute in the wider type and keep it through det, the depth test and t
};

// The per-triangle test. `Cull` rejects back faces (U, V, W must all be >= 0);
// `Mode` says what happens when an edge function is exactly 0 in `Real`.
template <class Real, bool Cull, FallbackMode Mode>
[[gnu::always_inline]] inline std::optional<KernelHit> watertight_intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                              KernelStats& stats) {
  using Wide = typename WiderThan<Real>::type;
  const WatertightEdges<Real> e = watertight_edges<Real, Mode != FallbackMode::none>(r, tri, stats);
  const Real Az = e.Ak[2], Bz = e.Bk[2], Cz = e.Ck[2];
  // After a fallback, the wider type all the way, with its own 1 / Dz (the float one
  // overflows for |Dz| below 2^-128).
  if constexpr (Mode == FallbackMode::wide) {
    if (e.fell_back)
      return watertight_decide<Wide, Cull>(e.Uw, e.Vw, e.Ww, Az, Bz, Cz, r.Sz_wide, Wide(r.tnear), Wide(r.tfar));
  }
  return watertight_decide<Real, Cull>(e.U, e.V, e.W, Az, Bz, Cz, r.Sz, r.tnear, r.tfar);
}

// The 2D stage and the edge tests on four triangles at once: bit l is set when triangle
// i + l is rejected by edge values that are all nonzero (`Fallback`: a zero one would be
// computed again in the wider type), or by any values (no fallback). The lanes compute
// exactly what watertight_edges computes.
template <bool Cull, bool Fallback>
[[gnu::always_inline]] inline unsigned watertight_rejected_lanes(const WatertightRay<float>& r, const TriangleColumns& t,
                                                                std::size_t i) {
  using lanes::F4;
  F4 x[3], y[3];
  for (int v = 0; v < 3; ++v) {
    // The vertex relative to the ray origin, in the shear's axis order, then sheared.
    const F4 px = lanes::load<F4>(t.c[v][r.kx] + i) - r.org_k[0];
    const F4 py = lanes::load<F4>(t.c[v][r.ky] + i) - r.org_k[1];
    const F4 pz = lanes::load<F4>(t.c[v][r.kz] + i) - r.org_k[2];
    x[v] = sheared(px, pz, r.Sx);
    y[v] = sheared(py, pz, r.Sy);
  }
  const F4 U = edge_value(x[2], y[2], x[1], y[1]);
  const F4 V = edge_value(x[0], y[0], x[2], y[2]);
  const F4 W = edge_value(x[1], y[1], x[0], y[0]);
  if constexpr (Fallback) return lanes::lane_bits(edge_test_rejects<Cull>(U, V, W) & lanes::negate(any_zero(U, V, W)));
  return lanes::lane_bits(edge_test_rejects<Cull>(U, V, W));
}

template <class Real, bool Cull, FallbackMode Mode>
struct Watertight {
  static WatertightRay<Real> prepare(const Ray& ray) { return watertight_prepare<Real>(ray); }
  static unsigned rejected_lanes(const WatertightRay<Real>& r, const TriangleColumns& t, std::size_t i)
    requires std::is_same_v<Real, float>
  {
    return watertight_rejected_lanes<Cull, Mode != FallbackMode::none>(r, t, i);
  }
  static std::optional<KernelHit> intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                            KernelStats& stats) {
    return watertight_intersect<Real, Cull, Mode>(r, tri, stats);
  }
};

}  // namespace wtcheck
