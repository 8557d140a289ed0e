// The paper's premise (no underflow, no overflow in its float computation) and what the
// band forgives outside it: nothing beyond the vertex perturbation. Centroid rays of
// triangles on subnormal lattices are robust hits that `watertight` misses (its fallback
// casts the exact double edge values back to float, where they are 0) and
// `watertight_widefallback` finds; the gate counts those misses unless `--premise paper`.
#include <gtest/gtest.h>

#include <cmath>

#include "campaign/campaign.h"
#include "judge/verdicts.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"
#include "oracle/premise.h"
#include "reports/report_json.h"
#include "reports/report_parse.h"

namespace wtcheck {
namespace {

oracle::PairResult classify(const Ray& r, const Triangle& t) {
  oracle::Stats s;
  return oracle::classify(r, t, s);
}

std::optional<KernelHit> run(const char* kernel, const Ray& r, const Triangle& t) {
  std::optional<KernelHit> h;
  KernelStats st;
  find_kernel(kernel)->impl->intersect(r, std::span(&t, 1), std::span(&h, 1), st);
  return h;
}

// A right triangle with legs of 3000 lattice steps of size `step` in the plane z = 0, and
// a ray along +z through its centroid (1000, 1000): about a thousand steps from every
// edge (707 from the hypotenuse).
struct LatticeCase {
  Triangle tri;
  Ray ray;
};
LatticeCase lattice_case(int log2_step) {
  const float s = std::ldexp(1.0f, log2_step);
  LatticeCase c;
  c.tri = Triangle{{Vec3f(0, 0, 0), Vec3f(3000 * s, 0, 0), Vec3f(0, 3000 * s, 0)}};
  c.ray = Ray{Vec3f(1000 * s, 1000 * s, -500 * s), Vec3f(0, 0, 1), 0.0f, INFINITY};
  return c;
}

TEST(Premise, HoldsOnOrdinaryPairs) {
  const Triangle t{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}};
  EXPECT_TRUE(oracle::paper_premise(Ray{Vec3f(0.25f, 0.25f, -1), Vec3f(0, 0, 1), 0, INFINITY}, t).holds());
  EXPECT_TRUE(oracle::paper_premise(Ray{Vec3f(3, -2, -1), Vec3f(0.3f, 0.2f, 1), 0, 100}, t).holds());
  // Exact subnormal values are not an underflow: a subnormal difference, a product by 1.
  const float tiny = 0x1p-140f;
  EXPECT_TRUE(oracle::paper_premise(Ray{Vec3f(0.25f, 0.25f, -tiny), Vec3f(0, 0, 1), 0, INFINITY}, t).holds());
}

TEST(Premise, FlagsUnderflowAndOverflow) {
  const LatticeCase c = lattice_case(-149);
  const oracle::Premise p = oracle::paper_premise(c.ray, c.tri);
  EXPECT_TRUE(p.underflow);
  EXPECT_FALSE(p.overflow);
  // Products of sheared coordinates near 2^70 overflow float.
  const float big = 0x1p70f;
  const Triangle huge{{Vec3f(0, 0, 0), Vec3f(big, 0, 0), Vec3f(0, big, 0)}};
  const oracle::Premise q = oracle::paper_premise(Ray{Vec3f(0.25f * big, 0.25f * big, -1), Vec3f(0, 0, 1), 0, INFINITY}, huge);
  EXPECT_TRUE(q.overflow);
  // A direction below 2^-128 overflows the float 1 / Dz.
  const Triangle unit{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}};
  EXPECT_TRUE(oracle::paper_premise(Ray{Vec3f(0.25f, 0.25f, -1), Vec3f(0, 0, 0x1p-130f), 0, INFINITY}, unit).overflow);
}

TEST(Premise, CentroidRayOfSubnormalLatticeTriangleIsRobust) {
  for (const int log2_step : {-149, -120}) {
    SCOPED_TRACE(log2_step);
    const LatticeCase c = lattice_case(log2_step);
    const oracle::PairResult r = classify(c.ray, c.tri);
    EXPECT_EQ(r.category, oracle::Category::interior);
    EXPECT_FALSE(r.premise.holds());
    // Section 3.3's perturbation here is a few times 2^-150, far less than the thousand
    // lattice steps to the edges: the hit is robust.
    EXPECT_FALSE(r.in_band);
    EXPECT_FALSE(r.in_band_cull);
    ASSERT_NE(r.facing, 0);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(oracle::robustly(r.edge_robust[k], r.facing)) << k;
    // The paper's kernel misses it (every edge product is 0 in float; the double fallback
    // is exact, and 0 again once cast back to float); the wide fallback hits it.
    EXPECT_FALSE(run("watertight", c.ray, c.tri).has_value());
    const std::optional<KernelHit> wide = run("watertight_widefallback", c.ray, c.tri);
    ASSERT_TRUE(wide.has_value());
    EXPECT_EQ(wide->t, r.t);
    // Judged: a false negative, outside the premise.
    const CaseContext ctx = make_case_context(std::span(&c.tri, 1), std::span(&r, 1));
    const std::optional<KernelHit> miss;
    Counts counts;
    const VerdictMask failed = decide_verdicts(ctx, false, std::span(&miss, 1), counts);
    // A lone triangle's robust interior miss is also a crack.
    EXPECT_EQ(failed, (VerdictMask(1) << int(Verdict::false_negative)) | (VerdictMask(1) << int(Verdict::crack)));
    EXPECT_EQ(counts.false_negatives, 1u);
    EXPECT_EQ(counts.false_negatives_outside_premise, 1u);
    EXPECT_EQ(counts.pairs_outside_premise, 1u);
    EXPECT_EQ(counts.boundary_misses, 0u);
  }
}

