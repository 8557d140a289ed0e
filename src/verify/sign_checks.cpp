#include "verify/sign_checks.h"

#include <bit>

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

bool same_bits(const Vec3f& a, const Vec3f& b) {
  for (int k = 0; k < 3; ++k)
    if (std::bit_cast<std::uint32_t>(a[k]) != std::bit_cast<std::uint32_t>(b[k])) return false;
  return true;
}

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

void check_anticommutativity(std::span<const Triangle> tris, std::span<const EdgeSample> samples,
                             SignViolations& out) {
  const float* single[2][3];
  const float* used[2][3];
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      const EdgeSample* s[2] = {&samples[i], &samples[j]};
      const Triangle* t[2] = {&tris[i], &tris[j]};
      for (int m = 0; m < 2; ++m) {
        single[m][0] = &s[m]->U0;
        single[m][1] = &s[m]->V0;
        single[m][2] = &s[m]->W0;
        used[m][0] = &s[m]->U;
        used[m][1] = &s[m]->V;
        used[m][2] = &s[m]->W;
      }
      for (int a = 0; a < 3; ++a) {
        const Vec3f& p0 = (*t[0])[(a + 1) % 3];
        const Vec3f& q0 = (*t[0])[(a + 2) % 3];
        for (int b = 0; b < 3; ++b) {
          const Vec3f& p1 = (*t[1])[(b + 1) % 3];
          const Vec3f& q1 = (*t[1])[(b + 2) % 3];
          const bool opposite = same_bits(p0, q1) && same_bits(q0, p1);
          const bool same = same_bits(p0, p1) && same_bits(q0, q1);
          if (!opposite && !same) continue;
          if (same_bits(p0, q0)) continue;  // a degenerate edge
          // The single-precision values, compared as numbers: x - x rounds to +0 in both
          // triangles, so a zero edge is +0 on both sides, equal but not bitwise negated.
          const float x = *single[0][a], y = *single[1][b];
          if (opposite ? x != -y : x != y) ++out.anticommutative;
          // The values the tests use: one triangle may have fallen back (for another
          // edge) and the other not, so only their signs must agree.
          const int sx = sign_of(*used[0][a]), sy = sign_of(*used[1][b]);
          if (opposite ? sx != -sy : sx != sy) ++out.shared_sign_mismatch;
        }
      }
    }
  }
}

}  // namespace wtcheck
