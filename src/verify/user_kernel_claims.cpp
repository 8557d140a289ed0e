#include "verify/user_kernel_claims.h"

#include <fmt/format.h>

#include "campaign/campaign.h"

namespace wtcheck {

Claim check_user_kernel(const KernelInfo& kernel, std::uint64_t cases, std::uint64_t seed, unsigned threads,
                        const std::filesystem::path& stage) {
  CampaignConfig cfg;
  cfg.kernels = {&kernel};
  for (const GeneratorInfo& g : all_generators()) cfg.generators.push_back(&g);
  cfg.cases = cases;
  cfg.seed = seed;
  cfg.threads = threads;
  cfg.gate = {&kernel};
  std::string folder(kernel.name);
  for (char& ch : folder)
    if (ch == ':') ch = '_';
  const std::filesystem::path rel = std::filesystem::path("user_kernels") / folder;
  const CampaignResult res = run_campaign(cfg, stage / rel);

  Claim c;
  c.id = "user_kernel_watertight:" + std::string(kernel.name);
  c.section = "3.1";
  c.claim = "A user's kernel (" + std::string(kernel.source) +
            ") is watertight: no ray through a shared edge or vertex of a closed patch passes between its triangles, "
            "and no exactly hit triangle is missed.";
  c.method = fmt::format("campaign on every generator, {} cases each (seed {}), judged by the exact oracle", cases, seed);
  std::uint64_t fn = 0, cracks = 0, pairs = 0;
  for (const ResultRow& row : res.rows) {
    const GatedFailures g = gated_failures(row.counts, GatePremise::all);
    fn += g.false_negatives;
    cracks += g.cracks;
    pairs += row.counts.pairs;
    c.data[row.generator] = {{"pairs", row.counts.pairs},
                             {"false_negatives", row.counts.false_negatives},
                             {"cracks", row.counts.cracks}};
  }
  c.status = fn == 0 && cracks == 0 ? ClaimStatus::holds : ClaimStatus::refuted;
  c.result = fmt::format("{} false negatives and {} cracks in {} pairs", fn, cracks, pairs);
  if (!res.failures.empty()) c.counterexample = (rel / res.failures.front().file).string();
  c.kernel_depends = false;  // the shipped kernel does not rest on a user's
  return c;
}

}  // namespace wtcheck
