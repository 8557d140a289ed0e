// The campaign engine: determinism across thread counts, the predictions
// on edge_aimed, the gate, and saved failures that replay from the file alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "adversarial_cases.h"
#include "campaign/campaign.h"
#include "judge/judge.h"
#include "judge/verdicts.h"
#include "generators/generator.h"
#include "io/case_io.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

CampaignConfig config(std::uint64_t cases, unsigned threads) {
  CampaignConfig cfg;
  for (const KernelInfo& k : all_kernels()) cfg.kernels.push_back(&k);
  for (const GeneratorInfo& g : all_generators()) cfg.generators.push_back(&g);
  cfg.cases = cases;
  cfg.seed = 42;
  cfg.threads = threads;
  cfg.max_failures = 3;
  return cfg;
}

const ResultRow& row(const CampaignResult& r, std::string_view k, std::string_view g) {
  for (const ResultRow& x : r.rows)
    if (x.kernel == k && x.generator == g) return x;
  throw std::runtime_error("no row");
}

TEST(Campaign, SameCountsWhateverTheThreadCount) {
  const CampaignResult one = run_campaign(config(3000, 1), {});
  const CampaignResult two = run_campaign(config(3000, 2), {});
  const CampaignResult three = run_campaign(config(3000, 3), {});
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].counts, two.rows[i].counts) << one.rows[i].kernel << "/" << one.rows[i].generator;
    EXPECT_EQ(one.rows[i].counts, three.rows[i].counts);
  }
  EXPECT_EQ(one.generators, two.generators);
  ASSERT_EQ(one.failures.size(), two.failures.size());
  for (std::size_t i = 0; i < one.failures.size(); ++i) {
    EXPECT_EQ(one.failures[i].index, two.failures[i].index);
    EXPECT_EQ(one.failures[i].verdict, two.failures[i].verdict);
  }
}

TEST(Campaign, DifferentSeedsGiveDifferentCases) {
  CampaignConfig a = config(2000, 2), b = config(2000, 2);
  b.seed = 43;
  EXPECT_NE(run_campaign(a, {}).generators, run_campaign(b, {}).generators);
}

// The prediction on edge_aimed: moller_trumbore shows cracks and
// watertight shows zero cracks and zero false negatives.
TEST(Campaign, EdgeAimedCracksMollerTrumboreButNotWatertight) {
  CampaignConfig cfg = config(40000, 2);
  cfg.generators = {find_generator("edge_aimed")};
  cfg.gate = {find_kernel("watertight"), find_kernel("moller_trumbore")};
  const CampaignResult r = run_campaign(cfg, {});
  EXPECT_GT(row(r, "moller_trumbore", "edge_aimed").counts.cracks, 0u);
  for (const char* k : {"watertight", "watertight_cull", "watertight_nofallback"}) {
    EXPECT_EQ(row(r, k, "edge_aimed").counts.cracks, 0u) << k;
    EXPECT_EQ(row(r, k, "edge_aimed").counts.false_negatives, 0u) << k;
  }
  // The generator really aims at the edge: many pairs are exact edge hits.
  const GeneratorSummary& g = r.generators[0];
  EXPECT_GT(g.categories[int(oracle::Category::edge)], g.cases / 4);
  EXPECT_EQ(r.gate_failed, std::vector<std::string>{"moller_trumbore"});
  EXPECT_FALSE(r.gate_passed());
}

TEST(Campaign, SavedFailuresReplayFromTheFileAlone) {
  const auto dir = std::filesystem::temp_directory_path() / "wtcheck_test_campaign_failures";
  std::filesystem::remove_all(dir);
  CampaignConfig cfg = config(4000, 2);
  cfg.generators = {find_generator("edge_aimed")};
  cfg.kernels = {find_kernel("moller_trumbore")};
  const CampaignResult r = run_campaign(cfg, dir);
  ASSERT_FALSE(r.failures.empty());
  for (const FailureRecord& f : r.failures) {
    const Case c = load_case(dir / f.file);
    EXPECT_EQ(case_content_hash(c) + ".json", std::filesystem::path(f.file).filename().string());
    // The saved case alone, judged afresh, fails the way the campaign recorded.
    const std::optional<int> kind = failure_kind_from_name(f.verdict);
    ASSERT_TRUE(kind.has_value()) << f.verdict;
    EXPECT_TRUE(judge_case(*find_kernel(f.kernel), c).fails(*kind)) << f.verdict << " " << f.file;
  }
  std::filesystem::remove_all(dir);
}

