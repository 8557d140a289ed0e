// The parts of the oracle's work that depend on the ray alone or on one vertex (the
// per-ray precalculation apart from the per-triangle decision): the shear axes and
// constants, and each vertex's band enclosure and float sheared coordinates. Triangles of
// one case that share a vertex share its frame; the decision made from frames is the one
// `classify` makes from the pair. A vertex frame holds only what every pair reads;
// what the rarer exact paths need is computed there from the pair.
#pragma once

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geometry/lanes.h"
#include "geometry/one_branch.h"
#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/vec3.h"
#include "oracle/band.h"
#include "oracle/oracle.h"
#include "oracle/premise.h"
#include "oracle/premise_stages.h"

namespace wtcheck::oracle {

struct RayFrame {
  ShearAxes ax;
  BandRay band;
  PremiseRay premise;
  // The float scale of each coordinate of the origin (float_scale), with an infinity's or a
  // NaN's put out of reach of every vertex's (see close_to_origin).
  int org_scale[3] = {};
};

struct VertexFrame {
  BandVertex band;
  PremiseVertex premise;
  bool offset_exact = false;  // the vertex minus the origin is exact in double, on each axis
  std::uint8_t scale[3] = {};  // float_scale of each coordinate
};


// a - b in double, and whether that double is exact (the TwoSum error term is zero).
inline bool exact_difference(double a, double b, double& out) {
  const double s = a - b;
  const double bv = s - a;
  const double av = s - bv;
  out = s;
  return (a - av) + (-b - bv) == 0.0;
}

// A float's binary exponent, biased, with zeros and subnormals at 1 (their last bit is
// 2^-149, as a normal float's of biased exponent 1). Two floats whose scales differ by
// at most 28 have an exact difference in double: both are multiples of the smaller's
// last bit, 2^(s - 150), and the difference is below 2^(S - 125), so it spans at most
// S - s + 25 <= 53 bits.
inline std::uint8_t float_scale(float f) {
  const std::uint32_t biased = (std::bit_cast<std::uint32_t>(f) >> 23) & 0xffu;
  return std::uint8_t(biased == 0 ? 1 : biased);
}
constexpr int kExactScaleGap = 28;

// Whether B - A and C - A are exact in double on every axis: by the scales where they are
// close enough, by TwoSum otherwise. Meaningful beside exact offsets from the origin only
// (which no infinity or NaN has): every use of it also requires those.
inline bool edges_exact(const Triangle& tri, const VertexFrame* const v[3]) {
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    const int a = v[0]->scale[k], b = v[1]->scale[k], c = v[2]->scale[k];
    if (std::max({a, b, c}) - std::min({a, b, c}) <= kExactScaleGap) continue;
    double d;
    exact &= exact_difference(tri[1][k], tri[0][k], d);
    exact &= exact_difference(tri[2][k], tri[0][k], d);
  }
  return exact;
}

// The float scales' range over a patch's vertices, on each axis. Where it is within
// kExactScaleGap on every axis, so is each triangle's (edges_exact's rule), and every
// B - A and C - A of the patch is exact in double: no triangle is checked again.
struct ScaleRange {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  void add(const VertexFrame& v) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], int(v.scale[k]));
      hi[k] = std::max(hi[k], int(v.scale[k]));
    }
  }
  bool edges_exact() const {
    return (hi[0] - lo[0] <= kExactScaleGap) & (hi[1] - lo[1] <= kExactScaleGap) & (hi[2] - lo[2] <= kExactScaleGap);
  }
};

// The axes are made in place and read from there, not copied (a copy would reload their
// narrow stores wider, which stalls store forwarding). `ray_frame_with` completes the
// band's part of a frame already made (a lone pair's, oracle.cpp).
inline RayFrame ray_frame_with(const Ray& ray, const ShearAxes& ax, const BandRay& band, const PremiseRay& premise) {
  RayFrame f{ax, band, premise, {}};
  for (int k = 0; k < 3; ++k) {
    const int o = float_scale(ray.org[k]);
    f.org_scale[k] = o == 255 ? -1000 : o;
  }
  return f;
}
inline RayFrame make_ray_frame(const Ray& ray) {
  const ShearAxes ax = shear_axes(ray.dir);
  return ray_frame_with(ray, ax, band_ray(ray, ax), premise_ray(ray, ax));
}

