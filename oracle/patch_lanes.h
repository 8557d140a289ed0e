// The screen over a patch (oracle/classify_each.cpp) in lanes, for functions built for
// AVX2: four vertices at a time, then four triangles at a time. Each lane does the
// scalar screen's arithmetic operation by operation (band_box, band_summary, screen_cross
// and band_det in oracle/band.h; the premise's vertex stage in oracle/premise_stages.h;
// float_scale, close_to_origin and exact_difference in oracle/frame.h), so a triangle the lanes decide has the scalar screen's signs, bit for
// bit (tests/test_patch_lanes.cpp). What a vertex's lanes keep is what the screen reads
// of it; a triangle the screen leaves gets whole frames afterwards.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <immintrin.h>
#include <type_traits>

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "oracle/band.h"
#include "oracle/frame.h"
#include "oracle/premise_stages.h"

namespace wtcheck::oracle::patch_lanes {

#define WTCHECK_AVX2 [[gnu::always_inline, gnu::target("avx2")]] inline

using lanes::D4;
using lanes::F4;
using lanes::I4;

// What the screen reads of a vertex: its box's x and y midpoints and its summary, with a
// NaN for `mu` where the vertex is not plain (plain_vertex). A NaN `mu` makes both of
// the vertex's edges' radii NaN, which fix no sign, so the screen leaves every triangle
// of a vertex that is not plain, as the scalar screen does by plain_pair.
struct ScreenPoint {
  double v[4];  // x, y, mu, rho2, loaded and stored whole (load_point, store_point)
};

// The ray's constants the vertex lanes read, on the shear axes (kx, ky, kz).
struct RayConstants {
  double o[3];   // the origin, widened
  float of[3];   // the origin
  int org_scale[3];
  BandRay band;
  PremiseRay premise;
};
inline RayConstants ray_constants(const Ray& ray, const RayFrame& f) {
  const int k[3] = {f.ax.kx, f.ax.ky, f.ax.kz};
  RayConstants c{{}, {}, {}, f.band, f.premise};
  for (int i = 0; i < 3; ++i) {
    c.o[i] = double(ray.org[k[i]]);
    c.of[i] = ray.org[k[i]];
    c.org_scale[i] = f.org_scale[k[i]];
  }
  return c;
}

// A point as one 32-byte load or store (no alignment needed): a copy through narrower
// moves would make the wide reload wait on store forwarding.
WTCHECK_AVX2 D4 load_point(const ScreenPoint& p) { return _mm256_loadu_pd(p.v); }
WTCHECK_AVX2 void store_point(ScreenPoint& p, const D4& v) { _mm256_storeu_pd(p.v, v); }

template <class L, class S>
WTCHECK_AVX2 L splat(S x) {
  return lanes::splat<L>(x);
}
WTCHECK_AVX2 I4 bits(const F4& f) { return I4(f); }
WTCHECK_AVX2 I4 magnitude_bits(const F4& f) { return bits(f) & 0x7fffffff; }
WTCHECK_AVX2 D4 widen(const F4& f) { return __builtin_convertvector(f, D4); }
// A four-lane mask of doubles narrowed to one of ints (lane i to lane i).
WTCHECK_AVX2 I4 narrow(const lanes::MD4& m) { return __builtin_convertvector(m, I4); }

// premise_detail::Screen::mul in lanes: the product, and where it is tiny.
WTCHECK_AVX2 F4 tiny_mul(const F4& a, const F4& b, I4& tiny) {
  const F4 p = a * b;
  tiny |= (magnitude_bits(p) < I4{} + std::int32_t(premise_detail::kFltMinBits)) & (magnitude_bits(a) != 0) &
          (magnitude_bits(b) != 0);
  return p;
}
// premise_detail::moderate in lanes.
WTCHECK_AVX2 I4 moderate(const F4& v) {
  const I4 a = magnitude_bits(v);
  return (a == 0) | ((a >= I4{} + std::bit_cast<std::int32_t>(premise_detail::kModerateLow)) &
                     (a <= I4{} + std::bit_cast<std::int32_t>(premise_detail::kModerateHigh)));
}
// float_scale in lanes.
WTCHECK_AVX2 I4 scale(const F4& f) {
  const I4 biased = (bits(f) >> 23) & 0xff;
  return biased == 0 ? I4{} + 1 : biased;
}
// exact_difference's test in lanes: whether a - b is exact in double.
WTCHECK_AVX2 lanes::MD4 exact_difference(const D4& a, const D4& b) {
  const D4 s = a - b;
  const D4 bv = s - a;
  const D4 av = s - bv;
  return (a - av) + (-b - bv) == 0.0;
}

// A 4 x 4 transpose: lane l of r[k] to lane k of the result's l.
WTCHECK_AVX2 void transpose(D4 r[4]) {
  const D4 t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const D4 t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}
// The scale ranges of the vertices seen so far, per shear axis.
struct ScaleLanes {
  I4 lo[3] = {I4{} + 255, I4{} + 255, I4{} + 255}, hi[3] = {};
};

// Four vertices (`q`, their coordinates read on the shear axes `axis`): their points into
// `out`, their scales into `range`. The plain test is plain_vertex's: the offset from the
// origin exact (by the scales, else by TwoSum), the vertex stage moderate and not tiny.
WTCHECK_AVX2 void screen_points(const RayConstants& c, const int axis[3], const Vec3f* const q[4],
                                ScreenPoint out[4], ScaleLanes& range) {
  F4 f[3];
  for (int k = 0; k < 3; ++k) f[k] = F4{(*q[0])[axis[k]], (*q[1])[axis[k]], (*q[2])[axis[k]], (*q[3])[axis[k]]};
  const D4 X = widen(f[0]) - c.o[0], Y = widen(f[1]) - c.o[1], Z = widen(f[2]) - c.o[2];
  const BoxOf<D4> box = band_box(X, Y, Z, c.band);
  const D4 ax = abs_of(box.x.m) + box.x.r, ay = abs_of(box.y.m) + box.y.r;
  // band_summary, with a comparison for fmax: the two differ only on a NaN (no -0 arises:
  // each is a magnitude plus a radius), and a vertex with a NaN box is not plain.
  const D4 mu = ax > ay ? ax : ay;
  const D4 rho2 = 2 * (box.x.r > box.y.r ? box.x.r : box.y.r);
  // The premise's vertex stage.
  I4 tiny{};
  const F4 Zf = f[2] - c.of[2];
  const F4 px = (f[0] - c.of[0]) - tiny_mul(splat<F4>(c.premise.Sx), Zf, tiny);
  const F4 py = (f[1] - c.of[1]) - tiny_mul(splat<F4>(c.premise.Sy), Zf, tiny);
  const F4 pz = tiny_mul(splat<F4>(c.premise.Sz), Zf, tiny);
  // The offsets' exactness, and the scales. A lane's offset is exact where its scales are
  // close or else by TwoSum, which therefore runs only for a group with a lane not close.
  I4 close = I4{} - 1;
  for (int k = 0; k < 3; ++k) {
    const I4 s = scale(f[k]);
    const I4 d = s - c.org_scale[k];
    close &= (d >= -kExactScaleGap) & (d <= kExactScaleGap) & (s != 255);
    range.lo[k] = s < range.lo[k] ? s : range.lo[k];
    range.hi[k] = s > range.hi[k] ? s : range.hi[k];
  }
  I4 exact = close;
  if (__builtin_ia32_movmskps(F4(close)) != 0xf) {
    lanes::MD4 twosum = D4{} == D4{};
    for (int k = 0; k < 3; ++k) twosum &= exact_difference(widen(f[k]), splat<D4>(c.o[k]));
    exact |= narrow(twosum);
  }
  const I4 plain = exact & moderate(px) & moderate(py) & moderate(pz) & ~tiny;
  const lanes::MD4 plain_d = __builtin_convertvector(plain, lanes::MD4) != 0;
  const D4 mu_or_nan = plain_d ? mu : splat<D4>(__builtin_nan(""));
  D4 r[4] = {box.x.m, box.y.m, mu_or_nan, rho2};
  transpose(r);
  for (int l = 0; l < 4; ++l) store_point(out[l], r[l]);
}

// Whether every axis's scale range is within kExactScaleGap (ScaleRange::edges_exact).
WTCHECK_AVX2 bool edges_exact(const ScaleLanes& r) {
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    int lo = r.lo[k][0], hi = r.hi[k][0];
    for (int l = 1; l < 4; ++l) {
      lo = r.lo[k][l] < lo ? r.lo[k][l] : lo;
      hi = r.hi[k][l] > hi ? r.hi[k][l] : hi;
    }
    exact &= hi - lo <= kExactScaleGap;
  }
  return exact;
}

