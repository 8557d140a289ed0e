// The exact classification of one pair.
//
// Decision path: the signs the band fixes, then exact determinant signs
// (oracle/exact_det.h, CGAL's predicates beyond its range) on points that are exact
// in double (float inputs and float-float differences); when a difference is not
// exact in double (exponent gaps), every sign is computed with CGAL's exact
// rationals instead. No constructed point enters a decision.
#include "oracle/oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "oracle/band.h"
#include "oracle/band_lanes.h"
#include "oracle/exact_det.h"
#include "oracle/exact_q.h"
#include "oracle/frame.h"
#include "oracle/premise.h"

namespace wtcheck::oracle {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using I = CGAL::Interval_nt_advanced;  // needs upward rounding: see t_interval

constexpr std::string_view kNames[kCategoryCount] = {
    "interior", "edge", "vertex", "outside", "parallel", "degenerate", "out_of_range"};

int sgn(CGAL::Orientation o) { return int(o); }

// sign det[a, b, c] by CGAL's predicate on (0, a, b, c): for inputs outside the range of
// oracle/exact_det.h.
int sign_det3_cgal(const double a[3], const double b[3], const double c[3]) {
  const P3 O(0, 0, 0);
  return sgn(CGAL::orientation(O, P3(a[0], a[1], a[2]), P3(b[0], b[1], b[2]), P3(c[0], c[1], c[2])));
}
// sign det[a, b, c] where b and c are differences of two finite floats, exact in double:
// oracle/exact_det.h, whose range only a can leave (differences_in_range), else CGAL's
// predicate.
int sign_det3_differences(const double a[3], const double b[3], const double c[3]) {
  if (exact_det::differences_in_range(a)) return exact_det::det3_in_range_sign(a, b, c);
  return sign_det3_cgal(a, b, c);
}

// sign(a.x b.y - a.y b.x) and sign(a . b): oracle/exact_det.h, or CGAL's predicates.
int sign_cross2(const P2& a, const P2& b) {
  if (const std::optional<int> s = exact_det::cross2(a.x(), a.y(), b.x(), b.y())) return *s;
  return sgn(CGAL::orientation(P2(0, 0), a, b));
}
int sign_dot2(const P2& a, const P2& b) {
  if (const std::optional<int> s = exact_det::dot2(a.x(), a.y(), b.x(), b.y())) return *s;
  return int(CGAL::angle(a, P2(0, 0), b));  // OBTUSE (-1): a negative dot product
}

// The vertices minus the origin in double; false when one of them is not exact.
bool vertex_offsets(const Ray& ray, const Triangle& tri, double off[3][3]) {
  bool exact = true;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) exact &= exact_difference(tri[i][k], ray.org[k], off[i][k]);
  return exact;
}

// Signs every decision needs: degenerate triangle, sign(d.n) and the edge
// functions U, V, W, with n = (B-A) x (C-A).
struct Signs {
  bool degenerate = false;
  int dn = 0;
  int e[3] = {0, 0, 0};
};



// Exact rationals: used when a float difference is not exact in double.
Signs signs_exact(const Ray& ray, const Triangle& tri) {
  const V3Q o = to_q(ray.org), d = to_q(ray.dir);
  const V3Q A = to_q(tri[0]), B = to_q(tri[1]), C = to_q(tri[2]);
  const V3Q a = sub(A, o), b = sub(B, o), c = sub(C, o);
  const V3Q n = crs(sub(B, A), sub(C, A));
  Signs s;
  s.degenerate = CGAL::is_zero(n[0]) && CGAL::is_zero(n[1]) && CGAL::is_zero(n[2]);
  s.dn = sgn(dt(d, n));
  s.e[0] = sgn(dt(d, crs(c, b)));
  s.e[1] = sgn(dt(d, crs(a, c)));
  s.e[2] = sgn(dt(d, crs(b, a)));
  return s;
}

// Every sign from the band, where it fixes them all (the band's enclosures contain the
// exact values); d . n != 0 implies n != 0, so the pair is not degenerate. False, with `s`
// untouched, where some sign is undecided.
bool signs_from_band(const Band& band, Signs& s) {
  if (band.det_sign == 0 || band.robust[0] == 0 || band.robust[1] == 0 || band.robust[2] == 0) return false;
  s.dn = -band.det_sign;
  for (int k = 0; k < 3; ++k) s.e[k] = band.robust[k];
  return true;
}