// Whether a vertex coordinate of scale `s` differs from the origin's exactly in double by
// the scale rule: the scales within kExactScaleGap, neither an infinity's nor a NaN's (255;
// their difference is no finite double).
inline bool close_to_origin(int s, int org_scale) {
  return (unsigned(s - org_scale + kExactScaleGap) <= unsigned(2 * kExactScaleGap)) & (s != 255);
}

// Built as one prvalue, its parts initialised in place: the callers construct it where
// it is kept (no copy of a just-written frame, whose narrow stores a wide reload would
// stall on). The offset from the origin is exact by the scales where they are close
// enough (nearly always), by TwoSum otherwise. `vertex_frame_with` completes a band box
// already made.
inline VertexFrame vertex_frame_with(const Ray& ray, const RayFrame& f, const Vec3f& p, const BandVertex& band) {
  const std::uint8_t scale[3] = {float_scale(p[0]), float_scale(p[1]), float_scale(p[2])};
  bool close = true;
  for (int k = 0; k < 3; ++k) close &= close_to_origin(scale[k], f.org_scale[k]);
  bool exact = true;
  if (!one_branch(close)) {
    double offset;
    for (int k = 0; k < 3; ++k) exact &= exact_difference(p[k], ray.org[k], offset);
  }
  return VertexFrame{band, premise_vertex(ray, f.ax, f.premise, p), exact, {scale[0], scale[1], scale[2]}};
}
inline VertexFrame make_vertex_frame(const Ray& ray, const RayFrame& f, const Vec3f& p) {
  return vertex_frame_with(ray, f, p, band_vertex(ray, f.ax, f.band, p));
}

// A sufficient condition for a lone pair to be plain (`plain_pair`: the differences from
// the origin and B - A, C - A exact in double, the range moderate, no tiny shear
// constant, each vertex's float sheared coordinates 0 or moderate, no tiny product) from
// the inputs and the band's boxes, without the float replay (neither the ray's divisions
// nor the vertices' stages) or the float scales (docs/band.md, "Plain from the boxes").
// False says nothing.
//
// Exact differences: on each axis the origin's and the vertices' coordinates are finite
// and within a factor 2^27 of each other in magnitude (or all zero), so their float scales
// differ by at most 28 (kExactScaleGap). Four lanes, one per axis and one of zeros.
[[gnu::always_inline]] inline bool coordinates_close(const Ray& ray, const Triangle& tri) {
  using lanes::F4;
  const auto magnitude = [](const Vec3f& p) { return lanes::magnitude(F4{p[0], p[1], p[2], 0.0f}); };
  const F4 o = magnitude(ray.org), a = magnitude(tri[0]), b = magnitude(tri[1]), c = magnitude(tri[2]);
  const F4 hi0 = o > a ? o : a, hi1 = b > c ? b : c, lo0 = o < a ? o : a, lo1 = b < c ? b : c;
  const F4 hi = hi0 > hi1 ? hi0 : hi1, lo = lo0 < lo1 ? lo0 : lo1;
  const lanes::M4 close = (hi <= lanes::splat<F4>(FLT_MAX)) & (lo >= hi * lanes::splat<F4>(0x1p-27f));
  return lanes::lane_bits(close) == 0xfu;
}
// Moderate boxes: each box holds the kernel's float coordinate where 1 / Dz is finite in
// float, so a box of magnitudes within [2^-15, 2^15] holds a moderate one. The nine boxes
// of a pair are tested by the smallest lower and the largest upper end of their
// magnitudes (`moderate_ends`: two comparisons, not eighteen). That needs finite boxes,
// which the other conditions of `lone_pair_plain` give: the coordinates are finite
// (coordinates_close), so is 1 / Dz (plain_ray), and a minor direction component that is
// not a NaN is at most the major one (the shear axes' rule), so each shear constant is
// finite too.
inline bool moderate_ends(double lo, double hi) { return (lo >= 0x1p-15) & (hi <= 0x1p15); }
inline bool moderate_boxes(const BandVertex v[3]) {
  double lo = INFINITY, hi = 0.0;
  for (int i = 0; i < 3; ++i)
    for (const Enc& c : {v[i].x, v[i].y, v[i].z}) {
      const double a = std::fabs(c.m), l = a - c.r, h = a + c.r;
      lo = l < lo ? l : lo;
      hi = h > hi ? h : hi;
    }
  return moderate_ends(lo, hi);
}
// A sufficient condition for the ray's stage (premise_ray) to be plain, without its
// three divisions: the range is moderate, and |Dz| lies in [2^-125, 2^24] while each minor
// component is 0 or at least 2^-100 in magnitude (a NaN is neither). Then 1 / Dz lies in
// [2^-24, 2^125] and |Dx / Dz|, |Dy / Dz| (at most 1 by the axes' rule) are 0 or at least
// 2^-124: no shear constant is tiny or infinite however it rounds. The bound on the minor
// components also keeps every vertex product from being tiny (docs/band.md).
[[gnu::always_inline]] inline bool plain_ray(const Ray& ray, const ShearAxes& ax) {
  const double dx = std::fabs(double(ray.dir[ax.kx])), dy = std::fabs(double(ray.dir[ax.ky]));
  const double dz = std::fabs(double(ray.dir[ax.kz]));
  const bool minor = ((dx == 0.0) | (dx >= 0x1p-100)) & ((dy == 0.0) | (dy >= 0x1p-100));
  return premise_detail::moderate_range(ray) & (dz >= 0x1p-125) & (dz <= 0x1p24) & minor;
}
// `moderate`: the nine boxes are (moderate_boxes, or the lanes' box_ends).
[[gnu::always_inline]] inline bool lone_pair_plain(const Ray& ray, const Triangle& tri, const ShearAxes& ax,
                                                   bool moderate) {
  return coordinates_close(ray, tri) & plain_ray(ray, ax) & moderate;
}

