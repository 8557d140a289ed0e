// The band of a lone pair (oracle::classify) with a lane per vertex and a lane per edge:
// four lanes of double, lane 3 a copy of vertex 0 (for the edges, a copy of edge 0's
// ends; never read). Only for functions built for AVX2 (oracle.cpp dispatches on the CPU):
// on the 16-byte baseline these lanes are slower than the scalar band. Each lane is
// band_box's and band_edge's own arithmetic (oracle/band.h), so it has the bits of the
// scalar box or edge enclosure (tests/test_oracle_frames.cpp).
#pragma once

#include "geometry/lanes.h"
#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/triangle.h"
#include "oracle/band.h"

namespace wtcheck::oracle {

#define WTCHECK_AVX2 [[gnu::always_inline, gnu::target("avx2")]] inline

struct LaneBand {
  BoxOf<lanes::D4> v;  // vertex i in lane i
  EncOf<lanes::D4> e;  // edge k (opposite vertex k) in lane k
  BandVertex vertex(int i) const { return {{v.x.m[i], v.x.r[i]}, {v.y.m[i], v.y.r[i]}, {v.z.m[i], v.z.r[i]}}; }
  Enc edge(int k) const { return {e.m[k], e.r[k]}; }
};

// The three vertices' coordinates on axis k widened to double, one per lane (vertex 0 again
// in lane 3).
WTCHECK_AVX2 lanes::D4 coordinate_lanes(const Triangle& tri, int k) {
  return lanes::D4{double(tri[0][k]), double(tri[1][k]), double(tri[2][k]), double(tri[0][k])};
}
// The lanes of a box in the order (i0, i1, i2, 3).
template <int I0, int I1, int I2>
WTCHECK_AVX2 EncOf<lanes::D4> permuted(const EncOf<lanes::D4>& c) {
  return {__builtin_shufflevector(c.m, c.m, I0, I1, I2, 3), __builtin_shufflevector(c.r, c.r, I0, I1, I2, 3)};
}
template <int I0, int I1, int I2>
WTCHECK_AVX2 BoxOf<lanes::D4> permuted(const BoxOf<lanes::D4>& b) {
  return {permuted<I0, I1, I2>(b.x), permuted<I0, I1, I2>(b.y), permuted<I0, I1, I2>(b.z)};
}

WTCHECK_AVX2 LaneBand lane_band(const Ray& ray, const Triangle& tri, const ShearAxes& ax, const BandRay& s) {
  LaneBand b;
  b.v = band_box(coordinate_lanes(tri, ax.kx) - double(ray.org[ax.kx]), coordinate_lanes(tri, ax.ky) - double(ray.org[ax.ky]),
                 coordinate_lanes(tri, ax.kz) - double(ray.org[ax.kz]), s);
  // Edge k runs from vertex k + 2 to vertex k + 1.
  b.e = band_edge(permuted<2, 0, 1>(b.v), permuted<1, 2, 0>(b.v));
  return b;
}

// The smallest lower and the largest upper end of the nine boxes' magnitudes (lane 3
// repeats lane 0), for moderate_ends (oracle/frame.h).
WTCHECK_AVX2 lanes::D4 lower_ends(const EncOf<lanes::D4>& c) { return abs_of(c.m) - c.r; }
WTCHECK_AVX2 lanes::D4 upper_ends(const EncOf<lanes::D4>& c) { return abs_of(c.m) + c.r; }
WTCHECK_AVX2 lanes::D4 lane_min(const lanes::D4& p, const lanes::D4& q) { return p < q ? p : q; }
WTCHECK_AVX2 lanes::D4 lane_max(const lanes::D4& p, const lanes::D4& q) { return p > q ? p : q; }
WTCHECK_AVX2 void box_ends(const LaneBand& b, double& lo, double& hi) {
  const lanes::D4 l = lane_min(lane_min(lower_ends(b.v.x), lower_ends(b.v.y)), lower_ends(b.v.z));
  const lanes::D4 h = lane_max(lane_max(upper_ends(b.v.x), upper_ends(b.v.y)), upper_ends(b.v.z));
  const double l01 = l[0] < l[1] ? l[0] : l[1], l23 = l[2] < l[3] ? l[2] : l[3];
  const double h01 = h[0] > h[1] ? h[0] : h[1], h23 = h[2] > h[3] ? h[2] : h[3];
  lo = l01 < l23 ? l01 : l23;
  hi = h01 > h23 ? h01 : h23;
}

#undef WTCHECK_AVX2

}  // namespace wtcheck::oracle