// The signs from filtered predicates on exact double points, for a pair whose vertices minus
// the origin and B - A, C - A are exact in double. A sign the band already fixes is taken
// from it: the band's enclosures contain the unperturbed sheared values, whose signs are
// those of the world-space predicates (U = |1/Dz| det[d, c, b], and U + V + W =
// -|1/Dz| d.n). Only undecided signs cost an exact predicate, and only they need the
// differences themselves. `memo`, where given, shares edge signs between the triangles of
// a patch by the vertices' frames `v` (which only it reads).
void signs_of_exact_differences(const Ray& ray, const Triangle& tri, const VertexFrame* const v[3], const Band& band,
                                Signs& s, EdgeSignMemo* memo) {
  if (signs_from_band(band, s)) return;
  const double D[3] = {ray.dir[0], ray.dir[1], ray.dir[2]};
  if (band.det_sign != 0) {
    s.dn = -band.det_sign;
  } else {
    double e1[3], e2[3];  // exact
    for (int k = 0; k < 3; ++k) {
      e1[k] = double(tri[1][k]) - double(tri[0][k]);
      e2[k] = double(tri[2][k]) - double(tri[0][k]);
    }
    s.dn = sign_det3_differences(D, e1, e2);
  }
  s.degenerate = s.dn == 0 && CGAL::collinear(P3(tri[0][0], tri[0][1], tri[0][2]),
                                              P3(tri[1][0], tri[1][1], tri[1][2]),
                                              P3(tri[2][0], tri[2][1], tri[2][2]));
  // The vertices minus the origin, exact.
  double off[3][3];
  vertex_offsets(ray, tri, off);
  const bool d_in_range = exact_det::differences_in_range(D);
  // The edge opposite vertex k runs between the other two (U: C to B).
  constexpr int kEnds[3][2] = {{2, 1}, {0, 2}, {1, 0}};
  for (int k = 0; k < 3; ++k) {
    if (band.robust[k] != 0) {
      s.e[k] = band.robust[k];
      continue;
    }
    const int a = kEnds[k][0], b = kEnds[k][1];
    if (!memo) {
      s.e[k] = sign_det3_differences(D, off[a], off[b]);
      continue;
    }
    // In a patch: where the filter cannot decide, an end the ray's line goes through (a
    // ray exactly through a shared vertex) makes the sign 0 without the exact step:
    // det[D, a - o, b - o] = 0 when a - o is parallel to D.
    s.e[k] = memo->sign(v[a], v[b], [&] {
      if (!d_in_range) return sign_det3_cgal(D, off[a], off[b]);
      if (const std::optional<int> f = exact_det::det3_filtered(D, off[a], off[b])) return *f;
      const auto through = [&](int i) {
        return memo->on_line(v[i], [&] { return exact_det::parallel(D, off[i]).value_or(false); });
      };
      return through(a) || through(b) ? 0 : exact_det::det3_unfiltered(D, off[a], off[b]);
    });
  }
}

// The same from the frames, checking the differences first: false, with `s` untouched,
// when some difference is inexact (a vertex minus the origin, or B - A or C - A:
// `edges_exact`).
bool signs_filtered(const Ray& ray, const Triangle& tri, const VertexFrame* const v[3], bool edges_exact,
                    const Band& band, Signs& s, EdgeSignMemo* memo) {
  if (!v[0]->offset_exact || !v[1]->offset_exact || !v[2]->offset_exact || !edges_exact) return false;
  signs_of_exact_differences(ray, tri, v, band, s, memo);
  return true;
}

// sign(a . n) = sign det[A - o, B - o, C - o]: an exact predicate on the input points.
int sign_an(const Ray& ray, const Triangle& tri) {
  double off[3][3];
  if (vertex_offsets(ray, tri, off)) return sign_det3_differences(off[0], off[1], off[2]);
  return sgn(CGAL::orientation(P3(ray.org[0], ray.org[1], ray.org[2]), P3(tri[0][0], tri[0][1], tri[0][2]),
                               P3(tri[1][0], tri[1][1], tri[1][2]), P3(tri[2][0], tri[2][1], tri[2][2])));
}