// The shortcut for robust misses by opposite signs (oracle.cpp) through the screen
// (band.h), without the band's own radii: each edge's midpoint is band_edge's and its
// radius no smaller, so where the screen fixes every sign and the determinant's, they are
// the band's, and the result is the shortcut's. What it leaves goes to the band itself
// (`classify_unscreened`).
struct ScreenedMiss {
  bool applies = false;
  bool edges_exact = false;  // B - A and C - A are exact in double
  std::int8_t s[3] = {0, 0, 0};  // the edge signs, when it applies
  std::int8_t det = 0;           // the determinant's sign, when it applies
};
// What the screen reads of a vertex besides its box: the box's summary (band.h), and
// whether the vertex is plain: its offset from the origin is exact, and the vertex stage
// of the paper's float computation stays normal and of moderate magnitude.
struct ScreenVertex {
  BandSummary summary;
  bool plain = false;
};
// Whether a vertex is plain: its offset from the origin is exact, and its stage of the
// paper's float computation stays normal and of moderate magnitude.
inline bool plain_vertex(const VertexFrame& v) { return v.offset_exact & v.premise.moderate & !v.premise.tiny; }
inline ScreenVertex screen_vertex(const VertexFrame& v) { return {band_summary(v.band), plain_vertex(v)}; }
// Whether a pair is plain: the ray's range is moderate, its shear constants stay normal,
// every vertex is plain (`plain_vertices`, plain_vertex of each), and B - A and C - A are
// exact in double.
[[gnu::always_inline]] inline bool plain_pair(const RayFrame& frame, bool plain_vertices, bool edges_exact) {
  return edges_exact & frame.premise.moderate_range & !frame.premise.tiny & plain_vertices;
}
// The test of the shortcut for robust misses by opposite signs on three edge enclosures:
// every edge sign fixed, two of them opposite, the determinant's fixed, the pair plain.
// `s` and `det` get the signs whatever the answer (0: undecided). Computed whole and
// tested once: the signs look random from pair to pair and from triangle to triangle of
// a mesh (geometry/one_branch.h).
[[gnu::always_inline]] inline bool fixed_opposite_signs(const Enc e[3], bool plain, std::int8_t s[3],
                                                        std::int8_t& det) {
  bool p[3], n[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = e[k].m - e[k].r > 0.0;
    n[k] = e[k].m + e[k].r < 0.0;
    s[k] = std::int8_t(int(p[k]) - int(n[k]));
  }
  const Enc d = band_det(e);
  const bool dp = d.m - d.r > 0.0, dn = d.m + d.r < 0.0;
  det = std::int8_t(int(dp) - int(dn));
  return one_branch(plain & (p[0] | p[1] | p[2]) & (n[0] | n[1] | n[2]) & (p[0] | n[0]) & (p[1] | n[1]) &
                    (p[2] | n[2]) & (dp | dn));
}
// `sv[i]` is screen_vertex(*v[i]).
[[gnu::always_inline]] inline ScreenedMiss screen_opposite_miss(const RayFrame& frame, const VertexFrame* const v[3],
                                                                const ScreenVertex* const sv[3], bool edges_exact) {
  const Enc e[3] = {screen_edge(v[2]->band, sv[2]->summary, v[1]->band, sv[1]->summary),
                    screen_edge(v[0]->band, sv[0]->summary, v[2]->band, sv[2]->summary),
                    screen_edge(v[1]->band, sv[1]->summary, v[0]->band, sv[0]->summary)};
  ScreenedMiss m;
  m.edges_exact = edges_exact;
  m.applies = fixed_opposite_signs(e, plain_pair(frame, sv[0]->plain & sv[1]->plain & sv[2]->plain, edges_exact),
                                   m.s, m.det);
  return m;
}
// Its result, returned through the caller's storage (a copy of a just-written result
// would stall on store forwarding). Inline, so that the signs stay in registers: read
// back from the caller's narrow stores, they stall the same way. The signs are exact
// (the band's enclosures contain the exact values); a fixed opposite pair puts the line
// outside.
[[gnu::always_inline]] inline PairResult opposite_miss_result(const std::int8_t s[3], std::int8_t det) {
  PairResult r;
  r.category = Category::outside;
  for (int k = 0; k < 3; ++k) {
    r.edge_sign[k] = s[k];
    r.edge_robust[k] = RobustSign(s[k]);  // -1, 0 or +1
  }
  r.facing = det;
  r.facing_robust = true;
  return r;
}
// The exact edge signs the triangles of one patch have computed under one ray, by the
// frames of the edge's two ends (a patch has one frame per vertex): the two triangles of a
// shared edge compute its exact sign once. An edge's sign is that of det[D, a - o, b - o],
// which swapping its ends negates exactly. It also keeps, for the vertices asked about,
// whether the ray's line goes through them: then every edge at the vertex has the sign 0.
// The last kCapacity edges are kept (the two triangles of a shared edge are mostly
// decided one soon after the other: a fan's spoke, a strip's rung), searched newest first
// and only where a 64-bit filter of the edges kept so far has the edge's bit; up to
// kCapacity vertices are kept, more are computed each time.
class EdgeSignMemo {
 public:
  // The sign of the edge from `a` to `b`: the one kept, else `exact()`, kept.
  template <class Exact>
  int sign(const VertexFrame* a, const VertexFrame* b, const Exact& exact) {
    const bool swapped = b < a;
    const VertexFrame* const lo = swapped ? b : a;
    const VertexFrame* const hi = swapped ? a : b;
    const std::uint64_t bit = filter_bit(lo, hi);
    if (seen_ & bit) {
      const int kept = n_ < kCapacity ? n_ : kCapacity;
      for (int j = 1; j <= kept; ++j) {
        const int i = (n_ - j) & (kCapacity - 1);
        if (lo_[i] == lo && hi_[i] == hi) return swapped ? -sign_[i] : sign_[i];
      }
    }
    const int s = exact();
    const int i = n_++ & (kCapacity - 1);
    lo_[i] = lo;
    hi_[i] = hi;
    sign_[i] = std::int8_t(swapped ? -s : s);
    seen_ |= bit;
    return s;
  }
  // Whether the ray's line goes through the vertex of frame `v` (its offset from the origin
  // parallel to the direction, exactly): the one kept, else `through()`, kept.
  template <class Through>
  bool on_line(const VertexFrame* v, const Through& through) {
    for (int i = 0; i < vertices_; ++i)
      if (vertex_[i] == v) return on_line_[i];
    const bool on = through();
    if (vertices_ < kCapacity) {
      vertex_[vertices_] = v;
      on_line_[vertices_++] = on;
    }
    return on;
  }
  static constexpr int kCapacity = 32;  // a power of two
  static_assert((kCapacity & (kCapacity - 1)) == 0);

