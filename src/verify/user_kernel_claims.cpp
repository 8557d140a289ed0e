#include "verify/user_kernel_claims.h"

#include <fmt/format.h>

#include "campaign/kernel_gate.h"

namespace wtcheck {

Claim check_user_kernel(const KernelInfo& kernel, std::uint64_t cases, std::uint64_t seed, unsigned threads,
                        const std::filesystem::path& stage) {
  std::vector<const GeneratorInfo*> generators;
  for (const GeneratorInfo& g : all_generators()) generators.push_back(&g);
  const std::filesystem::path rel = std::filesystem::path("user_kernels") / kernel_folder_name(kernel.name);
  const KernelGateRun run = gate_kernel(kernel, generators, cases, seed, threads, stage / rel);

  Claim c;
  c.id = "user_kernel_watertight:" + std::string(kernel.name);
  c.section = "3.1";
  c.claim = "A user's kernel (" + std::string(kernel.source) +
            ") is watertight: no ray through a shared edge or vertex of a closed patch passes between its triangles, "
            "and no exactly hit triangle is missed.";
  c.method = fmt::format("campaign on every generator, {} cases each (seed {}), judged by the exact oracle", cases, seed);
  for (const ResultRow& row : run.campaign.rows)
    c.data[row.generator] = {{"pairs", row.counts.pairs},
                             {"false_negatives", row.counts.false_negatives},
                             {"cracks", row.counts.cracks}};
  c.status = run.gated.total() == 0 ? ClaimStatus::holds : ClaimStatus::refuted;
  c.result = fmt::format("{} false negatives and {} cracks in {} pairs", run.gated.false_negatives, run.gated.cracks,
                         run.total.pairs);
  // The counterexample is a failure the gate counts, and only when the claim is refuted.
  if (const FailureRecord* f = run.first_gated_failure()) c.counterexample = (rel / f->file).string();
  c.kernel_depends = false;  // the shipped kernel does not rest on a user's
  return c;
}

}  // namespace wtcheck
