// The tolerance band (docs/band.md): which decisions of a ray/triangle pair can flip
// when every vertex of the paper's sheared triangle moves within Section 3.3's bound.
// Pure double arithmetic with rigorous midpoint-radius enclosures; no CGAL.
#pragma once

#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/triangle.h"
#include "oracle/enclosure.h"

#include <cmath>

namespace wtcheck::oracle {

enum class RangeState { inside, outside, uncertain };

struct Band {
  int robust[3] = {0, 0, 0};  // sign of U, V, W over all perturbations (0: may be zero)
  int zero_count = 0;         // how many of them may be zero
  int det_sign = 0;           // sign of U + V + W over all perturbations (0: may flip)
  // The depth test over all perturbations; left uncertain (and t unbounded) when two edge
  // signs are robustly opposite, since no perturbation is then hit.
  RangeState range = RangeState::uncertain;
  // An enclosure of the t a watertight-family kernel computes (Section 3.3's vertex
  // perturbation, plus its float evaluation of T and det inside the paper's premise, plus
  // the rounding of T / det); set when det is bounded away from 0.
  bool t_bounded = false;
  double t_lo = 0.0, t_hi = 0.0;
};

// `premise`: the pair is inside the paper's premise (oracle/premise.h); only then does
// the depth decision include the kernel's float evaluation error.
Band compute_band(const Ray& ray, const Triangle& tri, bool premise);

// The same band in stages, for callers that share the ray's and each vertex's part
// between triangles (oracle/frame.h).
struct BandRay {
  double rz = 0, sx = 0, sy = 0;  // 1/Dz and the shear constants, in double
};
// The sheared vertex widened by Section 3.3's bound: of one vertex, or of a lane per vertex
// (oracle/band_lanes.h).
template <class T>
struct BoxOf {
  EncOf<T> x, y, z;
};
using BandVertex = BoxOf<double>;
// Inline: its division overlaps the vertex boxes' first steps.
inline BandRay band_ray(const Ray& ray, const ShearAxes& ax) {
  // One reciprocal: rz = fl(1/Dz) errs by u relative, so the shear constants
  // sx = fl(Dx rz) err by at most 2u (1 + u) |Dx/Dz| <= 2.01u (kz is dominant) and
  // z midpoints fl(Z rz) by 2.01u of the exact z'.
  BandRay r;
  r.rz = 1.0 / double(ray.dir[ax.kz]);
  r.sx = double(ray.dir[ax.kx]) * r.rz;
  r.sy = double(ray.dir[ax.ky]) * r.rz;
  return r;
}
// The box of a vertex from its offsets from the origin in double, X = Px - Ox and so on
// (float differences in double: exact or within u of the result). Written once for one
// vertex (T = double) and for lanes of them: the same operations in the same order, so
// each lane has the bits of the scalar box.
template <class T>
[[gnu::always_inline]] inline BoxOf<T> band_box(const T& X, const T& Y, const T& Z, const BandRay& s) {
  const T aX = abs_of(X), aY = abs_of(Y), aZ = abs_of(Z);
  // Section 3.3: the kernel's float x' is within 5 eps (|x - Px| + |z - Pz|) of the exact
  // x'; subnormal results of its two rounded products add at most 2^-150 each (scaled by
  // |z - Pz| for the first). The double midpoint below is within 6.1u (|X| + |Z|) of the
  // exact x' (rounded differences u each, shear constant 2.01u, product and difference u
  // each), so 5 eps + 8u covers both.
  const T floor_xy = kEta * (1.0 + 2.0 * aZ);
  BoxOf<T> v;
  v.x = {X - s.sx * Z, ((5 * kEps + 8 * kU) * (aX + aZ) + floor_xy) * kGrow};
  v.y = {Y - s.sy * Z, ((5 * kEps + 8 * kU) * (aY + aZ) + floor_xy) * kGrow};
  // z' = Sz (z - Pz): the kernel rounds three times, (1 + eps)^3 - 1 < 4 eps; the double
  // midpoint Z rz is within 3.1u of the exact z' (Z itself may be rounded by u).
  const T zm = Z * s.rz;
  v.z = {zm, ((4 * kEps + 4 * kU) * abs_of(zm) + kEta * (1.0 + 2.0 * aZ)) * kGrow};
  return v;
}
// Inline: a pair alone makes three, which then interleave.
inline BandVertex band_vertex(const Ray& ray, const ShearAxes& ax, const BandRay& s, const Vec3f& p) {
  return band_box(double(p[ax.kx]) - double(ray.org[ax.kx]), double(p[ax.ky]) - double(ray.org[ax.ky]),
                  double(p[ax.kz]) - double(ray.org[ax.kz]), s);
}

Band compute_band(const Ray& ray, const BandVertex* const v[3], bool premise);
// The range of x1 * y1 - x2 * y2 over the boxes, the four variables independent
// (each occurs once, so this is the exact range up to rounding). The computed
// midpoint fl(fl(x1 y1) - fl(x2 y2)) is within 2u (1 + u) (|x1 y1| + |x2 y2|) of the
// exact midpoint value. Of one value or of lanes, as band_box.
template <class T>
[[gnu::always_inline]] inline EncOf<T> band_cross2(const EncOf<T>& x1, const EncOf<T>& y1, const EncOf<T>& x2,
                                                  const EncOf<T>& y2) {
  const T p1 = x1.m * y1.m, p2 = x2.m * y2.m;
  const T ax1 = abs_of(x1.m), ay1 = abs_of(y1.m), ax2 = abs_of(x2.m), ay2 = abs_of(y2.m);
  const T spread = ax1 * y1.r + ay1 * x1.r + x1.r * y1.r + ax2 * y2.r + ay2 * x2.r + x2.r * y2.r;
  return {p1 - p2, (spread + 2.01 * kU * (abs_of(p1) + abs_of(p2))) * kGrow};
}

// The edge function x_a y_b - y_a x_b over the boxes of vertices a and b; the triangle's
// edge k (opposite vertex k) is band_edge(v[k + 2], v[k + 1]), indices mod 3. Inline: the
// three edges of a pair are interleaved.
template <class T>
[[gnu::always_inline]] inline EncOf<T> band_edge(const BoxOf<T>& a, const BoxOf<T>& b) {
  return band_cross2(a.x, b.y, a.y, b.x);
}
// U + V + W from the three edge enclosures (the midpoint sum errs by at most 2u of the
// midpoints' magnitudes). Of one value or of lanes, as band_box.
template <class T>
[[gnu::always_inline]] inline EncOf<T> band_det(const EncOf<T> e[3]) {
  return {e[0].m + e[1].m + e[2].m,
          (e[0].r + e[1].r + e[2].r + 2 * kU * (abs_of(e[0].m) + abs_of(e[1].m) + abs_of(e[2].m))) * kGrow};
}
// The screen: a coarser radius for each edge function from two numbers per vertex
// (docs/band.md, "The screen"). `mu` bounds |x| and |y| over the vertex's box, `rho2` is
// twice the larger of its two radii. An edge's screened radius is never below the radius
// band_edge computes for it, and its midpoint is band_edge's, bit for bit: a sign the
// screen fixes is the sign band_edge fixes.
template <class T>
struct SummaryOf {
  T mu{}, rho2{};
};
using BandSummary = SummaryOf<double>;
inline BandSummary band_summary(const BandVertex& v) {
  return {std::fmax(std::fabs(v.x.m) + v.x.r, std::fabs(v.y.m) + v.y.r), 2 * std::fmax(v.x.r, v.y.r)};
}
// The screen's widening: the rounding of the summaries, of the bound below and of
// band_cross2's own radius (about 20u in all) many times over.
constexpr double kScreenGrow = 1.0 + 0x1p-40;
// band_cross2 on the boxes of band_edge(a, b), with the screened radius
// 2 (mu_a rho_b + mu_b rho_a) + 4.03u mu_a mu_b (rounded: 5u) covering its spread and
// its products' rounding term. From the box midpoints (xa, ya), (xb, yb) and the
// summaries; of one value or of lanes, as band_box.
template <class T>
[[gnu::always_inline]] inline EncOf<T> screen_cross(const T& xa, const T& ya, const SummaryOf<T>& sa, const T& xb,
                                                    const T& yb, const SummaryOf<T>& sb) {
  const T p1 = xa * yb, p2 = ya * xb;
  return {p1 - p2, (sa.mu * sb.rho2 + sb.mu * sa.rho2 + 5 * kU * (sa.mu * sb.mu)) * kScreenGrow};
}
[[gnu::always_inline]] inline Enc screen_edge(const BandVertex& a, const BandSummary& sa, const BandVertex& b,
                                              const BandSummary& sb) {
  return screen_cross(a.x.m, a.y.m, sa, b.x.m, b.y.m, sb);
}

// The band from the three edge enclosures, e[k] = band_edge(*v[k + 2], *v[k + 1]).
Band compute_band(const Ray& ray, const BandVertex* const v[3], const Enc e[3], bool premise);

}  // namespace wtcheck::oracle
