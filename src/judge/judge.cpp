#include "judge/judge.h"

#include "judge/sign_checks.h"

namespace wtcheck {

void CaseFacts::establish(const Case& c, oracle::Stats& stats) {
  oracle_.resize(c.triangles.size());
  for (std::size_t t = 0; t < c.triangles.size(); ++t) oracle_[t] = oracle::classify(c.ray, c.triangles[t], stats);
  make_case_context(c.triangles, oracle_, context_);
}

Judgement Judge::judge(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                       std::span<const std::optional<KernelHit>> hits) {
  const std::size_t n = c.triangles.size();
  const CaseContext& ctx = facts.context();
  Judgement out;
  // The verdicts.
  const CaseOutcome verdicts = decide_verdicts(ctx, kernel.culls_backfaces, hits);
  out.counts = verdicts.counts;
  for (int v = 0; v < kVerdictCount; ++v)
    if (verdicts.failed[v]) out.failures |= 1u << v;
  // The metamorphic relations, forgiven where the pair is in this kernel's band.
  band_.resize(n);
  for (std::size_t t = 0; t < n; ++t) band_[t] = kernel.culls_backfaces ? ctx.oracle[t].in_band_cull : ctx.oracle[t].in_band;
  const MetamorphicResult m = out.metamorphic = metamorphic_.check_relations(kernel, c, hits, band_);
  out.counts.metamorphic_outside_band += m.outside_band != 0;
  out.counts.metamorphic_violations += m.violated != 0;
  for (int rel = 0; rel < kRelationCount; ++rel) out.counts.metamorphic_by_relation[std::size_t(rel)] += (m.violated >> rel) & 1u;
  out.failures |= m.violated << kVerdictCount;
  // Claims 1-3 on the instrumented 2D stage: every pair, then every shared edge.
  if (kernel.edges) {
    samples_.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      samples_[t] = kernel.edges(c.ray, c.triangles[t]);
      check_edge_signs(samples_[t], out.counts.sign);
    }
    check_shared_edges(ctx.all, samples_, out.counts.sign);
    out.counts.sign_checked_pairs += n;
  }
  return out;
}

Judgement Judge::run(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                     std::vector<std::optional<KernelHit>>* hits_out) {
  std::vector<std::optional<KernelHit>>& hits = hits_out ? *hits_out : hits_;
  hits.assign(c.triangles.size(), std::nullopt);
  KernelStats stats;
  kernel.impl->intersect(c.ray, c.triangles, hits, stats);
  Judgement j = judge(kernel, c, facts, hits);
  j.counts.fallbacks += stats.fallbacks;
  return j;
}

Judgement judge_case(const KernelInfo& kernel, const Case& c) {
  oracle::Stats stats;
  CaseFacts facts;
  facts.establish(c, stats);
  Judge judge;
  return judge.run(kernel, c, facts);
}

}  // namespace wtcheck
