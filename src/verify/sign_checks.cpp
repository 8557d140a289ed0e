#include "verify/sign_checks.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "verify/exact_sign.h"

namespace wtcheck {
namespace {

int sign_of(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// Edge k of a triangle (U, V, W: opposite vertex 0, 1, 2) is the directed edge from
// vertex k+1 to vertex k+2, with value f(P, Q) = Qx Py - Qy Px on the sheared vertices.
struct EdgeValues {
  float x[3], y[3];
};

EdgeValues sheared(const EdgeSample& s) { return {{s.Ax, s.Bx, s.Cx}, {s.Ay, s.By, s.Cy}}; }


}  // namespace

void check_edge_signs(const EdgeSample& s, SignViolations& out) {
  const EdgeValues v = sheared(s);
  const float single[3] = {s.U0, s.V0, s.W0};
  const double wide[3] = {s.Uw, s.Vw, s.Ww};
  const float used[3] = {s.U, s.V, s.W};
  for (int k = 0; k < 3; ++k) {
    const int p = (k + 1) % 3, q = (k + 2) % 3;
    const auto exact = exact_sign_of_difference_of_products(v.x[q], v.y[p], v.y[q], v.x[p]);
    if (!exact) continue;  // an infinite transformed vertex: the paper assumes none
    if (*exact == 0) ++out.exact_zero_edges;
    // Claim 1: zero is allowed (a tie the products could not break), a sign is not.
    if (single[k] != 0.0f && sign_of(single[k]) != *exact) ++out.conservative;
    if (s.fell_back) {
      if (sign_of(wide[k]) != *exact) ++out.fallback_wide;
      if (sign_of(used[k]) != *exact) ++out.fallback_cast;
    }
  }
}

void check_shared_edge(const EdgeSample& a, int ka, const EdgeSample& b, int kb, bool opposite, SignViolations& out) {
  auto single = [](const EdgeSample& s, int k) { return k == 0 ? s.U0 : k == 1 ? s.V0 : s.W0; };
  auto used = [](const EdgeSample& s, int k) { return k == 0 ? s.U : k == 1 ? s.V : s.W; };
  // The single-precision values, compared as numbers: x - x rounds to +0 in both
  // triangles, so a zero edge is +0 on both sides, equal but not bitwise negated.
  const float x = single(a, ka), y = single(b, kb);
  if (opposite ? x != -y : x != y) ++out.anticommutative;
  // The values the tests use: one triangle may have fallen back (for another edge) and
  // the other not, so only their signs must agree.
  const int sx = sign_of(used(a, ka)), sy = sign_of(used(b, kb));
  if (opposite ? sx != -sy : sx != sy) ++out.shared_sign_mismatch;
}

void check_anticommutativity(std::span<const Triangle> tris, std::span<const EdgeSample> samples,
                             SignViolations& out) {
  // Edge k of triangle i, directed from vertex k+1 to vertex k+2, keyed by its two
  // endpoints' bits (smaller key first) so that the two uses of an edge meet: O(n log n).
  struct Use {
    std::array<std::uint32_t, 6> key;  // the endpoints' bits, the smaller endpoint first
    bool forward;                      // traversed from the smaller endpoint
    std::uint32_t tri;
    int k;
  };
  auto bits = [](const Vec3f& v) {
    return std::array<std::uint32_t, 3>{std::bit_cast<std::uint32_t>(v[0]), std::bit_cast<std::uint32_t>(v[1]),
                                        std::bit_cast<std::uint32_t>(v[2])};
  };
  thread_local std::vector<Use> uses;  // reused: campaigns call this once per case
  uses.clear();
  if (tris.size() < 2) return;
  for (std::uint32_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const auto p = bits(tris[i][(k + 1) % 3]), q = bits(tris[i][(k + 2) % 3]);
      if (p == q) continue;  // a degenerate edge
      Use u;
      const bool forward = p < q;
      const auto& a = forward ? p : q;
      const auto& b = forward ? q : p;
      for (int c = 0; c < 3; ++c) u.key[c] = a[c], u.key[3 + c] = b[c];
      u.forward = forward;
      u.tri = i;
      u.k = k;
      uses.push_back(u);
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.key < y.key; });
  for (std::size_t a = 0; a < uses.size();) {
    std::size_t b = a;
    while (b < uses.size() && uses[b].key == uses[a].key) ++b;
    // Every pair of uses of the same edge (two for a manifold patch).
    for (std::size_t i = a; i < b; ++i)
      for (std::size_t j = i + 1; j < b; ++j)
        if (uses[i].tri != uses[j].tri)
          check_shared_edge(samples[uses[i].tri], uses[i].k, samples[uses[j].tri], uses[j].k,
                            uses[i].forward != uses[j].forward, out);
    a = b;
  }
}

}  // namespace wtcheck
