// Claims 1-3 of the paper, checked on the values an instrumented watertight kernel
// computed (kernels/edge_probe.h):
//  1. sign conservativeness (Sec. 3.1): a nonzero single-precision edge value has the
//     sign of the exact edge value of the same float transformed vertices;
//  2. anti-commutativity (Sec. 3.1): an edge shared by two triangles of a case gets
//     exactly negated single-precision values from the two (equal values when both
//     traverse it the same way), and the signs the edge tests use agree;
//  3. the double fallback (Sec. 3.2) has the exact sign; separately, whether the float
//     the edge tests then use (the paper's cast back to float) keeps it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "geometry/triangle.h"
#include "judge/patch_topology.h"
#include "kernels/edge_probe.h"

namespace wtcheck {

struct SignViolations {
  std::uint64_t conservative = 0;     // claim 1
  std::uint64_t anticommutative = 0;  // claim 2: single-precision values not negated
  std::uint64_t shared_sign_mismatch = 0;  // claim 2: signs the tests use disagree
  std::uint64_t fallback_wide = 0;    // claim 3: the double value's sign
  // Not counted in total(): the paper's own code (Appendix A) casts the fallback's double
  // back to float, which turns a nonzero value below 2^-150 into 0 (counted as inside).
  std::uint64_t fallback_cast = 0;
  std::uint64_t exact_zero_edges = 0;  // not violations: exact ties (0 is allowed there)
  std::uint64_t total() const { return conservative + anticommutative + shared_sign_mismatch + fallback_wide; }
  SignViolations& operator+=(const SignViolations& o) {
    conservative += o.conservative;
    anticommutative += o.anticommutative;
    shared_sign_mismatch += o.shared_sign_mismatch;
    fallback_wide += o.fallback_wide;
    fallback_cast += o.fallback_cast;
    exact_zero_edges += o.exact_zero_edges;
    return *this;
  }
  bool operator==(const SignViolations&) const = default;
};

// -1, 0 or +1 for a computed edge value (0 for a zero or a NaN).
inline int sign_of_value(double x) { return int(x > 0) - int(x < 0); }

// The single-precision value of edge k (0, 1, 2: U, V, W) before any fallback, and the
// value the edge tests use. Read from an array, not picked by a branch on k: a mesh's
// shared edges come in no order a predictor learns.
inline float single_edge_value(const EdgeSample& s, int k) {
  const float v[3] = {s.U0, s.V0, s.W0};
  return v[k];
}
inline float used_edge_value(const EdgeSample& s, int k) {
  const float v[3] = {s.U, s.V, s.W};
  return v[k];
}

// The exact signs (-1, 0, +1) of a pair's three edge functions on its float sheared
// vertices; none where a vertex is infinite or NaN (the paper assumes none).
using ExactEdgeSigns = std::array<std::optional<std::int8_t>, 3>;
ExactEdgeSigns exact_edge_signs(const EdgeSample& s);
// Whether two samples have the same sheared vertices, bit for bit, and so the same exact
// edge signs (two probes of one case mostly do: they share the shear and differ in the
// fallback).
bool same_sheared_vertices(const EdgeSample& a, const EdgeSample& b);

// Claims 1 and 3 on one pair, given its exact edge signs or computing them.
void check_edge_signs(const EdgeSample& s, const ExactEdgeSigns& exact, SignViolations& out);
void check_edge_signs(const EdgeSample& s, SignViolations& out);

// Claim 2 on one shared edge: edge `ka` of the triangle sampled in `a` and edge `kb` of
// the one in `b` (edge k joins vertices k+1 and k+2), traversed in opposite directions
// or not.
inline void check_shared_edge(const EdgeSample& a, int ka, const EdgeSample& b, int kb, bool opposite,
                              SignViolations& out) {
  // The single-precision values, compared as numbers: x - x rounds to +0 in both
  // triangles, so a zero edge is +0 on both sides, equal but not bitwise negated.
  const float x = single_edge_value(a, ka), y = single_edge_value(b, kb);
  out.anticommutative += opposite ? x != -y : x != y;
  // The values the tests use: one triangle may have fallen back (for another edge) and
  // the other not, so only their signs must agree.
  const int sx = sign_of_value(used_edge_value(a, ka)), sy = sign_of_value(used_edge_value(b, kb));
  out.shared_sign_mismatch += opposite ? sx != -sy : sx != sy;
}

// Claim 2 on every pair of uses of a shared edge of `topo` (its shared_pairs),
// `samples` indexed by triangle.
void check_shared_edges(const PatchTopology& topo, std::span<const EdgeSample> samples, SignViolations& out);

// The same on the patch of `tris` (vertices equal bit for bit).
void check_anticommutativity(std::span<const Triangle> tris, std::span<const EdgeSample> samples,
                             SignViolations& out);

}  // namespace wtcheck
