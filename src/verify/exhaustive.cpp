#include "verify/exhaustive.h"

// Before anything that instantiates the kernel with LowFloat<P>: the WiderThan<>
// specialisation and the shear-axes hook live there.
#include "verify/low_precision.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include <boost/multiprecision/gmp.hpp>

#include "kernels/moller_trumbore.h"
#include "kernels/watertight.h"

namespace wtcheck {

std::string_view to_string(ExhaustiveVariant v) {
  switch (v) {
    case ExhaustiveVariant::watertight: return "watertight";
    case ExhaustiveVariant::watertight_no_fallback: return "watertight_no_fallback";
    case ExhaustiveVariant::strict_edges: return "strict_edges";
    case ExhaustiveVariant::fma_edges: return "fma_edges";
    case ExhaustiveVariant::narrow_fallback: return "narrow_fallback";
    case ExhaustiveVariant::moller_trumbore: return "moller_trumbore";
  }
  return "watertight";
}

std::optional<ExhaustiveVariant> exhaustive_variant_from_string(std::string_view s) {
  for (ExhaustiveVariant v :
       {ExhaustiveVariant::watertight, ExhaustiveVariant::watertight_no_fallback, ExhaustiveVariant::strict_edges,
        ExhaustiveVariant::fma_edges, ExhaustiveVariant::narrow_fallback, ExhaustiveVariant::moller_trumbore})
    if (to_string(v) == s) return v;
  return std::nullopt;
}

std::string_view to_string(PatchLocation l) {
  switch (l) {
    case PatchLocation::interior: return "interior";
    case PatchLocation::shared_edge: return "shared_edge";
    case PatchLocation::folded_edge: return "folded_edge";
    case PatchLocation::center_vertex: return "center_vertex";
    case PatchLocation::folded_vertex: return "folded_vertex";
    case PatchLocation::outer_boundary: return "outer_boundary";
    case PatchLocation::none: return "none";
  }
  return "none";
}

bool PrecisionResult::ok() const {
  return cracks == 0 && geometric_misses_exact_transform == 0 && claim1_violations == 0 &&
         (fallback_precision == 0 || false_hits_transformed == 0) &&
         claim2_violations == 0 && claim2_final_sign_violations == 0 && claim3_violations == 0 &&
         decision_mismatches == 0 && classification_mismatches == 0 && crosscheck_mismatches == 0 &&
         unrepresentable_skipped == 0;
}

bool ExhaustiveResult::ok() const {
  return std::all_of(precisions.begin(), precisions.end(), [](const PrecisionResult& p) { return p.ok(); });
}

namespace {

using I64 = std::int64_t;
using I128 = __int128;
using Rational = boost::multiprecision::mpq_rational;

// Every grid coordinate is a multiple of 1/kQ; the judge works on kQ * coordinate.
constexpr I64 kQ = 4;
// P-bit values are judged as integer multiples of 2^-kFixBits (exactness checked).
constexpr int kFixBits = 48;

// ---------------------------------------------------------------------------
// Exact lattice geometry.

struct IVec {
  I64 v[3] = {0, 0, 0};
  I64 operator[](int i) const { return v[i]; }
};
IVec operator+(const IVec& a, const IVec& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
IVec operator-(const IVec& a, const IVec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
IVec operator*(I64 s, const IVec& a) { return {{s * a[0], s * a[1], s * a[2]}}; }

I64 det3(const IVec& a, const IVec& b, const IVec& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
template <class T>
int sgn(const T& x) {
  return x > T(0) ? 1 : (x < T(0) ? -1 : 0);
}

// The dominant axis of an integer direction, as shear_axes picks it (first wins ties).
int dominant_axis(const IVec& d) {
  int kz = 0;
  if (std::llabs(d[1]) > std::llabs(d[kz])) kz = 1;
  if (std::llabs(d[2]) > std::llabs(d[kz])) kz = 2;
  return kz;
}

Vec3f to_float(const IVec& q) { return Vec3f(float(q[0]) / kQ, float(q[1]) / kQ, float(q[2]) / kQ); }

// Edge slot k of a triangle (0 = U, 1 = V, 2 = W) runs from vertex (k + 2) % 3 to (k + 1) % 3:
// U = Cx By - Cy Bx, V = Ax Cy - Ay Cx, W = Bx Ay - By Ax, i.e. slot k is x_p y_q - y_p x_q.
constexpr int slot_p(int k) { return (k + 2) % 3; }
constexpr int slot_q(int k) { return (k + 1) % 3; }

constexpr int kMaxVerts = 7;
constexpr int kMaxTris = 6;
constexpr int kMaxTargets = 1 + 2 * kMaxTris;

struct Patch {
  Topology topology = Topology::shared_edge;
  int nverts = 0;
  IVec verts[kMaxVerts];  // times kQ
  int ntris = 0;
  std::array<int, 3> faces[kMaxTris];
  int nshared = 0;
  std::array<int, 4> shared[kMaxTris];  // face i, slot in i, face j, slot in j
  int center = -1;                      // the fan's centre vertex
  int ntargets = 0;
  IVec targets[kMaxTargets];  // times kQ: points the rays are aimed at
};

// ---------------------------------------------------------------------------
// The grid.

// Targets of the shared-edge pair a = 0, b, c, d (triangles (a, b, c) and (b, a, d)).
enum PairTarget { kQuarter, kMid, kThreeQuarter, kVertexA, kVertexB, kInsideFirst, kInsideSecond, kPairTargets };
constexpr const char* kPairTargetNames[kPairTargets] = {"(3a+b)/4", "(a+b)/2", "(a+3b)/4", "a", "b",
                                                        "(a+b+2c)/4", "(a+b+2d)/4"};

struct GridSpec {
  std::vector<IVec> dirs;
  int pair_b = 1;   // b in [-pair_b, pair_b]^3 minus 0
  bool pair_b_half = false;  // only b whose first nonzero component is positive (b or -b)
  int pair_cd = 1;  // c, d in [-pair_cd, pair_cd]^3, c != d, neither on the line a b
  std::vector<int> pair_targets;
  std::vector<int> fan_sizes;
  std::vector<int> fan_heights;  // rim heights along the fan's axis
  int fan_planes = 1;                // the fan's ring in the xy (, yz, zx) plane
  std::vector<int> fan_spoke_sizes;  // fans of these sizes are also aimed at every spoke's midpoint
  bool fan_insides = false;          // aim inside every triangle
};

// The 8 lattice directions of the square ring, counter-clockwise.
constexpr int kRing[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

GridSpec make_grid(ExhaustiveGrid g) {
  GridSpec s;
  if (g == ExhaustiveGrid::full) {
    // Axis-aligned (both signs), diagonal (ties between axes: the first wins), shears
    // exactly representable with components that are not powers of two, and shears
    // that round in P bits.
    s.dirs = {
        {{0, 0, 1}},  {{-1, 0, 0}}, {{0, -1, 0}}, {{1, 1, 1}},  {{-1, 1, -1}}, {{1, -1, 0}},
        {{3, -5, 8}}, {{7, 5, -8}}, {{1, 3, 5}},  {{-3, 5, 7}}, {{2, -1, 3}},  {{5, 4, 3}},
    };
    s.pair_b = 2;
    s.pair_cd = 1;
    s.pair_targets = {kMid, kVertexA};
    s.fan_sizes = {4, 5, 6};
    s.fan_heights = {-1, 0, 1};
    s.fan_planes = 1;
    s.fan_spoke_sizes = {4};
  } else {
    s.dirs = {{{0, 0, 1}}, {{1, 1, 1}}, {{3, -5, 8}}, {{1, 3, 5}}};
    s.pair_b = 1;
    s.pair_b_half = true;
    s.pair_cd = 1;
    s.pair_targets = {kMid, kVertexA};
    s.fan_sizes = {4};
    s.fan_heights = {-1, 0, 1};
    s.fan_planes = 1;
    s.fan_spoke_sizes = {4};
  }
  return s;
}

// A patch by its enumeration key (so that the list of work stays small).
struct PatchKey {
  std::int8_t kind = 0;  // 0: shared-edge pair, 1: fan
  std::int8_t b[3] = {0, 0, 0}, c[3] = {0, 0, 0}, d[3] = {0, 0, 0};
  std::int8_t plane = 0, n = 0;
  std::int8_t ring[kMaxTris] = {0, 0, 0, 0, 0, 0};
  std::int8_t height[kMaxTris] = {0, 0, 0, 0, 0, 0};
};

std::vector<PatchKey> enumerate_patches(const GridSpec& s, bool pairs, bool fans) {
  std::vector<PatchKey> keys;
  if (pairs) {
    const int rb = s.pair_b, rc = s.pair_cd;
    auto cross_zero = [](const int* u, const int* v) {
      return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 && u[0] * v[1] - u[1] * v[0] == 0;
    };
    int b[3], c[3], d[3];
    for (b[0] = -rb; b[0] <= rb; ++b[0])
      for (b[1] = -rb; b[1] <= rb; ++b[1])
        for (b[2] = -rb; b[2] <= rb; ++b[2]) {
          if (b[0] == 0 && b[1] == 0 && b[2] == 0) continue;
          if (s.pair_b_half && (b[0] < 0 || (b[0] == 0 && (b[1] < 0 || (b[1] == 0 && b[2] < 0))))) continue;
          for (c[0] = -rc; c[0] <= rc; ++c[0])
            for (c[1] = -rc; c[1] <= rc; ++c[1])
              for (c[2] = -rc; c[2] <= rc; ++c[2]) {
                if (cross_zero(b, c)) continue;  // (a, b, c) degenerate
                for (d[0] = -rc; d[0] <= rc; ++d[0])
                  for (d[1] = -rc; d[1] <= rc; ++d[1])
                    for (d[2] = -rc; d[2] <= rc; ++d[2]) {
                      if (cross_zero(b, d)) continue;
                      if (c[0] == d[0] && c[1] == d[1] && c[2] == d[2]) continue;
                      PatchKey k;
                      k.kind = 0;
                      for (int i = 0; i < 3; ++i) {
                        k.b[i] = std::int8_t(b[i]);
                        k.c[i] = std::int8_t(c[i]);
                        k.d[i] = std::int8_t(d[i]);
                      }
                      keys.push_back(k);
                    }
              }
        }
  }
  if (fans) {
    for (int plane = 0; plane < s.fan_planes; ++plane)
      for (int n : s.fan_sizes)
        for (unsigned mask = 0; mask < 256; ++mask) {
          if (std::popcount(mask) != n) continue;
          std::int8_t ring[kMaxTris];
          int m = 0;
          for (int i = 0; i < 8; ++i)
            if (mask & (1u << i)) ring[m++] = std::int8_t(i);
          // Closed around the centre: consecutive rim directions less than 180 degrees apart.
          bool closed = true;
          for (int i = 0; i < n; ++i) {
            const int gap = (ring[(i + 1) % n] - ring[i] + 8) % 8;
            if (gap > 3) closed = false;
          }
          if (!closed) continue;
          const int nh = int(s.fan_heights.size());
          int combos = 1;
          for (int i = 0; i < n; ++i) combos *= nh;
          for (int h = 0; h < combos; ++h) {
            PatchKey k;
            k.kind = 1;
            k.plane = std::int8_t(plane);
            k.n = std::int8_t(n);
            int rest = h;
            for (int i = 0; i < n; ++i) {
              k.ring[i] = ring[i];
              k.height[i] = std::int8_t(s.fan_heights[rest % nh]);
              rest /= nh;
            }
            keys.push_back(k);
          }
        }
  }
  return keys;
}

Patch build_patch(const GridSpec& s, const PatchKey& key) {
  Patch p;
  if (key.kind == 0) {
    p.topology = Topology::shared_edge;
    const IVec a{{0, 0, 0}}, b{{key.b[0], key.b[1], key.b[2]}}, c{{key.c[0], key.c[1], key.c[2]}},
        d{{key.d[0], key.d[1], key.d[2]}};
    p.nverts = 4;
    p.verts[0] = kQ * a;
    p.verts[1] = kQ * b;
    p.verts[2] = kQ * c;
    p.verts[3] = kQ * d;
    p.ntris = 2;
    p.faces[0] = {0, 1, 2};
    p.faces[1] = {1, 0, 3};
    p.nshared = 1;
    p.shared[0] = {0, 2, 1, 2};  // a -> b is W in both
    for (int t : s.pair_targets) {
      IVec q;  // times kQ = 4
      switch (t) {
        case kQuarter: q = b; break;
        case kMid: q = 2 * b; break;
        case kThreeQuarter: q = 3 * b; break;
        case kVertexA: q = a; break;
        case kVertexB: q = 4 * b; break;
        case kInsideFirst: q = b + 2 * c; break;
        case kInsideSecond: q = b + 2 * d; break;
        default: continue;
      }
      p.targets[p.ntargets++] = q;
    }
  } else {
    p.topology = Topology::fan;
    const int n = key.n;
    const int u = key.plane, v = (key.plane + 1) % 3, w = (key.plane + 2) % 3;
    p.nverts = n + 1;
    p.verts[0] = IVec{};
    p.center = 0;
    IVec rim[kMaxTris];
    for (int i = 0; i < n; ++i) {
      IVec r;
      r.v[u] = kRing[key.ring[i]][0];
      r.v[v] = kRing[key.ring[i]][1];
      r.v[w] = key.height[i];
      rim[i] = r;
      p.verts[1 + i] = kQ * r;
    }
    p.ntris = n;
    for (int i = 0; i < n; ++i) p.faces[i] = {0, 1 + i, 1 + (i + 1) % n};
    // Spoke centre -> rim i: W (A -> B) of face i, V (C -> A) of face i - 1.
    p.nshared = n;
    for (int i = 0; i < n; ++i) p.shared[i] = {i, 2, (i + n - 1) % n, 1};
    p.targets[p.ntargets++] = IVec{};
    if (std::find(s.fan_spoke_sizes.begin(), s.fan_spoke_sizes.end(), n) != s.fan_spoke_sizes.end())
      for (int i = 0; i < n; ++i) p.targets[p.ntargets++] = 2 * rim[i];
    if (s.fan_insides)
      for (int i = 0; i < n; ++i) p.targets[p.ntargets++] = rim[i] + rim[(i + 1) % n];
  }
  return p;
}

// The ray aimed at `target` along `dir`, started far enough back that every vertex
// lies strictly ahead of the origin along the dominant axis (so the scaled depths
// Az, Bz, Cz are all positive and the depth test cannot reject a contained origin).
IVec ray_origin(const Patch& p, const IVec& target, const IVec& dir) {
  const int kz = dominant_axis(dir);
  const I64 s = dir[kz] > 0 ? 1 : -1;
  I64 m = 0;
  for (int i = 0; i < p.nverts; ++i) m = std::max(m, (target[kz] - p.verts[i][kz]) * s);
  const I64 step = kQ * std::llabs(dir[kz]);
  const I64 k = m / step + 1;
  return target - (k * kQ) * dir;
}

// ---------------------------------------------------------------------------
// Exact classification of the ray line against the original patch.

struct Geo {
  int side[kMaxTris][3];  // sign of the exact edge value of slot k
  int orient[kMaxTris];   // sign of U + V + W (0: ray parallel to the plane)
  PatchLocation loc = PatchLocation::none;
};

// Containment of the origin in a closed triangle from its three edge signs.
// Returns -1 outside, else the number of zero edge values (0 interior, 1 edge, 2 vertex).
int containment(const int s[3]) {
  const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
  const bool neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
  if (pos && neg) return -1;
  if (!pos && !neg) return -1;  // all zero: parallel (or degenerate)
  return (s[0] == 0) + (s[1] == 0) + (s[2] == 0);
}

Geo classify(const Patch& p, const IVec& o4, const IVec& dir) {
  Geo g;
  IVec rel[kMaxVerts];
  for (int i = 0; i < p.nverts; ++i) rel[i] = p.verts[i] - o4;
  for (int f = 0; f < p.ntris; ++f) {
    I64 sum = 0;
    for (int k = 0; k < 3; ++k) {
      // The sign of x_p y_q - y_p x_q in the sheared frame is that of det[p - o, q - o, d].
      const I64 e = det3(rel[p.faces[f][slot_p(k)]], rel[p.faces[f][slot_q(k)]], dir);
      g.side[f][k] = sgn(e);
      sum += e;
    }
    g.orient[f] = sgn(sum);
  }
  int where[kMaxTris];
  for (int f = 0; f < p.ntris; ++f) where[f] = containment(g.side[f]);
  for (int f = 0; f < p.ntris; ++f)
    if (where[f] == 0) return g.loc = PatchLocation::interior, g;
  for (int e = 0; e < p.nshared; ++e) {
    const auto [i, si, j, sj] = p.shared[e];
    for (const auto& [f, sf] : {std::pair{i, si}, std::pair{j, sj}})
      if (where[f] == 1 && g.side[f][sf] == 0) {
        const bool same = where[i] == 1 && where[j] == 1 && g.orient[i] == g.orient[j];
        return g.loc = same ? PatchLocation::shared_edge : PatchLocation::folded_edge, g;
      }
  }
  if (p.center >= 0) {
    bool at_center = false;
    for (int f = 0; f < p.ntris; ++f)
      if (where[f] == 2) {
        const int k3 = g.side[f][0] != 0 ? 0 : (g.side[f][1] != 0 ? 1 : 2);
        if (p.faces[f][k3] == p.center) at_center = true;
      }
    if (at_center) {
      bool same = true;
      for (int f = 0; f < p.ntris; ++f) same = same && g.orient[f] != 0 && g.orient[f] == g.orient[0];
      return g.loc = same ? PatchLocation::center_vertex : PatchLocation::folded_vertex, g;
    }
  }
  for (int f = 0; f < p.ntris; ++f)
    if (where[f] >= 0) return g.loc = PatchLocation::outer_boundary, g;
  return g;
}

// ---------------------------------------------------------------------------
// The 2D stage as the judge sees it. For the kernel (and strict_edges, which only
// changes the decision) the values are the kernel's own, from watertight_edges; the
// controls that change the arithmetic (fma_edges, narrow_fallback) compute them here,
// with the kernel's operation order and only the named change.

enum class EdgeArith { rounded, fused };

template <class Real>
struct EdgeTrace {
  Real x[3], y[3];  // P-bit transformed vertices
  Real z[3];        // vertex depths relative to the origin along kz (P-bit)
  Real pre[3];      // P-bit edge values U, V, W
  Real fin[3];      // after the fallback
  int wide_sign[3] = {0, 0, 0};
  bool fallback = false;
};

template <class Real>
EdgeTrace<Real> from_kernel(const WatertightRay<Real>& r, const WatertightEdges<Real>& e) {
  EdgeTrace<Real> t;
  t.x[0] = e.Ax, t.x[1] = e.Bx, t.x[2] = e.Cx;
  t.y[0] = e.Ay, t.y[1] = e.By, t.y[2] = e.Cy;
  t.z[0] = e.A[r.kz], t.z[1] = e.B[r.kz], t.z[2] = e.C[r.kz];
  t.pre[0] = e.U0, t.pre[1] = e.V0, t.pre[2] = e.W0;
  t.fin[0] = e.U, t.fin[1] = e.V, t.fin[2] = e.W;
  t.fallback = e.fell_back;
  if (e.fell_back) {
    t.wide_sign[0] = sgn(e.Uw);
    t.wide_sign[1] = sgn(e.Vw);
    t.wide_sign[2] = sgn(e.Ww);
  }
  return t;
}

template <class Real, class Wide, EdgeArith Arith>
EdgeTrace<Real> control_edges(const WatertightRay<Real>& r, const Triangle& tri) {
  EdgeTrace<Real> t;
  for (int i = 0; i < 3; ++i) {
    const Vec3<Real> A = Vec3<Real>(tri[i]) - r.org;
    t.x[i] = A[r.kx] - r.Sx * A[r.kz];
    t.y[i] = A[r.ky] - r.Sy * A[r.kz];
    t.z[i] = A[r.kz];
  }
  for (int k = 0; k < 3; ++k) {
    const int p = slot_p(k), q = slot_q(k);
    if constexpr (Arith == EdgeArith::rounded) {
      t.pre[k] = t.x[p] * t.y[q] - t.y[p] * t.x[q];
    } else {
      // One product exact (Wide has >= 2P bits), the other rounded: what a fused
      // multiply-add makes of the expression.
      t.pre[k] = Real(Wide(t.x[p]) * Wide(t.y[q]) - Wide(t.y[p] * t.x[q]));
    }
    t.fin[k] = t.pre[k];
  }
  if (t.pre[0] == Real(0) || t.pre[1] == Real(0) || t.pre[2] == Real(0)) {
    t.fallback = true;
    for (int k = 0; k < 3; ++k) {
      const int p = slot_p(k), q = slot_q(k);
      const Wide w = Wide(t.x[p]) * Wide(t.y[q]) - Wide(t.y[p]) * Wide(t.x[q]);
      t.wide_sign[k] = sgn(w);
      t.fin[k] = Real(w);
    }
  }
  return t;
}

// The kernel's decision from its edge values (two-sided: a zero counts as inside), or
// the strict control's (a zero counts as outside); then det != 0 and the depth test.
template <class Real, bool Strict>
bool decide(const WatertightRay<Real>& r, const EdgeTrace<Real>& t) {
  const Real &U = t.fin[0], &V = t.fin[1], &W = t.fin[2];
  if constexpr (Strict) {
    if (!((U > Real(0) && V > Real(0) && W > Real(0)) || (U < Real(0) && V < Real(0) && W < Real(0)))) return false;
  } else {
    if ((U < Real(0) || V < Real(0) || W < Real(0)) && (U > Real(0) || V > Real(0) || W > Real(0))) return false;
  }
  const Real det = U + V + W;
  if (det == Real(0)) return false;
  const Real T = U * (r.Sz * t.z[0]) + V * (r.Sz * t.z[1]) + W * (r.Sz * t.z[2]);
  const Real sT = det < Real(0) ? -T : T;
  const Real sdet = det < Real(0) ? -det : det;
  return !(sT <= r.tnear * sdet || sT >= r.tfar * sdet);
}

// A P-bit value (as a double: exact for P <= 23 bits and float's exponent range) as an
// integer multiple of 2^-kFixBits (exact, or the grid is wrong).
I64 to_fixed(double d) {
  const double s = std::ldexp(d, kFixBits);
  if (!(std::fabs(s) < 0x1p62) || s != std::trunc(s))
    throw std::runtime_error("exhaustive: a P-bit value outside the judge's fixed-point range");
  return I64(s);
}

template <class Real>
Rational to_rational(const Real& x) {
  return Rational(static_cast<double>(x));  // exact, see to_fixed
}

// Round to nearest, ties to even, of a normal double (or zero) to `digits` significant
// bits, on its bit pattern: drop the low 53 - digits significand bits, carry into the
// exponent when the significand overflows.
double round_to_digits(double v, int digits) {
  std::uint64_t b = std::bit_cast<std::uint64_t>(v);
  const int drop = 53 - digits;
  const std::uint64_t unit = std::uint64_t(1) << drop, low = b & (unit - 1), half = unit >> 1;
  b -= low;
  if (low > half || (low == half && (b & unit))) b += unit;
  return std::bit_cast<double>(b);
}

// ---------------------------------------------------------------------------
// Accumulation with first counterexamples ordered by the case's sequence number.

enum CxKind {
  kCrack,
  kFalseHit,
  kGeoMissExact,
  kGeoMissRounded,
  kGeoInnerMissRounded,
  kClaim1,
  kClaim2,
  kClaim3,
  kDecision,
  kClassification,
  kCrosscheck,
  kCxKinds
};

Counterexample PrecisionResult::* const kCxMember[kCxKinds] = {
    &PrecisionResult::first_crack,
    &PrecisionResult::first_false_hit,
    &PrecisionResult::first_geometric_miss_exact,
    &PrecisionResult::first_geometric_miss_rounded,
    &PrecisionResult::first_geometric_inner_miss_rounded,
    &PrecisionResult::first_claim1,
    &PrecisionResult::first_claim2,
    &PrecisionResult::first_claim3,
    &PrecisionResult::first_decision_mismatch,
    &PrecisionResult::first_classification_mismatch,
    &PrecisionResult::first_crosscheck_mismatch,
};

struct Acc {
  PrecisionResult r;
  std::uint64_t seq[kCxKinds];
  Acc() { std::fill(std::begin(seq), std::end(seq), std::numeric_limits<std::uint64_t>::max()); }
};


// Every count of PrecisionResult, for merging.
std::uint64_t PrecisionResult::* const kCounters[] = {
    &PrecisionResult::configurations,
    &PrecisionResult::shared_edge_configurations,
    &PrecisionResult::fan_configurations,
    &PrecisionResult::rays,
    &PrecisionResult::triangle_tests,
    &PrecisionResult::unrepresentable_skipped,
    &PrecisionResult::exact_transform_rays,
    &PrecisionResult::fallbacks,
    &PrecisionResult::expected_hits,
    &PrecisionResult::cracks,
    &PrecisionResult::false_hits_transformed,
    &PrecisionResult::geometric_misses_exact_transform,
    &PrecisionResult::geometric_misses_rounded_transform,
    &PrecisionResult::geometric_inner_misses_rounded_transform,
    &PrecisionResult::claim1_checked,
    &PrecisionResult::claim1_violations,
    &PrecisionResult::claim2_checked,
    &PrecisionResult::claim2_violations,
    &PrecisionResult::claim2_both_zero,
    &PrecisionResult::claim2_final_sign_violations,
    &PrecisionResult::claim3_checked,
    &PrecisionResult::claim3_violations,
    &PrecisionResult::decision_mismatches,
    &PrecisionResult::classification_mismatches,
    &PrecisionResult::crosscheck_rays,
    &PrecisionResult::crosscheck_mismatches,
    &PrecisionResult::subtractions_checked,
    &PrecisionResult::subtractions_misrounded,
    &PrecisionResult::misrounded_in_shear,
    &PrecisionResult::misrounded_in_edges,
    &PrecisionResult::misrounded_in_fallback,
};

void merge(Acc& into, const Acc& from) {
  for (auto m : kCounters) into.r.*m += from.r.*m;
  for (int l = 0; l < kPatchLocations; ++l) {
    into.r.location[l].rays += from.r.location[l].rays;
    into.r.location[l].misses_exact_transform += from.r.location[l].misses_exact_transform;
    into.r.location[l].misses_rounded_transform += from.r.location[l].misses_rounded_transform;
    into.r.location[l].exact_transform_rays += from.r.location[l].exact_transform_rays;
  }
  into.r.thread_seconds += from.r.thread_seconds;
  for (int k = 0; k < kCxKinds; ++k)
    if (from.seq[k] < into.seq[k]) {
      into.seq[k] = from.seq[k];
      into.r.*kCxMember[k] = from.r.*kCxMember[k];
    }
}

// ---------------------------------------------------------------------------
// One (patch, ray) case at one precision.

struct RayCase {
  std::uint64_t seq = 0;  // patch index * 1024 + ray index: orders the counterexamples
  Ray ray;
  IVec o4, dir;
  Geo geo;
  bool crosscheck = false;
};

std::string fmt_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <unsigned P, ExhaustiveVariant V>
struct Runner {
  using R = LowFloat<P>;
  using W = std::conditional_t<V == ExhaustiveVariant::narrow_fallback, LowFloat<P + 1>, LowFallback<P>>;
  static constexpr bool kFallback = V != ExhaustiveVariant::watertight_no_fallback;
  // Hits from kernels/watertight.h (the others decide themselves).
  static constexpr bool kKernel = V == ExhaustiveVariant::watertight || V == ExhaustiveVariant::watertight_no_fallback;
  // Edge values from the kernel's watertight_edges (the others compute their own).
  static constexpr bool kKernelEdges = V != ExhaustiveVariant::fma_edges && V != ExhaustiveVariant::narrow_fallback;
  static constexpr EdgeArith kArith = V == ExhaustiveVariant::fma_edges ? EdgeArith::fused : EdgeArith::rounded;
  static constexpr bool kStrict = V == ExhaustiveVariant::strict_edges;
  // The kernel's fallback type is the one low_precision.h specialises WiderThan<> to.
  static_assert(std::is_same_v<typename WatertightEdges<R>::Wide, LowFallback<P>>);
  // The transformed-space judge and claims 1-3 are about the watertight edge functions;
  // for Moller-Trumbore only the geometric rule applies.
  static constexpr bool kJudgeEdges = V != ExhaustiveVariant::moller_trumbore;

  static bool representable(float f) { return static_cast<float>(R(f)) == f; }

  static bool vertices_representable(const Patch& p) {
    for (int i = 0; i < p.nverts; ++i)
      for (int k = 0; k < 3; ++k)
        if (!representable(float(p.verts[i][k]) / kQ)) return false;
    return true;
  }

  // Every subtraction of the kernel's 2D stage, redone in double from the kernel's own
  // operands and rounded as IEEE would (products of <= 23-bit values are exact in
  // double, and Boost's products are correctly rounded: test_exhaustive checks both),
  // then compared with Boost's result (which 1.74 sometimes misrounds: exhaustive.h).
  // `rel` are the exact vertex - origin differences, `xd`, `yd` the kernel's sheared
  // coordinates, `sd` its shear constants, all as doubles.
  static void count_misrounded(const EdgeTrace<R>& t, const WatertightEdges<R>& e, const double rel[3][3],
                               const double xd[3], const double yd[3], const double sd[2], int kx, int ky, int kz,
                               PrecisionResult& res) {
    auto rnd = [](double v) { return round_to_digits(v, int(P)); };
    std::uint64_t bad_shear = 0, bad_edge = 0, bad_wide = 0, checked = 0;
    for (int i = 0; i < 3; ++i) {
      // The translation: exact on the grid (vertex - origin has <= P bits), hence never
      // misrounded (Boost's faulty branch only runs when the exact result has more bits).
      for (int k = 0; k < 3; ++k)
        if (rnd(rel[i][k]) != rel[i][k]) throw std::runtime_error("exhaustive: inexact translation on the grid");
      bad_shear += xd[i] != rnd(rel[i][kx] - rnd(sd[0] * rel[i][kz]));
      bad_shear += yd[i] != rnd(rel[i][ky] - rnd(sd[1] * rel[i][kz]));
      checked += 2;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = slot_p(k), b = slot_q(k);
      bad_edge += static_cast<double>(t.pre[k]) != rnd(rnd(xd[a] * yd[b]) - rnd(yd[a] * xd[b]));
      ++checked;
    }
    if constexpr (kFallback) {
      if (e.fell_back) {
        const double w[3] = {static_cast<double>(e.Uw), static_cast<double>(e.Vw), static_cast<double>(e.Ww)};
        for (int k = 0; k < 3; ++k) {
          const int a = slot_p(k), b = slot_q(k);
          bad_wide += w[k] != round_to_digits(xd[a] * yd[b] - yd[a] * xd[b], int(kLowFallbackDigits<P>));
          ++checked;
        }
      }
    }
    res.subtractions_checked += checked;
    res.subtractions_misrounded += bad_shear + bad_edge + bad_wide;
    res.misrounded_in_shear += bad_shear;
    res.misrounded_in_edges += bad_edge;
    res.misrounded_in_fallback += bad_wide;
  }

  struct Work {
    EdgeTrace<R> tr[kMaxTris];
    bool hit[kMaxTris] = {};
    int sigma[kMaxTris][3] = {};
    bool exact_transform = true;
  };

  static std::string detail(const Patch& p, const RayCase& rc, const WatertightRay<R>& wr, const Work& w,
                            const char* what) {
    std::ostringstream os;
    os << what << " at P = " << P << " (fallback " << (kFallback ? int(std::numeric_limits<W>::digits) : 0)
       << " bits, variant " << to_string(V) << ")\n";
    os << "  ray org (" << rc.ray.org[0] << ", " << rc.ray.org[1] << ", " << rc.ray.org[2] << ") dir ("
       << rc.ray.dir[0] << ", " << rc.ray.dir[1] << ", " << rc.ray.dir[2] << ")  kx ky kz = " << wr.kx << " "
       << wr.ky << " " << wr.kz << "  Sx Sy Sz = " << fmt_num(double(wr.Sx)) << " " << fmt_num(double(wr.Sy))
       << " " << fmt_num(double(wr.Sz)) << "\n";
    if constexpr (V == ExhaustiveVariant::moller_trumbore)
      os << "  (the transformed values below are the watertight kernel's, for reference only)\n";
    os << "  exact line meets the patch at: " << to_string(rc.geo.loc)
       << "; transform exact: " << (w.exact_transform ? "yes" : "no") << "\n";
    for (int f = 0; f < p.ntris; ++f) {
      const EdgeTrace<R>& t = w.tr[f];
      os << "  triangle " << f << ":";
      for (int i = 0; i < 3; ++i) {
        const Vec3f v = to_float(p.verts[p.faces[f][i]]);
        os << " (" << v[0] << ", " << v[1] << ", " << v[2] << ")";
      }
      os << "\n    transformed:";
      for (int i = 0; i < 3; ++i) os << " (" << fmt_num(double(t.x[i])) << ", " << fmt_num(double(t.y[i])) << ")";
      os << "\n    P-bit U V W: " << fmt_num(double(t.pre[0])) << " " << fmt_num(double(t.pre[1])) << " "
         << fmt_num(double(t.pre[2]));
      if (t.fallback)
        os << "  fallback -> " << fmt_num(double(t.fin[0])) << " " << fmt_num(double(t.fin[1])) << " "
           << fmt_num(double(t.fin[2])) << " (wide signs " << t.wide_sign[0] << " " << t.wide_sign[1] << " "
           << t.wide_sign[2] << ")";
      os << "\n    exact signs of U V W (transformed vertices): " << w.sigma[f][0] << " " << w.sigma[f][1] << " "
         << w.sigma[f][2] << "; of the original geometry: " << rc.geo.side[f][0] << " " << rc.geo.side[f][1]
         << " " << rc.geo.side[f][2] << "; hit: " << (w.hit[f] ? "yes" : "no") << "\n";
    }
    return os.str();
  }

  static void note(Acc& acc, CxKind kind, const Patch& p, const Triangle* tris, const RayCase& rc,
                   const WatertightRay<R>& wr, const Work& w, const char* what) {
    if (rc.seq >= acc.seq[kind]) return;
    acc.seq[kind] = rc.seq;
    Counterexample& cx = acc.r.*kCxMember[kind];
    cx.found = true;
    cx.example.ray = rc.ray;
    cx.example.triangles.assign(tris, tris + p.ntris);
    cx.example.topology = p.topology;
    cx.example.generator = "exhaustive/" + std::string(to_string(V)) + "/P" + std::to_string(P);
    cx.example.seed = 0;
    cx.example.index = rc.seq;
    cx.detail = detail(p, rc, wr, w, what);
  }

  // Re-judges one case with GMP rationals from the floats (no lattice integers, no
  // fixed point): the original-geometry signs, the transformed-space signs and the
  // exactness of the transform. Returns false on any disagreement.
  static bool crosscheck(const Patch& p, const Triangle* tris, const RayCase& rc, const WatertightRay<R>& wr,
                         const Work& w) {
    Rational o[3], d[3];
    for (int k = 0; k < 3; ++k) {
      o[k] = Rational(double(rc.ray.org[k]));
      d[k] = Rational(double(rc.ray.dir[k]));
    }
    bool exact = true;
    for (int f = 0; f < p.ntris; ++f) {
      Rational rel[3][3], xr[3], yr[3];
      for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) rel[i][k] = Rational(double(tris[f][i][k])) - o[k];
        xr[i] = to_rational(w.tr[f].x[i]);
        yr[i] = to_rational(w.tr[f].y[i]);
        const Rational ex = rel[i][wr.kx] - d[wr.kx] / d[wr.kz] * rel[i][wr.kz];
        const Rational ey = rel[i][wr.ky] - d[wr.ky] / d[wr.kz] * rel[i][wr.kz];
        exact = exact && ex == xr[i] && ey == yr[i];
      }
      for (int k = 0; k < 3; ++k) {
        const int a = slot_p(k), b = slot_q(k);
        const Rational* u = rel[a];
        const Rational* v = rel[b];
        const Rational det = u[0] * (v[1] * d[2] - v[2] * d[1]) - u[1] * (v[0] * d[2] - v[2] * d[0]) +
                             u[2] * (v[0] * d[1] - v[1] * d[0]);
        if (sgn(det) != rc.geo.side[f][k]) return false;
        const Rational e = xr[a] * yr[b] - yr[a] * xr[b];
        if (sgn(e) != w.sigma[f][k]) return false;
      }
    }
    return exact == w.exact_transform;
  }

  static void run(const Patch& p, const Triangle* tris, const RayCase& rc, Acc& acc) {
    PrecisionResult& res = acc.r;
    for (int k = 0; k < 3; ++k)
      if (!representable(rc.ray.org[k]) || !representable(rc.ray.dir[k])) {
        ++res.unrepresentable_skipped;
        return;
      }
    ++res.rays;
    const WatertightRay<R> wr = watertight_prepare<R>(rc.ray);
    MollerTrumboreRay<R> mtr;
    if constexpr (V == ExhaustiveVariant::moller_trumbore) mtr = MollerTrumbore<R>::prepare(rc.ray);
    Work w;
    bool any_hit = false;
    const int kx = wr.kx, ky = wr.ky, kz = wr.kz;
    const I128 one_fix = I128(1) << kFixBits;
    [[maybe_unused]] const double sd[2] = {static_cast<double>(wr.Sx), static_cast<double>(wr.Sy)};
    for (int f = 0; f < p.ntris; ++f) {
      EdgeTrace<R>& t = w.tr[f];
      KernelStats st;
      [[maybe_unused]] WatertightEdges<R> e;
      if constexpr (kKernelEdges) {
        e = watertight_edges<R, kFallback>(wr, tris[f], st);
        t = from_kernel(wr, e);
      } else {
        t = control_edges<R, W, kArith>(wr, tris[f]);
      }
      const bool implied = decide<R, kStrict>(wr, t);
      if constexpr (kKernel) {
        KernelStats st2;
        w.hit[f] = watertight_intersect<R, false, kFallback ? FallbackMode::cast : FallbackMode::none>(wr, tris[f], st2)
                       .has_value();
        if (w.hit[f] != implied || st2.fallbacks != st.fallbacks || (st.fallbacks != 0) != t.fallback) {
          ++res.decision_mismatches;
          note(acc, kDecision, p, tris, rc, wr, w, "the kernel's hit disagrees with its own edge values");
        }
      } else if constexpr (V == ExhaustiveVariant::moller_trumbore) {
        w.hit[f] = moller_trumbore_intersect<R>(mtr, tris[f], st).has_value();
      } else {
        w.hit[f] = implied;
      }
      ++res.triangle_tests;
      res.fallbacks += t.fallback;
      any_hit = any_hit || w.hit[f];
      I64 X[3], Y[3];
      double xd[3], yd[3], reld[3][3];
      for (int i = 0; i < 3; ++i) {
        xd[i] = static_cast<double>(t.x[i]);  // exact: P <= 23 bits, float exponent range
        yd[i] = static_cast<double>(t.y[i]);
        X[i] = to_fixed(xd[i]);
        Y[i] = to_fixed(yd[i]);
        // Exact transform: x = rel[kx] - (d[kx] / d[kz]) rel[kz], scaled by kQ d[kz] 2^kFixBits.
        const IVec rel = p.verts[p.faces[f][i]] - rc.o4;
        for (int k = 0; k < 3; ++k) reld[i][k] = double(rel[k]) / kQ;
        const I128 ex = (I128(rel[kx]) * rc.dir[kz] - I128(rc.dir[kx]) * rel[kz]) * one_fix;
        const I128 ey = (I128(rel[ky]) * rc.dir[kz] - I128(rc.dir[ky]) * rel[kz]) * one_fix;
        if (I128(X[i]) * kQ * rc.dir[kz] != ex || I128(Y[i]) * kQ * rc.dir[kz] != ey) w.exact_transform = false;
      }
      for (int k = 0; k < 3; ++k) {
        const int a = slot_p(k), b = slot_q(k);
        w.sigma[f][k] = sgn(I128(X[a]) * Y[b] - I128(Y[a]) * X[b]);
      }
      if constexpr (kKernelEdges) count_misrounded(t, e, reld, xd, yd, sd, kx, ky, kz, res);
    }
    if (w.exact_transform) ++res.exact_transform_rays;

    // With an exact transform the 2D signs are the 3D signs: two independent exact paths.
    if (w.exact_transform) {
      bool same = true;
      for (int f = 0; f < p.ntris; ++f)
        for (int k = 0; k < 3; ++k) same = same && w.sigma[f][k] == rc.geo.side[f][k];
      if (!same) {
        ++res.classification_mismatches;
        note(acc, kClassification, p, tris, rc, wr, w, "exact transform, yet 2D and 3D signs differ");
      }
    }

    if constexpr (kJudgeEdges) {
      bool expected = false;
      for (int f = 0; f < p.ntris; ++f) expected = expected || containment(w.sigma[f]) >= 0;
      if (expected) {
        ++res.expected_hits;
        if (!any_hit) {
          ++res.cracks;
          note(acc, kCrack, p, tris, rc, wr, w, "crack: origin in a closed transformed triangle, no hit");
        }
      } else if (any_hit) {
        ++res.false_hits_transformed;
        note(acc, kFalseHit, p, tris, rc, wr, w, "hit although the origin is outside every transformed triangle");
      }
      for (int f = 0; f < p.ntris; ++f) {
        const EdgeTrace<R>& t = w.tr[f];
        for (int k = 0; k < 3; ++k)
          if (t.pre[k] != R(0)) {
            ++res.claim1_checked;
            if (sgn(t.pre[k]) != w.sigma[f][k]) {
              ++res.claim1_violations;
              note(acc, kClaim1, p, tris, rc, wr, w, "claim 1: nonzero P-bit edge value with the wrong sign");
            }
          }
        if (t.fallback)
          for (int k = 0; k < 3; ++k) {
            ++res.claim3_checked;
            if (sgn(t.fin[k]) != w.sigma[f][k] || t.wide_sign[k] != w.sigma[f][k]) {
              ++res.claim3_violations;
              note(acc, kClaim3, p, tris, rc, wr, w, "claim 3: fallback edge value without the exact sign");
            }
          }
      }
      for (int e = 0; e < p.nshared; ++e) {
        const auto [i, si, j, sj] = p.shared[e];
        const R& vi = w.tr[i].pre[si];
        const R& vj = w.tr[j].pre[sj];
        ++res.claim2_checked;
        if (!(vi == -vj)) {
          ++res.claim2_violations;
          note(acc, kClaim2, p, tris, rc, wr, w, "claim 2: shared edge values not negations of each other");
        }
        if (vi == R(0) && vj == R(0)) ++res.claim2_both_zero;
        if (sgn(w.tr[i].fin[si]) != -sgn(w.tr[j].fin[sj])) {
          ++res.claim2_final_sign_violations;
          note(acc, kClaim2, p, tris, rc, wr, w, "claim 2: shared edge signs after the fallback not opposite");
        }
      }
    }

    if (rc.geo.loc != PatchLocation::none) {
      LocationCounts& l = res.location[int(rc.geo.loc)];
      ++l.rays;
      if (w.exact_transform) ++l.exact_transform_rays;
      if (!any_hit) {
        if (w.exact_transform) {
          ++l.misses_exact_transform;
          ++res.geometric_misses_exact_transform;
          note(acc, kGeoMissExact, p, tris, rc, wr, w, "the exact line meets the patch, exact transform, no hit");
        } else {
          ++l.misses_rounded_transform;
          ++res.geometric_misses_rounded_transform;
          if (rc.geo.loc == PatchLocation::interior || rc.geo.loc == PatchLocation::shared_edge ||
              rc.geo.loc == PatchLocation::center_vertex) {
            ++res.geometric_inner_misses_rounded_transform;
            note(acc, kGeoInnerMissRounded, p, tris, rc, wr, w,
                 "the exact line meets a shared edge, the centre or an interior, rounded transform, no hit");
          }
          note(acc, kGeoMissRounded, p, tris, rc, wr, w, "the exact line meets the patch, rounded transform, no hit");
        }
      }
    }

    if (rc.crosscheck) {
      ++res.crosscheck_rays;
      if (!crosscheck(p, tris, rc, wr, w)) {
        ++res.crosscheck_mismatches;
        note(acc, kCrosscheck, p, tris, rc, wr, w, "GMP re-judgement disagrees");
      }
    }
  }
};

using RunFn = void (*)(const Patch&, const Triangle*, const RayCase&, Acc&);
using RepFn = bool (*)(const Patch&);

template <ExhaustiveVariant V>
std::pair<RunFn, RepFn> select_precision(int P) {
  switch (P) {
    case 6: return {&Runner<6, V>::run, &Runner<6, V>::vertices_representable};
    case 8: return {&Runner<8, V>::run, &Runner<8, V>::vertices_representable};
    case 11: return {&Runner<11, V>::run, &Runner<11, V>::vertices_representable};
  }
  throw std::invalid_argument("exhaustive: supported precisions are 6, 8 and 11 bits, not " + std::to_string(P));
}

std::pair<RunFn, RepFn> select(ExhaustiveVariant v, int P) {
  switch (v) {
    case ExhaustiveVariant::watertight: return select_precision<ExhaustiveVariant::watertight>(P);
    case ExhaustiveVariant::watertight_no_fallback:
      return select_precision<ExhaustiveVariant::watertight_no_fallback>(P);
    case ExhaustiveVariant::strict_edges: return select_precision<ExhaustiveVariant::strict_edges>(P);
    case ExhaustiveVariant::fma_edges: return select_precision<ExhaustiveVariant::fma_edges>(P);
    case ExhaustiveVariant::narrow_fallback: return select_precision<ExhaustiveVariant::narrow_fallback>(P);
    case ExhaustiveVariant::moller_trumbore: return select_precision<ExhaustiveVariant::moller_trumbore>(P);
  }
  throw std::invalid_argument("exhaustive: unknown variant");
}

int fallback_digits(ExhaustiveVariant v, int P) {
  if (v == ExhaustiveVariant::watertight_no_fallback || v == ExhaustiveVariant::moller_trumbore) return 0;
  if (v == ExhaustiveVariant::narrow_fallback) return P + 1;
  return 2 * P + 1;
}

Triangle patch_triangle(const Patch& p, int f) {
  return Triangle{{to_float(p.verts[p.faces[f][0]]), to_float(p.verts[p.faces[f][1]]), to_float(p.verts[p.faces[f][2]])}};
}

struct GridCounts {
  std::uint64_t pairs = 0, fans = 0, rays = 0;
};

GridCounts count_grid(const GridSpec& s, const std::vector<PatchKey>& keys) {
  GridCounts c;
  for (const PatchKey& k : keys) {
    (k.kind == 0 ? c.pairs : c.fans) += 1;
    c.rays += std::uint64_t(build_patch(s, k).ntargets) * s.dirs.size();
  }
  return c;
}

std::string vec_str(const IVec& v) {
  return "(" + std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]) + ")";
}

std::string describe(ExhaustiveGrid g, const GridSpec& s, const GridCounts& c) {
  std::ostringstream os;
  os << (g == ExhaustiveGrid::full ? "full" : "reduced") << " grid\n";
  os << "  shared-edge pairs: triangles (a,b,c) and (b,a,d) (edge a-b traversed in opposite directions), a = "
        "(0,0,0), b in {-"
     << s.pair_b << ".." << s.pair_b << "}^3 \\ {0}" << (s.pair_b_half ? " with first nonzero component > 0" : "")
     << ", c, d in {-" << s.pair_cd << ".." << s.pair_cd
     << "}^3, c != d, neither on the line ab: " << c.pairs << " pairs; aimed at";
  for (int t : s.pair_targets) os << " " << kPairTargetNames[t];
  os << "\n  closed fans: centre (0,0,0), n in {";
  for (std::size_t i = 0; i < s.fan_sizes.size(); ++i) os << (i ? "," : "") << s.fan_sizes[i];
  os << "} rim vertices on the 8 directions of the unit square ring (consecutive ones less than 180 degrees "
        "apart), each at a height in {";
  for (std::size_t i = 0; i < s.fan_heights.size(); ++i) os << (i ? "," : "") << s.fan_heights[i];
  os << "} along the axis, ring in " << (s.fan_planes == 3 ? "the xy, yz and zx planes" : "the xy plane")
     << ", triangles (centre, r_i, r_i+1): " << c.fans << " fans; aimed at the centre";
  if (!s.fan_spoke_sizes.empty()) {
    os << " and, for n in {";
    for (std::size_t i = 0; i < s.fan_spoke_sizes.size(); ++i) os << (i ? "," : "") << s.fan_spoke_sizes[i];
    os << "}, at every spoke's midpoint";
  }
  os << (s.fan_insides ? ", inside every triangle" : "")
     << "\n  directions (" << s.dirs.size() << "):";
  for (const IVec& d : s.dirs) os << " " << vec_str(d);
  os << "\n  origin = target - k dir, k >= 1 the least integer putting every vertex strictly ahead of the origin "
        "along the dominant axis; tnear = 0, tfar = inf\n"
        "  every coordinate is a multiple of 1/4 below 16 in magnitude (exact in 6 bits), every vertex - origin "
        "difference too, so fixing a (or the centre) at 0 loses nothing: translating patch and ray by a lattice "
        "vector gives bit-identical kernel arithmetic\n";
  os << "  " << (c.pairs + c.fans) << " patches, " << c.rays << " (patch, ray) cases per precision\n";
  return os.str();
}

}  // namespace

std::string describe_exhaustive_grid(ExhaustiveGrid grid) {
  const GridSpec s = make_grid(grid);
  const auto keys = enumerate_patches(s, true, true);
  return describe(grid, s, count_grid(s, keys));
}

ExhaustiveResult run_exhaustive(const ExhaustiveOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const GridSpec spec = make_grid(opt.grid);
  const std::vector<PatchKey> keys = enumerate_patches(spec, opt.shared_edges, opt.fans);
  const std::size_t np = opt.precisions.size();
  std::vector<std::pair<RunFn, RepFn>> fns;
  for (int P : opt.precisions) fns.push_back(select(opt.variant, P));

  unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<Acc>> accs(threads, std::vector<Acc>(np));
  std::atomic<std::size_t> next{0};
  constexpr std::size_t kChunk = 16;

  auto worker = [&](unsigned tid) {
    std::vector<Acc>& acc = accs[tid];
    std::vector<char> verts_ok(np);
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= keys.size()) break;
      const std::size_t end = std::min(keys.size(), begin + kChunk);
      for (std::size_t idx = begin; idx < end; ++idx) {
        const Patch p = build_patch(spec, keys[idx]);
        Triangle tris[kMaxTris];
        for (int f = 0; f < p.ntris; ++f) tris[f] = patch_triangle(p, f);
        for (std::size_t pi = 0; pi < np; ++pi) {
          PrecisionResult& r = acc[pi].r;
          ++r.configurations;
          ++(p.topology == Topology::fan ? r.fan_configurations : r.shared_edge_configurations);
          verts_ok[pi] = fns[pi].second(p);
          if (!verts_ok[pi]) ++r.unrepresentable_skipped;
        }
        std::uint64_t ray_index = 0;
        for (int ti = 0; ti < p.ntargets; ++ti)
          for (const IVec& d : spec.dirs) {
            RayCase rc;
            rc.seq = std::uint64_t(idx) * 1024 + ray_index++;
            rc.dir = d;
            rc.o4 = ray_origin(p, p.targets[ti], d);
            rc.ray = Ray{to_float(rc.o4), Vec3f(float(d[0]), float(d[1]), float(d[2])), 0.0f,
                         std::numeric_limits<float>::infinity()};
            rc.geo = classify(p, rc.o4, d);
            rc.crosscheck = opt.crosscheck_every != 0 && rc.seq % opt.crosscheck_every == 0;
            for (std::size_t pi = 0; pi < np; ++pi) {
              if (!verts_ok[pi]) continue;
              const auto s0 = std::chrono::steady_clock::now();
              fns[pi].first(p, tris, rc, acc[pi]);
              acc[pi].r.thread_seconds +=
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
            }
          }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();

  ExhaustiveResult out;
  out.variant = opt.variant;
  out.grid = opt.grid;
  out.grid_description = describe(opt.grid, spec, count_grid(spec, keys));
  out.threads = threads;
  for (std::size_t pi = 0; pi < np; ++pi) {
    Acc total;
    for (unsigned t = 0; t < threads; ++t) merge(total, accs[t][pi]);
    total.r.precision = opt.precisions[pi];
    total.r.fallback_precision = fallback_digits(opt.variant, opt.precisions[pi]);
    out.precisions.push_back(std::move(total.r));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string format_exhaustive_report(const ExhaustiveResult& res) {
  std::ostringstream os;
  os << "exhaustive verification, variant " << to_string(res.variant) << ", " << res.threads << " thread(s), "
     << res.wall_seconds << " s wall\n"
     << res.grid_description;
  for (const PrecisionResult& r : res.precisions) {
    os << "\nP = " << r.precision << " bits, fallback " << r.fallback_precision << " bits: "
       << (r.ok() ? "OK" : "FAILED") << " (" << r.thread_seconds << " s in threads)\n";
    os << "  patches " << r.configurations << " (" << r.shared_edge_configurations << " shared-edge pairs, "
       << r.fan_configurations << " fans), rays " << r.rays << ", triangle tests " << r.triangle_tests
       << ", fallbacks " << r.fallbacks << ", skipped (not exact in P bits) " << r.unrepresentable_skipped << "\n";
    os << "  rays with an exact transform: " << r.exact_transform_rays << "\n";
    os << "  transformed geometry: rays expected to hit " << r.expected_hits << ", cracks " << r.cracks
       << ", hits outside every transformed triangle " << r.false_hits_transformed << "\n";
    os << "  geometric rule (exact line vs original patch): misses with exact transform (cracks) "
       << r.geometric_misses_exact_transform << ", with rounded transform " << r.geometric_misses_rounded_transform
       << " (of which interior / shared edge / centre " << r.geometric_inner_misses_rounded_transform << ")\n";
    for (int l = 0; l < kPatchLocations - 1; ++l) {
      const LocationCounts& c = r.location[l];
      os << "    " << to_string(PatchLocation(l)) << ": rays " << c.rays << " (exact transform "
         << c.exact_transform_rays << "), misses exact " << c.misses_exact_transform << ", misses rounded "
         << c.misses_rounded_transform << "\n";
    }
    os << "  claim 1 (sign conservative): checked " << r.claim1_checked << ", violations " << r.claim1_violations
       << "\n";
    os << "  claim 2 (anti-commutative): checked " << r.claim2_checked << ", violations " << r.claim2_violations
       << ", both zero " << r.claim2_both_zero << ", final signs not opposite " << r.claim2_final_sign_violations
       << "\n";
    os << "  claim 3 (fallback exact): checked " << r.claim3_checked << ", violations " << r.claim3_violations
       << "\n";
    os << "  arithmetic: subtractions of the 2D stage redone " << r.subtractions_checked
       << ", rounded differently from IEEE by Boost (boostorg/multiprecision#251) " << r.subtractions_misrounded
       << " (shear " << r.misrounded_in_shear << ", edge functions " << r.misrounded_in_edges << ", fallback "
       << r.misrounded_in_fallback << ")\n";
    os << "  self-checks: kernel hit vs its edge values mismatches " << r.decision_mismatches << ", 2D/3D classification mismatches "
       << r.classification_mismatches << ", GMP re-judged " << r.crosscheck_rays << " with mismatches "
       << r.crosscheck_mismatches << "\n";
    const std::pair<const char*, const Counterexample*> cxs[] = {
        {"first crack", &r.first_crack},
        {"first hit outside", &r.first_false_hit},
        {"first geometric miss, exact transform", &r.first_geometric_miss_exact},
        {"first geometric miss, rounded transform", &r.first_geometric_miss_rounded},
        {"first geometric miss at a shared edge, the centre or an interior, rounded transform",
         &r.first_geometric_inner_miss_rounded},
        {"first claim 1 violation", &r.first_claim1},
        {"first claim 2 violation", &r.first_claim2},
        {"first claim 3 violation", &r.first_claim3},
        {"first decision mismatch", &r.first_decision_mismatch},
        {"first classification mismatch", &r.first_classification_mismatch},
        {"first GMP mismatch", &r.first_crosscheck_mismatch},
    };
    for (const auto& [name, cx] : cxs)
      if (cx->found) os << "  " << name << " (case " << cx->example.index << "): " << cx->detail;
  }
  return os.str();
}

}  // namespace wtcheck