// Exact t of the plane hit; requires a non-degenerate, non-parallel pair.
Q exact_t(const Ray& ray, const Triangle& tri) {
  const V3Q o = to_q(ray.org), d = to_q(ray.dir), A = to_q(tri[0]);
  const V3Q n = crs(sub(to_q(tri[1]), A), sub(to_q(tri[2]), A));
  return dt(sub(A, o), n) / dt(d, n);
}

// Round an exact rational to the nearest float, ties to even.
float round_to_float(const Q& q) {
  const std::pair<double, double> iv = CGAL::to_interval(q);
  const float lo = float(iv.first), hi = float(iv.second);
  if (lo == hi) return lo;
  // lo and hi are adjacent floats (or a float and infinity); compare with the midpoint.
  if (!std::isfinite(hi) || !std::isfinite(lo)) return std::isfinite(lo) ? hi : lo;
  const Q mid = (Q(double(lo)) + Q(double(hi))) / 2;
  const int c = sgn(q - mid);
  if (c < 0) return lo;
  if (c > 0) return hi;
  return (std::bit_cast<std::uint32_t>(lo) & 1u) == 0 ? lo : hi;
}

int isign(const I& x) { return x.inf() > 0 ? 1 : x.sup() < 0 ? -1 : 0; }

// An interval enclosure of t = (a . n) / (d . n) in CGAL's interval arithmetic (under
// upward rounding, restored on return); [-1, 1] when d . n may be 0, which sends the
// caller to exact rationals.
std::pair<double, double> t_interval(const Ray& ray, const Triangle& tri) {
  CGAL::Protect_FPU_rounding<true> upward;
  const I A[3] = {I(tri[0][0]), I(tri[0][1]), I(tri[0][2])};
  I e1[3], e2[3], a[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = I(tri[1][k]) - A[k];
    e2[k] = I(tri[2][k]) - A[k];
    a[k] = A[k] - I(ray.org[k]);
  }
  const I n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const I an = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
  const I dn = I(ray.dir[0]) * n[0] + I(ray.dir[1]) * n[1] + I(ray.dir[2]) * n[2];
  if (isign(dn) == 0) return {-1.0, 1.0};
  const I t = an / dn;
  return {t.inf(), t.sup()};
}

// The union of all perturbed triangles is the convex hull of the three vertex boxes
// (a convex combination of points of convex boxes). The ray (the origin of the sheared
// plane) robustly misses when it lies strictly outside that hull: then every corner lies
// in the closed half-plane left of the line from the origin through some corner e, the
// ones on that line on e's side. Within that half-plane "q is clockwise of p" orders the
// corners by angle, so one scan that keeps the most clockwise corner finds such an e
// whenever one exists, and a second scan checks it (an origin inside the hull fails the
// check). Exact predicates on the outward-rounded double corners; a corner at the origin
// puts the origin on the hull. Two exact shortcuts come first: a box that holds the
// origin puts it in the hull, and corners all strictly on one side of an axis put it
// outside.
bool origin_outside_boxes_hull(const BandVertex* const v[3]) {
  P2 pts[12];
  int n = 0;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (int i = 0; i < 3; ++i) {
    const double xs[2] = {lower(v[i]->x), upper(v[i]->x)};
    const double ys[2] = {lower(v[i]->y), upper(v[i]->y)};
    if (xs[0] <= 0 && xs[1] >= 0 && ys[0] <= 0 && ys[1] >= 0) return false;
    lo[0] = std::min(lo[0], xs[0]), hi[0] = std::max(hi[0], xs[1]);
    lo[1] = std::min(lo[1], ys[0]), hi[1] = std::max(hi[1], ys[1]);
    for (double x : xs)
      for (double y : ys) pts[n++] = P2(x, y);
  }
  if (lo[0] > 0 || hi[0] < 0 || lo[1] > 0 || hi[1] < 0) return true;
  // (A corner at the origin is in its box: decided above.) The corners' range is checked
  // once for every predicate below (a dot product's inputs are a cross product's, one
  // negated).
  bool in_range = true;
  for (int j = 0; j < n; ++j) in_range &= exact_det::in_range(pts[j].x()) & exact_det::in_range(pts[j].y());
  const auto cross = [in_range](const P2& a, const P2& b) {
    return in_range ? exact_det::cross2_in_range(a.x(), a.y(), b.x(), b.y()) : sign_cross2(a, b);
  };
  const auto dot = [in_range](const P2& a, const P2& b) {
    return in_range ? exact_det::cross2_in_range(a.x(), a.y(), -b.y(), b.x()) : sign_dot2(a, b);
  };
  int e = 0;
  for (int j = 1; j < n; ++j)
    if (cross(pts[e], pts[j]) < 0) e = j;
  for (int j = 0; j < n; ++j) {
    const int o = cross(pts[e], pts[j]);
    if (o < 0) return false;
    if (o == 0 && dot(pts[e], pts[j]) < 0) return false;
  }
  return true;
}