 private:
  // A bit of 64 for an edge: a bit not set in `seen_` means the edge was never kept.
  static std::uint64_t filter_bit(const VertexFrame* lo, const VertexFrame* hi) {
    const std::uint64_t h = (std::uint64_t(reinterpret_cast<std::uintptr_t>(lo)) * 0x9E3779B97F4A7C15ull) ^
                            std::uint64_t(reinterpret_cast<std::uintptr_t>(hi));
    return 1ull << ((h * 0xBF58476D1CE4E5B9ull) >> 58);
  }
  std::uint64_t seen_ = 0;
  const VertexFrame* lo_[kCapacity];
  const VertexFrame* hi_[kCapacity];
  std::int8_t sign_[kCapacity];
  int n_ = 0;
  const VertexFrame* vertex_[kCapacity];
  bool on_line_[kCapacity];
  int vertices_ = 0;
};

// The decision for a pair the screen leaves: the shortcut on the band's own enclosures,
// else the general decision. `memo`, where given, shares exact edge signs between the
// triangles of the patch it belongs to.
PairResult classify_unscreened(const Ray& ray, const Triangle& tri, const RayFrame& frame,
                               const VertexFrame* const v[3], bool edges_exact, Stats& stats,
                               EdgeSignMemo* memo = nullptr);