// Four vertices' points, one per lane.
struct PointLanes {
  D4 x, y;
  SummaryOf<D4> s;
};
WTCHECK_AVX2 PointLanes point_lanes(const ScreenPoint* const q[4]) {
  D4 r[4] = {load_point(*q[0]), load_point(*q[1]), load_point(*q[2]), load_point(*q[3])};
  transpose(r);
  return {r[0], r[1], {r[2], r[3]}};
}

// The screen's decision on four triangles, lane i from corner points `v[c][i]`: bit i of
// `applies` where fixed_opposite_signs holds on the screened edges (the pair's plainness
// besides its vertices' is the caller's), and each lane's positive signs as the index of
// its result. Both are made in the lanes, with one mask moved out of them.
struct Decision {
  unsigned applies = 0;
  // Lane l's index of kOppositeMiss (below): bit k where edge k is positive (k < 3), bit 3
  // where the determinant is. Meaningful for a lane the screen decided, whose signs are
  // all fixed (a sign not positive is then negative).
  std::int64_t pattern[4] = {};
  unsigned sign_pattern(unsigned l) const { return unsigned(pattern[l]); }
};
WTCHECK_AVX2 unsigned lane_bits(const lanes::MD4& m) { return unsigned(__builtin_ia32_movmskpd256(D4(m))); }
WTCHECK_AVX2 Decision screen_triangles(const ScreenPoint* const v[3][4]) {
  using lanes::MD4;
  const PointLanes a = point_lanes(v[0]), b = point_lanes(v[1]), c = point_lanes(v[2]);
  // Edge k runs from vertex k + 2 to vertex k + 1 (screen_opposite_miss's order).
  const EncOf<D4> e[3] = {screen_cross(c.x, c.y, c.s, b.x, b.y, b.s), screen_cross(a.x, a.y, a.s, c.x, c.y, c.s),
                          screen_cross(b.x, b.y, b.s, a.x, a.y, a.s)};
  MD4 pos[3], neg[3];
  for (int k = 0; k < 3; ++k) {
    pos[k] = e[k].m - e[k].r > 0.0;
    neg[k] = e[k].m + e[k].r < 0.0;
  }
  const EncOf<D4> det = band_det(e);
  const MD4 det_pos = det.m - det.r > 0.0, det_neg = det.m + det.r < 0.0;
  const MD4 applies = (pos[0] | pos[1] | pos[2]) & (neg[0] | neg[1] | neg[2]) & (pos[0] | neg[0]) &
                      (pos[1] | neg[1]) & (pos[2] | neg[2]) & (det_pos | det_neg);
  Decision d;
  d.applies = lane_bits(applies);
  // A mask's lane is all ones where its comparison holds.
  const MD4 pattern = (pos[0] & 1) | (pos[1] & 2) | (pos[2] & 4) | (det_pos & 8);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(d.pattern), __m256i(pattern));
  return d;
}

// The shortcut's result (opposite_miss_result) for each pattern of fixed signs, by the
// index bit k where edge k is positive (k < 3) and bit 3 where the determinant is: a copy
// of a whole result is cheaper than its fields one by one.
struct OppositeMissResults {
  PairResult r[16];
  OppositeMissResults() {
    for (unsigned i = 0; i < 16; ++i) {
      std::int8_t s[3];
      for (unsigned k = 0; k < 3; ++k) s[k] = (i >> k) & 1u ? 1 : -1;
      r[i] = opposite_miss_result(s, (i >> 3) & 1u ? 1 : -1);
    }
  }
};
inline const OppositeMissResults kOppositeMiss;

// Result `pattern` of the table into `out` (storage for a result), as one 32-byte load and
// store: a result is trivially copyable, and copied whole it is the table's.
static_assert(sizeof(PairResult) == 32 && std::is_trivially_copyable_v<PairResult>);
WTCHECK_AVX2 void store_opposite_miss(PairResult* out, unsigned pattern) {
  const __m256i r = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&kOppositeMiss.r[pattern]));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), r);
}

#undef WTCHECK_AVX2

}  // namespace wtcheck::oracle::patch_lanes
