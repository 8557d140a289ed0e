// The exact oracle: classifies one ray against one triangle from the float
// inputs alone, exactly, and says whether the decision is inside the tolerance
// band (Section 3.3's vertex perturbation bound). This header has no CGAL in it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "oracle/premise.h"

namespace wtcheck::oracle {

// Exact category of the pair; when several apply the first in this order wins:
// degenerate, parallel, outside, out_of_range, then interior / edge / vertex.
enum class Category : std::uint8_t {
  interior,      // the line meets the open triangle, t in (tnear, tfar)
  edge,          // ... meets the relative interior of exactly one edge
  vertex,        // ... passes through a vertex
  outside,       // the line misses the closed triangle
  parallel,      // dir is exactly parallel to the plane (coplanar rays included)
  degenerate,    // collinear or coincident vertices
  out_of_range,  // the line meets the closed triangle at t outside (tnear, tfar)
};
inline constexpr int kCategoryCount = 7;

std::string_view to_string(Category c);
inline bool is_hit(Category c) { return c <= Category::vertex; }

// The sign a value keeps for every vertex perturbation inside the band, or `undecided`
// when the band's enclosure of it contains zero: a type of its own, not a magic zero.
enum class RobustSign : std::int8_t { negative = -1, undecided = 0, positive = 1 };
inline RobustSign robust_sign_of(int s) {
  return s > 0 ? RobustSign::positive : s < 0 ? RobustSign::negative : RobustSign::undecided;
}
// Whether the value robustly has sign `s` (+1 or -1); never for an undecided one.
inline bool robustly(RobustSign r, int s) { return r != RobustSign::undecided && int(r) == s; }
// -1, 0 or +1 (0: undecided), for files and messages.
inline int to_int(RobustSign r) { return int(r); }

// 32 bytes, its flags one bit each: the patch screen copies a decided pair's result with
// one 32-byte load and store (oracle/patch_lanes.h, which asserts the size).
struct PairResult {
  Category category = Category::outside;
  // Exact signs of the paper's edge functions U, V, W (the edges opposite
  // vertices 0, 1, 2); their sum has the sign of `facing`.
  std::int8_t edge_sign[3] = {0, 0, 0};
  // Sign of each edge function over every vertex perturbation inside the band.
  RobustSign edge_robust[3] = {RobustSign::undecided, RobustSign::undecided, RobustSign::undecided};
  // +1: the ray meets the front face (U + V + W > 0); -1: the back face; 0: parallel/degenerate.
  std::int8_t facing = 0;
  bool facing_robust : 1 = false;  // no perturbation inside the band flips `facing`
  // The (tnear, tfar) decision cannot flip inside the band (decided only for pairs that
  // are not robust misses by two opposite edge signs).
  bool range_robust : 1 = false;
  bool in_band : 1 = false;       // the two-sided decision can flip inside the band
  bool in_band_cull : 1 = false;  // the front-face-only decision can flip inside the band
  // Whether t_lo and t_hi below hold an enclosure.
  bool t_bounded : 1 = false;
  // Whether the paper's float computation of this pair stays in the normal range
  // (oracle/premise.h). Outside it the band is the vertex perturbation alone.
  Premise premise;
  float t = 0.0f;  // exact t rounded to nearest float; set for hits only
  // An enclosure of the t a watertight-family kernel reports for this pair (its
  // Section 3.3 perturbation plus float evaluation; docs/band.md); valid when t_bounded.
  double t_lo = 0.0, t_hi = 0.0;
};

struct Stats {
  std::uint64_t pairs = 0;
  std::uint64_t exact_path = 0;  // pairs where an input difference was not exact in double
  std::uint64_t exact_t = 0;     // hits whose float rounding of t needed exact rationals
  Stats& operator+=(const Stats& o) {
    pairs += o.pairs;
    exact_path += o.exact_path;
    exact_t += o.exact_t;
    return *this;
  }
};

PairResult classify(const Ray& ray, const Triangle& tri, Stats& stats);
// Whether the oracle computes in four-double lanes (this CPU has AVX2): a lone pair's band
// with a lane per vertex and per edge, a patch's screen four vertices and then four
// triangles at a time. Else one value at a time: the same results either way
// (docs/band.md, "The band in lanes" and "The screen in lanes"), at different speeds.
bool oracle_lanes_available();

// The same decision from the ray's frame and the frames of the triangle's three vertices
// (oracle/frame.h), which triangles sharing a ray or a vertex share.
struct RayFrame;
struct VertexFrame;
PairResult classify(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                    Stats& stats);

// Every triangle against one ray, `out[i]` for `tris[i]`: the ray's frame is made once
// and each distinct vertex's (equal bits) once. Equal to `classify` pair by pair.
void classify_each(const Ray& ray, std::span<const Triangle> tris, std::span<PairResult> out, Stats& stats);
// A patch's vertices already identified, as a patch topology identifies them:
// `vertex[i][c]` is corner c of triangle i, equal bits share an id, and ids run from 0
// to `vertices - 1`. `corner`, where it has an entry per id, names a corner of each id
// (3 * triangle + c; a patch topology's first uses), so that no triangle is visited to
// find the vertices.
struct PatchIds {
  std::span<const std::array<int, 3>> vertex;
  int vertices = 0;
  std::span<const int> corner = {};
};
// The same with the ids given: each vertex's frame is made once, and no vertex is
// compared again.
void classify_each(const Ray& ray, std::span<const Triangle> tris, const PatchIds& ids, std::span<PairResult> out,
                   Stats& stats);

// The exact parameter t where the ray's line meets the triangle's plane, as a
// rational "p/q", or nullopt when the triangle is degenerate or parallel.
std::optional<std::string> exact_plane_t(const Ray& ray, const Triangle& tri);

// The interval arithmetic the oracle relies on (CGAL Interval_nt under upward rounding),
// checked against exact rationals on known values (1/3, 2/3 - 1/3, 0.1 * 3, 1e-45 / 3):
// each enclosure must contain the true value under this build's flags.
struct IntervalSelfCheck {
  int checked = 0, contained = 0;
  std::string detail;  // the first value not contained, if any
};
IntervalSelfCheck interval_self_check();

}  // namespace wtcheck::oracle
