#include "judge/judge.h"


namespace wtcheck {

void CaseFacts::identify_vertices(const Case& c) { analyze_patch(c.triangles, {}, context_.all); }

void CaseFacts::classify(const Case& c, oracle::Stats& stats) {
  // The storage only grows: the oracle constructs every result in place, so results
  // made by a resize would be written twice.
  oracle_size_ = c.triangles.size();
  if (oracle_.size() < oracle_size_) oracle_.resize(oracle_size_);
  const PatchTopology& p = context_.all;
  const oracle::PatchIds ids{p.vertex_id, int(p.vertex_use.size()), p.vertex_corner};
  oracle::classify_each(c.ray, c.triangles, ids, results(), stats);
}

void CaseFacts::build_context(const Case& c) {
  finish_case_context(c.triangles, oracle(), context_);
  columns_.assign(c.triangles);
}

void Judge::start(const Case& c, const CaseFacts& facts) {
  case_ = &c;
  facts_ = &facts;
  metamorphic_.start(c, facts.columns());
  signs_.clear();
}

const SignViolations& Judge::sign_checks(EdgeProbe probe) {
  for (const auto& [p, sv] : signs_)
    if (p == probe) return sv;
  // Claims 1-3 on the instrumented 2D stage: every pair, then every shared edge.
  const Case& c = *case_;
  SignViolations sv;
  const std::size_t n = c.triangles.size();
  samples_.resize(n);
  exact_.resize(n);
  probe.each(c.ray, c.triangles, samples_);
  // A pair whose sheared vertices equal, bit for bit, those of the case's previous probe
  // has its exact edge signs already.
  const bool have_previous = !signs_.empty();
  for (std::size_t t = 0; t < n; ++t) {
    exact_[t] = have_previous && same_sheared_vertices(samples_[t], previous_samples_[t]) ? previous_exact_[t]
                                                                                        : exact_edge_signs(samples_[t]);
    check_edge_signs(samples_[t], exact_[t], sv);
  }
  check_shared_edges(facts_->context().all, samples_, sv);
  samples_.swap(previous_samples_);
  exact_.swap(previous_exact_);
  signs_.emplace_back(probe, sv);
  return signs_.back().second;
}

FailureMask Judge::judge(const KernelInfo& kernel, std::span<const std::optional<KernelHit>> hits, Counts& into,
                         MetamorphicResult* relations) {
  const std::size_t n = case_->triangles.size();
  const CaseContext& ctx = facts_->context();
  // The verdicts.
  FailureMask failures = decide_verdicts(ctx, kernel.culls_backfaces, hits, into);
  // The metamorphic relations, forgiven where the pair is in this kernel's band.
  const MetamorphicResult m =
      metamorphic_.check_relations(kernel, hits, kernel.culls_backfaces ? ctx.in_band_cull : ctx.in_band);
  if (relations) *relations = m;
  into.metamorphic_outside_band += m.outside_band != 0;
  into.metamorphic_violations += m.violated != 0;
  for (int rel = 0; rel < kRelationCount; ++rel) into.metamorphic_by_relation[std::size_t(rel)] += (m.violated >> rel) & 1u;
  failures |= m.violated << kVerdictCount;
  // The sign checks, for an instrumented kernel.
  if (kernel.edges) {
    into.sign += sign_checks(kernel.edges);
    into.sign_checked_pairs += n;
  }
  return failures;
}

Judgement Judge::judge(const KernelInfo& kernel, std::span<const std::optional<KernelHit>> hits) {
  Judgement out;
  out.failures = judge(kernel, hits, out.counts, &out.metamorphic);
  return out;
}

Judgement Judge::judge(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                       std::span<const std::optional<KernelHit>> hits) {
  start(c, facts);
  return judge(kernel, hits);
}

Judgement Judge::run(const KernelInfo& kernel, const Case& c, const CaseFacts& facts,
                     std::vector<std::optional<KernelHit>>* hits_out) {
  std::vector<std::optional<KernelHit>>& hits = hits_out ? *hits_out : hits_;
  hits.assign(c.triangles.size(), std::nullopt);
  KernelStats stats;
  kernel.impl->intersect_batch(c.ray, {c.triangles, &facts.columns()}, hits, stats);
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