// Whether every vertex-origin difference and direction component is zero or within
// [2^-30, 2^30]: there the kernel's products and depth stay normal floats. Outside,
// float overflow and underflow break the paper's argument (see tests/corpus/overflow_*).
bool within_float_range(const Case& c) {
  auto ok = [](float x) { return x == 0.0f || (std::fabs(x) >= 0x1p-30f && std::fabs(x) <= 0x1p30f); };
  for (int k = 0; k < 3; ++k) {
    if (!ok(c.ray.dir[k])) return false;
    for (const Triangle& t : c.triangles)
      for (int v = 0; v < 3; ++v)
        if (!ok(float(double(t[v][k]) - double(c.ray.org[k])))) return false;
  }
  return true;
}

// On the oracle's own adversarial mix (exponent gaps, exact vertices, parallel and
// degenerate cases), the shipped watertight kernel never has a false negative outside
// the band where float range suffices.
TEST(Campaign, WatertightHasNoFalseNegativesOnAdversarialMix) {
  const KernelInfo& wt = *find_kernel("watertight");
  Counts total;
  oracle::Stats st;
  Judge judge;
  std::uint64_t in_domain = 0;
  for (std::uint64_t i = 0; i < 100000; ++i) {
    const Case c = testing::adversarial_case(5, i);
    if (!within_float_range(c)) continue;
    ++in_domain;
    CaseFacts facts;
    facts.establish(c, st);
    const Judgement out = judge.run(wt, c, facts);
    if (out.counts.false_negatives + out.counts.cracks > 0 && total.false_negatives + total.cracks < 3)
      ADD_FAILURE() << "watertight misses case " << i << ":\n" << case_to_json(c).dump();
    total += out.counts;
  }
  EXPECT_GT(in_domain, 50000u);
  EXPECT_EQ(total.false_negatives, 0u);
  EXPECT_EQ(total.cracks, 0u);
}

// The judge reuses a case's exact edge signs from one probe to the next where the sheared
// vertices are equal bit for bit; the next probe's sign checks must equal what it finds
// alone. watertight_nofallback shares watertight's shear, watertight@fma (contracted) often
// does not: both branches are taken.
TEST(Judge, ALaterProbesSignChecksEqualItsOwnAlone) {
  const KernelInfo* const kernels[3] = {find_kernel("watertight"), find_kernel("watertight_nofallback"),
                                        find_kernel("watertight@fma")};
  for (const KernelInfo* k : kernels) ASSERT_TRUE(k && k->edges);
  oracle::Stats st;
  Judge shared, alone;
  SignViolations total;
  std::uint64_t equal_shear = 0, other_shear = 0;
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 200; ++i) {
      const Case c = g.make(7, i);
      CaseFacts facts;
      facts.establish(c, st);
      std::vector<std::vector<std::optional<KernelHit>>> hits(3, std::vector<std::optional<KernelHit>>(c.triangles.size()));
      KernelStats ks;
      for (int k = 0; k < 3; ++k) kernels[k]->impl->intersect(c.ray, c.triangles, hits[std::size_t(k)], ks);
      shared.start(c, facts);
      for (int k = 0; k < 3; ++k) {
        const Judgement j = shared.judge(*kernels[k], hits[std::size_t(k)]);
        const Judgement a = alone.judge(*kernels[k], c, facts, hits[std::size_t(k)]);
        ASSERT_EQ(j.counts.sign, a.counts.sign) << kernels[k]->name << " on " << g.name << " case " << i;
        total += j.counts.sign;
      }
      for (const Triangle& t : c.triangles)
        ++(same_sheared_vertices(kernels[1]->edges(c.ray, t), kernels[2]->edges(c.ray, t)) ? equal_shear : other_shear);
    }
  EXPECT_GT(equal_shear, 0u);
  EXPECT_GT(other_shear, 0u);
  // Exact ties, for the reused signs to get right.
  EXPECT_GT(total.exact_zero_edges, 0u);
}

}  // namespace
}  // namespace wtcheck