// The general decision from what it is made of: the premise, the band, the exact signs
// and whether the differences are exact in double.
PairResult decide_from_band(const Ray& ray, const Triangle& tri, const BandVertex* const v[3], const Premise& premise,
                            const Band& b, const Signs& s, bool differences_exact, Stats& stats) {
  PairResult r;
  r.premise = premise;
  for (int k = 0; k < 3; ++k) r.edge_sign[k] = std::int8_t(s.e[k]);
  // U + V + W = -d.n, so the front face is met when d.n < 0.
  r.facing = s.degenerate ? 0 : std::int8_t(-s.dn);

  bool line_hits = false;
  if (s.degenerate) {
    r.category = Category::degenerate;
  } else if (s.dn == 0) {
    r.category = Category::parallel;
  } else {
    const int side = -s.dn;  // every nonzero edge sign must equal this for a hit
    line_hits = s.e[0] != -side && s.e[1] != -side && s.e[2] != -side;
    if (!line_hits) r.category = Category::outside;
  }

  bool need_t = false;
  if (line_hits) {
    bool in_range;
    if (b.range == RangeState::inside) {
      // The band's depth enclosure contains the exact depth.
      in_range = true;
    } else if (ray.tnear == 0.0f && std::isinf(ray.tfar) && ray.tfar > 0) {
      // t = (a.n) / (d.n) > 0 exactly when the signs agree.
      in_range = sign_an(ray, tri) * s.dn > 0;
    } else {
      const Q t = exact_t(ray, tri);
      in_range = t > Q(double(ray.tnear)) && (std::isinf(ray.tfar) || t < Q(double(ray.tfar)));
    }
    if (!in_range) {
      r.category = Category::out_of_range;
    } else {
      const int zeros = (s.e[0] == 0) + (s.e[1] == 0) + (s.e[2] == 0);
      r.category = zeros == 0 ? Category::interior : zeros == 1 ? Category::edge : Category::vertex;
      need_t = true;
    }
  }

  if (need_t) {
    // The double enclosure first, where the differences are exact; then CGAL's interval
    // arithmetic (tighter where every step is exact, as at a t halfway between two
    // floats), rounded to float only once the rounding mode is back to nearest; then
    // exact rationals.
    const auto rounds_to_one_float = [&r](std::pair<double, double> t_iv) {
      const float lo = float(t_iv.first), hi = float(t_iv.second);
      r.t = lo;
      return lo == hi;
    };
    // At a vertex, the ray meets it: the vertex opposite the one nonzero edge sign.
    const int vertex = s.e[0] != 0 ? 0 : s.e[1] != 0 ? 1 : 2;
    if (!(differences_exact && rounds_to_one_float(r.category == Category::vertex
                                                       ? vertex_t_enclosure(ray, tri, vertex)
                                                       : t_enclosure(ray, tri))) &&
        !rounds_to_one_float(t_interval(ray, tri))) {
      ++stats.exact_t;
      r.t = round_to_float(exact_t(ray, tri));
    }
  }

  for (int k = 0; k < 3; ++k) r.edge_robust[k] = robust_sign_of(b.robust[k]);
  r.range_robust = b.range != RangeState::uncertain;
  r.facing_robust = r.facing != 0 && b.det_sign == r.facing;
  r.t_bounded = b.t_bounded;
  r.t_lo = b.t_lo;
  r.t_hi = b.t_hi;
  const bool all_pos = b.robust[0] > 0 && b.robust[1] > 0 && b.robust[2] > 0;
  const bool all_neg = b.robust[0] < 0 && b.robust[1] < 0 && b.robust[2] < 0;
  const bool any_pos = b.robust[0] > 0 || b.robust[1] > 0 || b.robust[2] > 0;
  const bool any_neg = b.robust[0] < 0 || b.robust[1] < 0 || b.robust[2] < 0;
  const bool range_in = b.range == RangeState::inside, range_out = b.range == RangeState::outside;
  // A robust miss of the line: two fixed opposite edge signs (cheap), or else the
  // origin strictly outside the hull of the vertex boxes (exact). The hull test only
  // runs where it can help: with two or three undecided edges (a triangle small
  // against its band, e.g. tiny and far). Skipping it only widens the band.
  const bool line_miss =
      (any_pos && any_neg) || (b.zero_count >= 2 && origin_outside_boxes_hull(v));
  // Two-sided: a robust hit has all three edge signs fixed and equal; a robust miss
  // misses the line for every perturbation or has a fixed out-of-range depth.
  const bool hit2 = (all_pos || all_neg) && range_in;
  const bool miss2 = line_miss || range_out;
  r.in_band = !hit2 && !miss2;
  // Front faces only: a single fixed negative edge sign is a robust miss.
  const bool hit1 = all_pos && range_in;
  const bool miss1 = any_neg || line_miss || range_out;
  r.in_band_cull = !hit1 && !miss1;
  return r;
}

}  // namespace

