// Numerical stability of the watertight kernels on every hard generator: finite
// results, barycentrics in [0, 1] summing to 1 within the derived bound, t inside
// the derived enclosure, and the metamorphic relations wherever they can hold.
//
// Derived bounds (docs/stability.md):
//  - each of u, v, w is fl(X / det) with X of the sign of det and |X| <= |det| in float
//    (det = fl(U + V + W) is monotone in its same-signed terms), so 0 <= u, v, w <= 1;
//  - det = fl(fl(U + V) + W) is within gamma_2 of U + V + W for same-signed terms and each
//    quotient adds eps, so |u + v + w - 1| <= (gamma_2 + eps)(1 + eps) < 3.0001 * 2^-24;
//  - t lies in the oracle's enclosure [t_lo, t_hi] of the kernel's t (Section 3.3's vertex
//    perturbation plus float evaluation of T, det and T / det).
#include <gtest/gtest.h>

#include <cmath>

#include "judge/judge.h"
#include "generators/generator.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

constexpr double kSumBound = 3.0001 * 0x1p-24;

bool tie(const Vec3f& d) {
  float a[3] = {std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])};
  std::sort(a, a + 3);
  return a[2] == a[1];
}

struct Tally {
  std::uint64_t hits = 0, nonfinite = 0, bary_range = 0, bary_sum = 0, t_checked = 0, t_outside = 0,
                metamorphic_outside_band = 0, relabel_without_tie = 0;
};

class Stability : public ::testing::TestWithParam<std::string> {};

TEST_P(Stability, WatertightResultsStayWithinTheirDerivedBounds) {
  const GeneratorInfo* g = find_generator(GetParam());
  ASSERT_NE(g, nullptr);
  const std::uint64_t cases = GetParam() == "closed_small" ? 300 : 4000;
  for (const char* kname : {"watertight", "watertight_cull", "watertight_nofallback"}) {
    const KernelInfo& k = *find_kernel(kname);
    Tally t;
    Judge judge;
    for (std::uint64_t i = 0; i < cases; ++i) {
      const Case c = g->make(77, i);
      oracle::Stats st;
      CaseFacts facts;
      facts.establish(c, st);
      const std::span<const oracle::PairResult> o = facts.oracle();
      std::vector<std::optional<KernelHit>> hits;
      const Judgement out = judge.run(k, c, facts, &hits);
      for (std::size_t j = 0; j < hits.size(); ++j) {
        if (!hits[j]) continue;
        const KernelHit& h = *hits[j];
        ++t.hits;
        if (!std::isfinite(h.t) || !std::isfinite(h.u) || !std::isfinite(h.v) || !std::isfinite(h.w)) {
          ++t.nonfinite;
          continue;
        }
        for (float b : {h.u, h.v, h.w}) t.bary_range += !(b >= 0.0f && b <= 1.0f);
        t.bary_sum += std::fabs((double(h.u) + double(h.v)) + double(h.w) - 1.0) > kSumBound;
        if (o[j].t_bounded) {
          ++t.t_checked;
          if (!(double(h.t) >= o[j].t_lo && double(h.t) <= o[j].t_hi)) {
            ++t.t_outside;
            if (t.t_outside <= 2)
              ADD_FAILURE() << kname << " t " << h.t << " outside [" << o[j].t_lo << ", " << o[j].t_hi
                            << "]: " << case_to_json(c).dump();
          }
        }
      }
      const RelationMask decisive = out.metamorphic.outside_band & ~(1u << int(Relation::relabel));
      t.metamorphic_outside_band += decisive != 0;
      t.relabel_without_tie += ((out.metamorphic.violated >> int(Relation::relabel)) & 1u) && !tie(c.ray.dir);
    }
    EXPECT_EQ(t.nonfinite, 0u) << kname;
    EXPECT_EQ(t.bary_range, 0u) << kname;
    EXPECT_EQ(t.bary_sum, 0u) << kname;
    EXPECT_EQ(t.t_outside, 0u) << kname << " of " << t.t_checked;
    EXPECT_EQ(t.metamorphic_outside_band, 0u) << kname;
    EXPECT_EQ(t.relabel_without_tie, 0u) << kname;
    if (GetParam() != "subnormal" && !k.culls_backfaces) {
      EXPECT_GT(t.t_checked, 0u) << kname;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(HardGenerators, Stability,
                         ::testing::Values("edge_aimed", "needles", "tiny_far", "fans", "shared_edges",
                                           "grazing", "huge_near", "large_offset", "subnormal",
                                           "vertex_exact", "axis_ties", "closed_small"));

}  // namespace
}  // namespace wtcheck