// The decision from the frames and the triangle's three edge enclosures, e[k] for the
// edge opposite vertex k (band_edge(v[k + 2], v[k + 1])); `edges_exact`: B - A and C - A
// are exact in double. Equal to `classify(ray, tri, frame, v, stats)`.
PairResult classify(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                    const Enc e[3], bool edges_exact, Stats& stats, EdgeSignMemo* memo = nullptr);
// The same without the shortcut for robust misses by opposite signs (oracle.cpp), which
// the tests hold it to.
PairResult classify_general(const Ray& ray, const Triangle& tri, const RayFrame& frame,
                            const VertexFrame* const v[3], const Enc e[3], bool edges_exact, Stats& stats,
                            EdgeSignMemo* memo = nullptr);

// The oracle's two builds: one value at a time, or in four-double lanes where the CPU has
// AVX2 (`oracle_lanes_available`, oracle.h). `classify(ray, tri, stats)` and
// `classify_each(ray, tris, ids, out, stats)` take the lanes where they can; `lanes` falls
// back to `scalar` where the CPU has no AVX2. The two give the same results.
enum class OracleBuild { scalar, lanes };
// A lone pair's decision (`classify(ray, tri, stats)`), its band a lane per vertex and per
// edge in the lanes build (oracle/band_lanes.h).
PairResult classify_lone(const Ray& ray, const Triangle& tri, OracleBuild build, Stats& stats);
// A patch's decisions (`classify_each(ray, tris, ids, out, stats)`), its screen four
// vertices and then four triangles at a time in the lanes build (oracle/patch_lanes.h).
void classify_each(const Ray& ray, std::span<const Triangle> tris, const PatchIds& ids, OracleBuild build,
                   std::span<PairResult> out, Stats& stats);
// How many patches this thread has screened in lanes so far (the others took the scalar
// path: a small patch, no AVX2, the scalar build asked for, or a ray or scale range the
// screen cannot use).
std::uint64_t lane_patches_screened();

// An enclosure of t = (a . n) / (d . n) in double under the default rounding mode, for a
// pair whose differences a = A - o, B - A and C - A are exact in double (docs/band.md,
// "The exact t"); [-1, 1] when d . n or a . n may be 0 or their bounds are too wide.
std::pair<double, double> t_enclosure(const Ray& ray, const Triangle& tri);
// The same for a ray whose line goes through vertex `vertex` of a triangle whose plane it
// does not lie in (two edge signs 0, docs/band.md): t = (p_k - o_k) / D_k, on the axis of
// D's largest component, whose difference must be exact in double.
std::pair<double, double> vertex_t_enclosure(const Ray& ray, const Triangle& tri, int vertex);

}  // namespace wtcheck::oracle