std::string_view to_string(Category c) { return kNames[int(c)]; }

namespace {

// Most pairs of a campaign are robust misses by two opposite edge signs, with all three
// edge signs and the determinant's fixed by the band, inside the paper's premise by its
// moderate-range shortcut and with every difference exact. Their result follows from the
// band's signs alone: this is the general decision below (`classify_general`) followed
// through for them, which tests/test_oracle_frames.cpp checks pair by pair.
//
// The shortcut's test (fixed_opposite_signs on the band's own enclosures, whether or not
// the pair is plain): on success `s` holds the three edge signs and `det` the
// determinant's, and `plain` whether the pair is plain.
bool robust_opposite_miss(const RayFrame& frame, const VertexFrame* const v[3], const Enc e[3], bool edges_exact,
                          std::int8_t s[3], std::int8_t& det, bool& plain) {
  plain = plain_pair(frame, plain_vertex(*v[0]) & plain_vertex(*v[1]) & plain_vertex(*v[2]), edges_exact);
  return fixed_opposite_signs(e, true, s, det);
}

// The same miss for a pair that is not plain. The general decision's band fixes the same
// signs (its edges are `e`), whatever the premise, and its result is the shortcut's but
// for the pair's premise. Where a difference is not exact in double, the general decision
// takes its signs from exact rationals (the same signs: the band's contain the exact
// values) and counts that in `exact_path`; so does this.
[[gnu::noinline]] PairResult opposite_miss_not_plain(const Ray& ray, const RayFrame& frame,
                                                     const VertexFrame* const v[3], bool edges_exact,
                                                     const std::int8_t s[3], std::int8_t det, Stats& stats) {
  const PremiseVertex* const pv[3] = {&v[0]->premise, &v[1]->premise, &v[2]->premise};
  PairResult r = opposite_miss_result(s, det);
  r.premise = paper_premise(ray, frame.premise, pv);
  stats.exact_path += !(v[0]->offset_exact & v[1]->offset_exact & v[2]->offset_exact & edges_exact);
  return r;
}

// The shortcut, else the general decision (inlined into both entry points below).
[[gnu::always_inline]] inline PairResult decide(const Ray& ray, const Triangle& tri, const RayFrame& frame,
                                                const VertexFrame* const v[3], const Enc e[3], bool edges_exact,
                                                Stats& stats, EdgeSignMemo* memo) {
  std::int8_t s[3], det;
  bool plain;
  if (robust_opposite_miss(frame, v, e, edges_exact, s, det, plain)) {
    ++stats.pairs;
    if (plain) return opposite_miss_result(s, det);
    return opposite_miss_not_plain(ray, frame, v, edges_exact, s, det, stats);
  }
  return classify_general(ray, tri, frame, v, e, edges_exact, stats, memo);
}

// A lone pair from whole frames, completed from the band's parts already made (new
// frames, each built in place). `ruled_out`: the band leaves a sign undecided or no two
// signs opposite, so the shortcut cannot apply, and the general decision is taken at once.
[[gnu::noinline]] PairResult classify_framed(const Ray& ray, const Triangle& tri, const ShearAxes& ax,
                                             const BandRay& s, const BandVertex b[3], const Enc e[3],
                                             bool ruled_out, Stats& stats) {
  const RayFrame frame = ray_frame_with(ray, ax, s, premise_ray(ray, ax));
  const VertexFrame v[3] = {vertex_frame_with(ray, frame, tri[0], b[0]), vertex_frame_with(ray, frame, tri[1], b[1]),
                            vertex_frame_with(ray, frame, tri[2], b[2])};
  const VertexFrame* const pv[3] = {&v[0], &v[1], &v[2]};
  const bool exact = edges_exact(tri, pv);
  return ruled_out ? classify_general(ray, tri, frame, pv, e, exact, stats)
                   : decide(ray, tri, frame, pv, e, exact, stats, nullptr);
}

// A plain pair the shortcut leaves, decided without frames: a plain pair is inside the
// paper's premise by its moderate-range shortcut (paper_premise) and its differences are
// exact, so this is classify_general without the replay, its signs the band's where it
// fixes them (a robust hit, mostly) and exact predicates on the differences elsewhere.
[[gnu::noinline]] PairResult classify_plain(const Ray& ray, const Triangle& tri, const BandVertex b[3],
                                            const Enc e[3], Stats& stats) {
  ++stats.pairs;
  const BandVertex* const bv[3] = {&b[0], &b[1], &b[2]};
  const Band band = compute_band(ray, bv, e, true);
  Signs s;
  signs_of_exact_differences(ray, tri, nullptr, band, s, nullptr);
  return decide_from_band(ray, tri, bv, Premise{}, band, s, true, stats);
}

// A lone pair once its band is made (`e` its edges, `moderate` whether its nine boxes are,
// `boxes()` the boxes themselves, made only off the shortcut): where the inputs and the
// boxes show the pair plain (`lone_pair_plain`), the shortcut or the decision without
// frames; else the decision from whole frames, which tries the shortcut again from the
// replay where the signs allow it.
template <class Boxes>
[[gnu::always_inline]] inline PairResult lone_pair(const Ray& ray, const Triangle& tri, const ShearAxes& ax,
                                                   const BandRay& s, const Enc e[3], bool moderate,
                                                   const Boxes& boxes, Stats& stats) {
  const bool plain = lone_pair_plain(ray, tri, ax, moderate);
  std::int8_t sign[3], det;
  if (fixed_opposite_signs(e, plain, sign, det)) {
    ++stats.pairs;
    return opposite_miss_result(sign, det);
  }
  const std::array<BandVertex, 3> v = boxes();
  if (plain) return classify_plain(ray, tri, v.data(), e, stats);
  const bool fixed = (sign[0] != 0) & (sign[1] != 0) & (sign[2] != 0) & (det != 0);
  const bool opposite = ((sign[0] > 0) | (sign[1] > 0) | (sign[2] > 0)) & ((sign[0] < 0) | (sign[1] < 0) | (sign[2] < 0));
  return classify_framed(ray, tri, ax, s, v.data(), e, !(fixed & opposite), stats);
}

// The lone pair's band one value at a time.
PairResult classify_lone_scalar(const Ray& ray, const Triangle& tri, Stats& stats) {
  const ShearAxes ax = shear_axes(ray.dir);
  const BandRay s = band_ray(ray, ax);
  const BandVertex v[3] = {band_vertex(ray, ax, s, tri[0]), band_vertex(ray, ax, s, tri[1]),
                           band_vertex(ray, ax, s, tri[2])};
  const Enc e[3] = {band_edge(v[2], v[1]), band_edge(v[0], v[2]), band_edge(v[1], v[0])};
  return lone_pair(ray, tri, ax, s, e, moderate_boxes(v), [&v] { return std::array<BandVertex, 3>{v[0], v[1], v[2]}; },
                   stats);
}

// The same with a lane per vertex and per edge (oracle/band_lanes.h), for a CPU with AVX2.
[[gnu::target("avx2")]] PairResult classify_lone_avx2(const Ray& ray, const Triangle& tri, Stats& stats) {
  const ShearAxes ax = shear_axes(ray.dir);
  const BandRay s = band_ray(ray, ax);
  const LaneBand b = lane_band(ray, tri, ax, s);
  const Enc e[3] = {b.edge(0), b.edge(1), b.edge(2)};
  double lo, hi;
  box_ends(b, lo, hi);
  return lone_pair(ray, tri, ax, s, e, moderate_ends(lo, hi),
                   [&b] { return std::array<BandVertex, 3>{b.vertex(0), b.vertex(1), b.vertex(2)}; }, stats);
}

// Whether the CPU runs AVX2, asked once (the explicit init: a static initialiser may run
// before the CPU model is). A pair classified by another static initialiser before this
// one runs takes the scalar build, with the same result.
bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
const bool kLanes = cpu_has_avx2();

}  // namespace

