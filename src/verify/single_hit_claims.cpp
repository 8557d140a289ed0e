#include "verify/single_hit_claims.h"

#include <fmt/format.h>

#include "campaign/campaign.h"
#include "io/atomic_file.h"
#include "judge/failure_kinds.h"
#include "judge/verdicts.h"

namespace wtcheck {
namespace {

constexpr const char* kSingleKernels[] = {"watertight_single", "watertight_single_cull"};
constexpr const char* kControlKernel = "watertight";

bool is_single_kernel(const std::string& k) { return k == kSingleKernels[0] || k == kSingleKernels[1]; }

// The first saved case (generator order, then case index) where a single kernel fails
// what the claim says: a false negative, a crack or a single-hit violation.
const FailureRecord* first_counterexample(const CampaignResult& r) {
  const std::string kinds[] = {failure_kind_name(int(Verdict::false_negative)), failure_kind_name(int(Verdict::crack)),
                               failure_kind_name(int(Verdict::single_hit_violation))};
  const auto rank = [&](const FailureRecord& f) {
    std::size_t g = 0;
    while (g < r.generators.size() && r.generators[g].generator != f.generator) ++g;
    return std::make_pair(g, f.index);
  };
  const FailureRecord* best = nullptr;
  for (const FailureRecord& f : r.failures) {
    if (!is_single_kernel(f.kernel) || (f.verdict != kinds[0] && f.verdict != kinds[1] && f.verdict != kinds[2]))
      continue;
    if (!best || rank(f) < rank(*best)) best = &f;
  }
  return best;
}

}  // namespace

Claim check_single_hit_claim(const ExhaustiveResult& paper_kernel, std::string_view grid_name, std::uint64_t cases,
                             std::uint64_t seed, unsigned threads, const std::filesystem::path& stage) {
  // The campaign: the single kernels and the paper's kernel on every generator.
  CampaignConfig cfg;
  for (const char* k : kSingleKernels) cfg.kernels.push_back(find_kernel(k));
  cfg.kernels.push_back(find_kernel(kControlKernel));
  for (const GeneratorInfo& g : all_generators()) cfg.generators.push_back(&g);
  cfg.cases = cases;
  cfg.seed = seed;
  cfg.threads = threads;
  const std::filesystem::path rel = "single_hit";
  const CampaignResult run = run_campaign(cfg, stage / rel);
  Counts single, control;
  for (const ResultRow& row : run.rows) (is_single_kernel(row.kernel) ? single : control) += row.counts;

  // The search at 6, 8 and 11 bits.
  ExhaustiveOptions eo;
  eo.grid = paper_kernel.grid;
  eo.threads = threads;
  eo.variant = ExhaustiveVariant::watertight_single;
  const ExhaustiveResult ex = run_exhaustive(eo);
  write_file_atomic(stage / "exhaustive_single_hit.txt", format_exhaustive_report(ex));

  Claim c;
  c.id = "single_hit";
  c.section = "(beyond the paper)";
  c.claim = "watertight_single reports a ray through an inner edge or vertex exactly once (a silhouette 0 or 2 "
            "times), with no false negative and no crack; the paper's kernel, which counts a zero edge value as "
            "inside for both neighbours, does not.";
  c.method = fmt::format(
      "campaign of watertight_single, watertight_single_cull and watertight on every generator, {} cases each (seed "
      "{}), judged by the exact oracle; bounded exhaustive search of watertight_single at 6, 8 and 11 bits ({} grid), "
      "the paper's kernel on the same grid as the negative control",
      cases, seed, grid_name);
  bool search_ok = ex.ok(), control_fails = control.single_hit_violations > 0;
  std::string per;
  for (std::size_t i = 0; i < ex.precisions.size(); ++i) {
    const PrecisionResult& p = ex.precisions[i];
    const std::uint64_t ctl = i < paper_kernel.precisions.size() ? paper_kernel.precisions[i].single_hit_violations : 0;
    control_fails = control_fails && ctl > 0;
    per += fmt::format("; P = {}: {} rays checked, {} violations, {} cracks, {} differences where the transform rounds "
                       "(paper's kernel: {} violations)",
                       p.precision, p.single_hit_checked, p.single_hit_violations, p.cracks,
                       p.single_hit_differences_rounded_transform, ctl);
    c.data[fmt::format("P{}", p.precision)] = {{"checked", p.single_hit_checked},
                                                 {"violations", p.single_hit_violations},
                                                 {"differences_rounded_transform", p.single_hit_differences_rounded_transform},
                                                 {"cracks", p.cracks},
                                                 {"paper_kernel_violations", ctl}};
  }
  c.data["campaign"] = {{"pairs", single.pairs},
                        {"false_negatives", single.false_negatives},
                        {"cracks", single.cracks},
                        {"single_hit_violations", single.single_hit_violations},
                        {"double_hits", single.double_hits},
                        {"control_single_hit_violations", control.single_hit_violations}};
  const bool campaign_ok = single.false_negatives == 0 && single.cracks == 0 && single.single_hit_violations == 0;
  c.result = fmt::format("campaign: {} false negatives, {} cracks, {} single-hit violations in {} pairs (watertight: "
                         "{} violations){}",
                         single.false_negatives, single.cracks, single.single_hit_violations, single.pairs,
                         control.single_hit_violations, per);
  if (!campaign_ok || !search_ok) {
    c.status = ClaimStatus::refuted;
    if (const FailureRecord* f = first_counterexample(run)) c.counterexample = (rel / f->file).string();
  } else if (!control_fails) {
    // Without a failing control the same checks might not have seen a violation at all.
    c.status = ClaimStatus::measured;
    c.result += "; the negative control did not fail everywhere, so this is not evidence";
  } else {
    c.status = ClaimStatus::holds;
  }
  c.evidence = {"exhaustive_single_hit.txt"};
  if (!run.failures.empty()) c.evidence.push_back((rel / "failures").string());
  c.kernel_depends = false;  // the shipped watertight kernel does not rest on it
  return c;
}

}  // namespace wtcheck
