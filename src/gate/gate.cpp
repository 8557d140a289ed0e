// run_gate: the installed library's entry point (include/wtcheck/gate.h).
#include "wtcheck/gate.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "campaign/campaign.h"
#include "generators/generator.h"
#include "kernels/registry.h"

namespace wtcheck {

std::string gate_generator_names() { return generator_names(); }

GateResult run_gate(const wtcheck_kernel* kernel, const std::string& generator, std::uint64_t cases,
                    const GateOptions& options) {
  // Registration and campaigns are serialised: the registry is not thread-safe.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  GateResult r;
  const GeneratorInfo* gen = find_generator(generator);
  if (!kernel) {
    r.message = "the kernel is null";
    return r;
  }
  if (!gen) {
    r.message = "unknown generator '" + generator + "'; valid: " + generator_names();
    return r;
  }
  if (cases == 0) {
    r.message = "cases must be at least 1";
    return r;
  }
  const KernelInfo* info = nullptr;
  try {
    info = &find_or_register_plugin_kernel(*kernel, "(linked into the test)");
  } catch (const std::invalid_argument& e) {
    r.message = std::string("the kernel is not usable: ") + e.what();
    return r;
  }
  CampaignConfig cfg;
  cfg.kernels = {info};
  cfg.generators = {gen};
  cfg.cases = cases;
  cfg.seed = options.seed;
  cfg.threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  cfg.gate = {info};
  std::string name(info->name);
  std::replace(name.begin(), name.end(), ':', '_');
  const std::filesystem::path out = std::filesystem::path(options.out_dir) / name / generator;
  std::filesystem::remove_all(out);
  const CampaignResult res = run_campaign(cfg, out);
  r.ran = true;
  for (const ResultRow& row : res.rows) {
    r.cases += row.counts.cases;
    r.pairs += row.counts.pairs;
    const GatedFailures g = gated_failures(row.counts, GatePremise::all);
    r.false_negatives += g.false_negatives;
    r.cracks += g.cracks;
    r.false_positives += row.counts.false_positives;
    r.double_hits += row.counts.double_hits;
  }
  if (!res.failures.empty()) r.failures_dir = out.string();
  r.message = fmt::format("{} cases, {} pairs (seed {}): {} false negatives, {} cracks, {} false positives, {} double hits",
                          r.cases, r.pairs, cfg.seed, r.false_negatives, r.cracks, r.false_positives, r.double_hits);
  if (!r.failures_dir.empty()) r.message += "; failing cases in " + r.failures_dir;
  return r;
}

}  // namespace wtcheck