PairResult classify(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                    const Enc e[3], bool edges_exact, Stats& stats, EdgeSignMemo* memo) {
  return decide(ray, tri, frame, v, e, edges_exact, stats, memo);
}

bool oracle_lanes_available() { return kLanes; }

PairResult classify_lone(const Ray& ray, const Triangle& tri, OracleBuild build, Stats& stats) {
  if (build == OracleBuild::lanes && kLanes) return classify_lone_avx2(ray, tri, stats);
  return classify_lone_scalar(ray, tri, stats);
}

PairResult classify(const Ray& ray, const Triangle& tri, Stats& stats) {
  return kLanes ? classify_lone_avx2(ray, tri, stats) : classify_lone_scalar(ray, tri, stats);
}

PairResult classify(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                    Stats& stats) {
  const Enc e[3] = {band_edge(v[2]->band, v[1]->band), band_edge(v[0]->band, v[2]->band),
                    band_edge(v[1]->band, v[0]->band)};
  return decide(ray, tri, frame, v, e, edges_exact(tri, v), stats, nullptr);
}

PairResult classify_general(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                            const Enc e[3], bool edges_exact, Stats& stats, EdgeSignMemo* memo) {
  ++stats.pairs;
  const PremiseVertex* const pv[3] = {&v[0]->premise, &v[1]->premise, &v[2]->premise};
  const Premise premise = paper_premise(ray, frame.premise, pv);
  const BandVertex* const bv[3] = {&v[0]->band, &v[1]->band, &v[2]->band};
  const Band b = compute_band(ray, bv, e, premise.holds());
  Signs s;
  const bool differences_exact = signs_filtered(ray, tri, v, edges_exact, b, s, memo);
  if (!differences_exact) {
    ++stats.exact_path;
    s = signs_exact(ray, tri);
  }
  return decide_from_band(ray, tri, bv, premise, b, s, differences_exact, stats);
}

