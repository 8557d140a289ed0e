#include "judge/sign_checks.h"

#include <bit>

#include "judge/exact_sign.h"

namespace wtcheck {

// Edge k of a triangle (U, V, W: opposite vertex 0, 1, 2) is the directed edge from
// vertex k+1 to vertex k+2, with value f(P, Q) = Qx Py - Qy Px on the sheared vertices.
// Each sheared coordinate is decomposed once for the two edges it occurs in.
ExactEdgeSigns exact_edge_signs(const EdgeSample& s) {
  const FloatParts x[3] = {decompose(s.Ax), decompose(s.Bx), decompose(s.Cx)};
  const FloatParts y[3] = {decompose(s.Ay), decompose(s.By), decompose(s.Cy)};
  ExactEdgeSigns out;
  for (int k = 0; k < 3; ++k) {
    const int p = (k + 1) % 3, q = (k + 2) % 3;
    if (const auto e = exact_sign_of_difference_of_products(x[q], y[p], y[q], x[p])) out[std::size_t(k)] = std::int8_t(*e);
  }
  return out;
}

bool same_sheared_vertices(const EdgeSample& a, const EdgeSample& b) {
  const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f); };
  return bits(a.Ax) == bits(b.Ax) && bits(a.Ay) == bits(b.Ay) && bits(a.Bx) == bits(b.Bx) &&
         bits(a.By) == bits(b.By) && bits(a.Cx) == bits(b.Cx) && bits(a.Cy) == bits(b.Cy);
}

void check_edge_signs(const EdgeSample& s, const ExactEdgeSigns& exact_signs, SignViolations& out) {
  const float single[3] = {s.U0, s.V0, s.W0};
  const double wide[3] = {s.Uw, s.Vw, s.Ww};
  const float used[3] = {s.U, s.V, s.W};
  for (int k = 0; k < 3; ++k) {
    const std::optional<std::int8_t>& exact = exact_signs[std::size_t(k)];
    if (!exact) continue;  // an infinite transformed vertex: the paper assumes none
    if (*exact == 0) ++out.exact_zero_edges;
    // Claim 1: zero is allowed (a tie the products could not break), a sign is not.
    if (single[k] != 0.0f && sign_of_value(single[k]) != *exact) ++out.conservative;
    if (s.fell_back) {
      if (sign_of_value(wide[k]) != *exact) ++out.fallback_wide;
      if (sign_of_value(used[k]) != *exact) ++out.fallback_cast;
    }
  }
}

void check_edge_signs(const EdgeSample& s, SignViolations& out) { check_edge_signs(s, exact_edge_signs(s), out); }

void check_shared_edges(const PatchTopology& topo, std::span<const EdgeSample> samples, SignViolations& out) {
  SignViolations sv;  // kept in registers over the loop
  for (const auto& [a, b] : topo.shared_pairs)
    check_shared_edge(samples[std::size_t(a / 3)], a % 3, samples[std::size_t(b / 3)], b % 3, topo.opposite(a, b), sv);
  out += sv;
}

void check_anticommutativity(std::span<const Triangle> tris, std::span<const EdgeSample> samples,
                             SignViolations& out) {
  thread_local PatchTopology topo;  // reused: the verifier calls this once per case
  analyze_patch(tris, {}, topo);
  check_shared_edges(topo, samples, out);
}

}  // namespace wtcheck