// Triangles of about 2^-110 (edge products near 2^-220 underflow in float), hit at
// interior points by rays of every direction.
TEST(Premise, TrianglesAt2PowMinus110AreMissedByTheCastAndFoundByTheWideFallback) {
  const float s = 0x1p-110f;
  const Triangle t{{Vec3f(0, 0, 0), Vec3f(s, 0.25f * s, 0.5f * s), Vec3f(0.125f * s, s, 0.25f * s)}};
  const Vec3f dirs[] = {Vec3f(0, 0, 1), Vec3f(0.25f, -0.5f, 1), Vec3f(-1, 0.375f, -0.5f), Vec3f(0.5f, 1, 0.125f)};
  int robust = 0, cast_misses = 0, wide_misses = 0;
  for (const Vec3f& d : dirs) {
    // From a point 2^-110 back along d to the point 0.4 a + 0.3 b + 0.3 c.
    Vec3f p;
    for (int k = 0; k < 3; ++k) p[k] = 0.4f * t[0][k] + 0.3f * t[1][k] + 0.3f * t[2][k] - s * d[k];
    const Ray ray{p, d, 0.0f, INFINITY};
    const oracle::PairResult r = classify(ray, t);
    ASSERT_FALSE(r.premise.holds());
    if (!oracle::is_hit(r.category) || r.in_band) continue;
    ++robust;
    cast_misses += !run("watertight", ray, t).has_value();
    wide_misses += !run("watertight_widefallback", ray, t).has_value();
  }
  EXPECT_EQ(robust, 4);
  EXPECT_EQ(cast_misses, 4);
  EXPECT_EQ(wide_misses, 0);
}

CampaignConfig subnormal_campaign(GatePremise premise) {
  CampaignConfig cfg;
  cfg.kernels = {find_kernel("watertight"), find_kernel("watertight_widefallback")};
  cfg.generators = {find_generator("subnormal")};
  cfg.cases = 4000;
  cfg.threads = 2;
  cfg.gate = cfg.kernels;
  cfg.gate_premise = premise;
  return cfg;
}

TEST(Premise, GateCountsFailuresOutsideThePremiseUnlessAskedNotTo) {
  const CampaignResult all = run_campaign(subnormal_campaign(GatePremise::all), {});
  const Counts& wt = all.rows[0].counts;
  const Counts& wide = all.rows[1].counts;
  EXPECT_GT(wt.false_negatives, 0u);
  EXPECT_EQ(wt.false_negatives_outside_premise, wt.false_negatives);
  EXPECT_EQ(wt.cracks_outside_premise, wt.cracks);
  EXPECT_EQ(wt.pairs_outside_premise, wt.pairs);
  EXPECT_EQ(all.generators[0].outside_premise, all.generators[0].pairs);
  EXPECT_EQ(wide.false_negatives, 0u);
  EXPECT_EQ(wide.cracks, 0u);
  EXPECT_EQ(all.gate_failed, std::vector<std::string>{"watertight"});

  const CampaignResult paper = run_campaign(subnormal_campaign(GatePremise::paper), {});
  EXPECT_EQ(paper.rows[0].counts, wt);
  EXPECT_TRUE(paper.gate_passed());
  // The premise is part of the report and survives a round trip.
  const CampaignResult back = report_from_json(report_to_json(paper), "report.json");
  EXPECT_EQ(back.gate_premise, GatePremise::paper);
  const Counts& b = back.rows[0].counts;
  EXPECT_EQ(b.false_negatives_outside_premise, wt.false_negatives_outside_premise);
  EXPECT_EQ(b.cracks_outside_premise, wt.cracks_outside_premise);
  EXPECT_EQ(b.pairs_outside_premise, wt.pairs_outside_premise);
  EXPECT_EQ(back.generators[0].outside_premise, paper.generators[0].outside_premise);
  EXPECT_TRUE(failed_gates(back).empty());
}

// Inside the premise neither kernel has a false negative or a crack, on any generator.
TEST(Premise, NoFailureInsideThePremiseOnAnyGenerator) {
  CampaignConfig cfg = subnormal_campaign(GatePremise::paper);
  cfg.generators.clear();
  for (const GeneratorInfo& g : all_generators()) cfg.generators.push_back(&g);
  cfg.cases = 3000;
  const CampaignResult r = run_campaign(cfg, {});
  for (const ResultRow& row : r.rows) {
    EXPECT_EQ(gated_failures(row.counts, GateRule{GatePremise::paper}).total(), 0u) << row.kernel << " " << row.generator;
    if (row.kernel == "watertight_widefallback") {
      EXPECT_EQ(row.counts.false_negatives, 0u) << row.generator;
    }
  }
}

}  // namespace
}  // namespace wtcheck
