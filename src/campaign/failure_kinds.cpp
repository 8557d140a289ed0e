#include "campaign/failure_kinds.h"

#include "oracle/oracle.h"

namespace wtcheck {

std::string failure_kind_name(int kind) {
  if (kind < kVerdictCount) return std::string(to_string(Verdict(kind)));
  return "metamorphic_" + std::string(to_string(Relation(kind - kVerdictCount)));
}

std::optional<int> failure_kind_from_name(std::string_view name) {
  for (int k = 0; k < kFailureKinds; ++k)
    if (failure_kind_name(k) == name) return k;
  return std::nullopt;
}

KernelOutcome find_failures(const KernelInfo& kernel, const Case& c, const CaseContext& ctx,
                            std::span<const std::optional<KernelHit>> hits, MetamorphicChecker& checker) {
  KernelOutcome out;
  out.verdicts = judge_case(ctx, kernel.culls_backfaces, hits);
  std::vector<char> band(c.triangles.size());
  for (std::size_t t = 0; t < band.size(); ++t)
    band[t] = kernel.culls_backfaces ? ctx.oracle[t].in_band_cull : ctx.oracle[t].in_band;
  out.metamorphic = checker.check(kernel, c, hits, band);
  for (int v = 0; v < kVerdictCount; ++v)
    if (out.verdicts.failed[v]) out.failures |= 1u << v;
  out.failures |= out.metamorphic.violated << kVerdictCount;
  return out;
}

FailureMask find_failures(const KernelInfo& kernel, const Case& c) {
  oracle::Stats stats;
  std::vector<oracle::PairResult> o;
  o.reserve(c.triangles.size());
  for (const Triangle& t : c.triangles) o.push_back(oracle::classify(c.ray, t, stats));
  const CaseContext ctx = make_case_context(c.triangles, o);
  std::vector<std::optional<KernelHit>> hits(c.triangles.size());
  KernelStats ks;
  kernel.impl->intersect(c.ray, c.triangles, hits, ks);
  MetamorphicChecker checker;
  return find_failures(kernel, c, ctx, hits, checker).failures;
}

}  // namespace wtcheck
