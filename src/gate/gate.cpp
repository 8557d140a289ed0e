// run_gate: the installed library's entry point (include/wtcheck/cxx/gate.h).
#include "wtcheck/cxx/gate.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "campaign/kernel_gate.h"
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
  const std::filesystem::path out = std::filesystem::path(options.out_dir) / kernel_folder_name(info->name) / generator;
  std::filesystem::remove_all(out);
  const unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const KernelGateRun run = gate_kernel(*info, {gen}, cases, options.seed, threads, out);
  r.ran = true;
  r.cases = run.total.cases;
  r.pairs = run.total.pairs;
  r.false_negatives = run.gated.false_negatives;
  r.cracks = run.gated.cracks;
  r.false_positives = run.total.false_positives;
  r.double_hits = run.total.double_hits;
  if (!run.campaign.failures.empty()) r.failures_dir = out.string();
  r.message = fmt::format("{} cases, {} pairs (seed {}): {} false negatives, {} cracks, {} false positives, {} double hits",
                          r.cases, r.pairs, options.seed, r.false_negatives, r.cracks, r.false_positives, r.double_hits);
  if (!r.failures_dir.empty()) r.message += "; failing cases in " + r.failures_dir;
  return r;
}

}  // namespace wtcheck
