#include "campaign/kernel_gate.h"

#include <algorithm>

#include "judge/failure_kinds.h"

namespace wtcheck {

const FailureRecord* KernelGateRun::first_gated_failure() const {
  const std::string gated_kinds[] = {failure_kind_name(int(Verdict::false_negative)), failure_kind_name(int(Verdict::crack))};
  const auto generator_rank = [&](const std::string& g) {
    for (std::size_t i = 0; i < campaign.generators.size(); ++i)
      if (campaign.generators[i].generator == g) return i;
    return campaign.generators.size();
  };
  const FailureRecord* best = nullptr;
  for (const FailureRecord& f : campaign.failures) {
    if (f.verdict != gated_kinds[0] && f.verdict != gated_kinds[1]) continue;
    if (!best || std::make_pair(generator_rank(f.generator), f.index) < std::make_pair(generator_rank(best->generator), best->index))
      best = &f;
  }
  return best;
}

KernelGateRun gate_kernel(const KernelInfo& kernel, const std::vector<const GeneratorInfo*>& generators,
                          std::uint64_t cases, std::uint64_t seed, unsigned threads, const std::filesystem::path& out) {
  CampaignConfig cfg;
  cfg.kernels = {&kernel};
  cfg.generators = generators;
  cfg.cases = cases;
  cfg.seed = seed;
  cfg.threads = threads;
  cfg.gate = {&kernel};
  KernelGateRun run;
  run.campaign = run_campaign(cfg, out);
  for (const ResultRow& row : run.campaign.rows) run.total += row.counts;
  run.gated = gated_failures(run.total, GateRule{});
  return run;
}

std::string kernel_folder_name(std::string_view kernel) {
  std::string name(kernel);
  std::replace(name.begin(), name.end(), ':', '_');
  return name;
}

}  // namespace wtcheck
