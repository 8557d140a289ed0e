// The lattice of the bounded exhaustive search (verify/exhaustive.h): small integer
// patches (shared-edge pairs and closed fans) and rays aimed at their edges and vertices,
// every coordinate a multiple of 1/kQ, and the exact classification of a ray's line
// against a patch in integer arithmetic.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/case.h"
#include "geometry/triangle.h"
#include "verify/exhaustive.h"

namespace wtcheck::lattice {

using I64 = std::int64_t;
using I128 = __int128;

// Every grid coordinate is a multiple of 1/kQ; the search works on kQ * coordinate.
constexpr I64 kQ = 4;

// Exact lattice geometry.

struct IVec {
  I64 v[3] = {0, 0, 0};
  I64 operator[](int i) const { return v[i]; }
};
inline IVec operator+(const IVec& a, const IVec& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline IVec operator-(const IVec& a, const IVec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline IVec operator*(I64 s, const IVec& a) { return {{s * a[0], s * a[1], s * a[2]}}; }

inline I64 det3(const IVec& a, const IVec& b, const IVec& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
template <class T>
int sgn(const T& x) {
  return x > T(0) ? 1 : (x < T(0) ? -1 : 0);
}

// The dominant axis of an integer direction, as shear_axes picks it (first wins ties).
inline int dominant_axis(const IVec& d) {
  int kz = 0;
  if (std::llabs(d[1]) > std::llabs(d[kz])) kz = 1;
  if (std::llabs(d[2]) > std::llabs(d[kz])) kz = 2;
  return kz;
}

inline Vec3f to_float(const IVec& q) { return Vec3f(float(q[0]) / kQ, float(q[1]) / kQ, float(q[2]) / kQ); }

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
inline constexpr const char* kPairTargetNames[kPairTargets] = {"(3a+b)/4", "(a+b)/2", "(a+3b)/4", "a", "b",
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

// A patch by its enumeration key (so that the list of work stays small).
struct PatchKey {
  std::int8_t kind = 0;  // 0: shared-edge pair, 1: fan
  std::int8_t b[3] = {0, 0, 0}, c[3] = {0, 0, 0}, d[3] = {0, 0, 0};
  std::int8_t plane = 0, n = 0;
  std::int8_t ring[kMaxTris] = {0, 0, 0, 0, 0, 0};
  std::int8_t height[kMaxTris] = {0, 0, 0, 0, 0, 0};
};


GridSpec make_grid(ExhaustiveGrid g);
std::vector<PatchKey> enumerate_patches(const GridSpec& s, bool pairs, bool fans);
Patch build_patch(const GridSpec& s, const PatchKey& key);
// The ray aimed at `target` along `dir`, started far enough back that every vertex
// lies strictly ahead of the origin along the dominant axis (so the scaled depths
// Az, Bz, Cz are all positive and the depth test cannot reject a contained origin).
IVec ray_origin(const Patch& p, const IVec& target, const IVec& dir);

// ---------------------------------------------------------------------------
// Exact classification of the ray line against the original patch.

// ---------------------------------------------------------------------------
// Exact classification of the ray line against the original patch.

// The exact signs of every triangle's edge values and orientation, and where the line
// meets the patch.
struct LineContact {
  int side[kMaxTris][3];  // sign of the exact edge value of slot k
  int orient[kMaxTris];   // sign of U + V + W (0: ray parallel to the plane)
  PatchLocation loc = PatchLocation::none;
};

// Containment of the origin in a closed triangle from its three edge signs: -1 outside
// (or all zero: parallel or degenerate), else the number of zero edge values (0 interior,
// 1 edge, 2 vertex).
int containment(const int s[3]);

// The line of the ray from `origin` (times kQ) along `dir` against the patch, exactly.
LineContact classify_line(const Patch& p, const IVec& origin, const IVec& dir);

// How many times the exact line crosses the patch, when it meets a shared edge or the fan's
// centre and nothing where the count is not one per crossing (a fold, an outer edge or
// vertex); false when there is no such claim (verify/exhaustive.h, "single hit").
bool inner_crossings(const Patch& p, const LineContact& line, int& crossings);

// Triangle f of the patch in float (exact: every coordinate is a multiple of 1/kQ).
Triangle patch_triangle(const Patch& p, int f);

struct GridCounts {
  std::uint64_t pairs = 0, fans = 0, rays = 0;
};
GridCounts count_grid(const GridSpec& s, const std::vector<PatchKey>& keys);
std::string vec_str(const IVec& v);
// The grid in words, with its counts (the exhaustive report's header).
std::string describe_grid(ExhaustiveGrid g, const GridSpec& s, const GridCounts& c);

}  // namespace wtcheck::lattice