std::optional<std::string> exact_plane_t(const Ray& ray, const Triangle& tri) {
  const Signs s = signs_exact(ray, tri);
  if (s.degenerate || s.dn == 0) return std::nullopt;
  std::ostringstream os;
  os << exact_t(ray, tri);
  return os.str();
}

IntervalSelfCheck interval_self_check() {
  IntervalSelfCheck r;
  struct Probe {
    const char* what;
    Q exact;
    std::pair<double, double> enclosure;
  };
  std::vector<Probe> probes;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const I one(1.0), two(2.0), three(3.0), tenth(0.1), tiny(0x1p-149);
    const I a = one / three, b = two / three - one / three, c = tenth * three, d = tiny / three;
    probes.push_back({"1/3", Q(1) / Q(3), {a.inf(), a.sup()}});
    probes.push_back({"2/3 - 1/3", Q(1) / Q(3), {b.inf(), b.sup()}});
    probes.push_back({"0.1 * 3 (0.1 as the double)", Q(0.1) * Q(3), {c.inf(), c.sup()}});
    probes.push_back({"2^-149 / 3", Q(0x1p-149) / Q(3), {d.inf(), d.sup()}});
  }
  for (const Probe& p : probes) {
    ++r.checked;
    const bool in = Q(p.enclosure.first) <= p.exact && p.exact <= Q(p.enclosure.second);
    r.contained += in;
    if (!in && r.detail.empty()) r.detail = std::string(p.what) + " is not inside its enclosure";
  }
  return r;
}

}  // namespace wtcheck::oracle
