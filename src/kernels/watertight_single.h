// The watertight kernel that reports a ray through a shared edge or vertex exactly once:
// the paper's kernel with the double fallback (Appendix A, kept in double as in
// `watertight_widefallback`), whose edge values that are still exactly zero take the sign
// they would have if the ray were displaced by (eps, eps^2) in the sheared plane, for an
// infinitesimal eps > 0. docs/single_hit.md.
#pragma once

#include <optional>
#include <type_traits>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "kernels/kernel.h"
#include "kernels/watertight.h"

namespace wtcheck {

// The sign of an edge value at the displaced ray, for an edge function that is exactly
// zero at the ray: for the edge function of the directed edge P -> Q (U: C -> B,
// V: A -> C, W: B -> A), the value at a point X of the sheared plane is cross(Q - P, X)
// when it is zero at the origin, and cross(d, (eps, eps^2)) = d.x eps^2 - d.y eps. Zero
// only for a degenerate edge (P = Q in the sheared plane), whose triangle has det = 0.
template <class Real>
int displaced_sign(Real dx, Real dy) {
  if (dy < Real(0)) return 1;
  if (dy > Real(0)) return -1;
  return dx > Real(0) ? 1 : dx < Real(0) ? -1 : 0;
}

template <class Real>
int sign_of(Real x) {
  return x > Real(0) ? 1 : x < Real(0) ? -1 : 0;
}

// The edge tests on the displaced ray: an exact zero among U, V, W takes its displaced
// sign from the directed edge's sheared direction (differences of sheared coordinates,
// whose signs are exact); the ray is inside when the three signs agree (front faces:
// are positive). The displaced ray is never on an edge.
template <bool Cull, class S, class Real>
[[gnu::always_inline]] inline bool displaced_ray_inside(S U, S V, S W, const WatertightEdges<Real>& e) {
  int su = sign_of(U), sv = sign_of(V), sw = sign_of(W);
  if (su == 0) su = displaced_sign(e.Bx - e.Cx, e.By - e.Cy);  // U: C -> B
  if (sv == 0) sv = displaced_sign(e.Cx - e.Ax, e.Cy - e.Ay);  // V: A -> C
  if (sw == 0) sw = displaced_sign(e.Ax - e.Bx, e.Ay - e.By);  // W: B -> A
  if constexpr (Cull) return su > 0 && sv > 0 && sw > 0;
  return su != 0 && su == sv && su == sw;
}

// A zero edge value in `Real` sends the triangle to the double fallback, which keeps
// double through det, the depth test and t (as `watertight_widefallback`): its values
// are exact in sign, and a subnormal one is not lost to a cast back to float. So a zero
// that reaches the tie-break is an exact zero of the edge function of the float sheared
// vertices, which both triangles sharing the edge compute alike.
template <class Real, bool Cull>
[[gnu::always_inline]] inline std::optional<KernelHit> watertight_single_intersect(const WatertightRay<Real>& r, const Triangle& tri,
                                                     KernelStats& stats) {
  using Wide = typename WiderThan<Real>::type;
  const WatertightEdges<Real> e = watertight_edges<Real, true>(r, tri, stats);
  const Real Az = e.Ak[2], Bz = e.Bk[2], Cz = e.Ck[2];
  if (e.fell_back) {
    if (!displaced_ray_inside<Cull>(e.Uw, e.Vw, e.Ww, e)) return std::nullopt;
    return watertight_finish(e.Uw, e.Vw, e.Ww, Az, Bz, Cz, r.Sz_wide, Wide(r.tnear), Wide(r.tfar));
  }
  // No zero edge value: the paper's edge test decides exactly as the displaced ray would.
  return watertight_decide<Real, Cull>(e.U, e.V, e.W, Az, Bz, Cz, r.Sz, r.tnear, r.tfar);
}

template <class Real, bool Cull>
struct WatertightSingle {
  static WatertightRay<Real> prepare(const Ray& ray) { return watertight_prepare<Real>(ray); }
  // Nonzero edge values decide as the paper's kernel with a fallback does.
  static unsigned rejected_lanes(const WatertightRay<Real>& r, const TriangleColumns& t, std::size_t i)
    requires std::is_same_v<Real, float>
  {
    return watertight_rejected_lanes<Cull, true>(r, t, i);
  }
  static std::optional<KernelHit> intersect(const WatertightRay<Real>& r, const Triangle& tri, KernelStats& stats) {
    return watertight_single_intersect<Real, Cull>(r, tri, stats);
  }
};

}  // namespace wtcheck
