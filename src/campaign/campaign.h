// The campaign engine: generates cases, asks the oracle once per pair, runs
// every kernel, judges, and collects counts, timings and failure examples.
#pragma once

#include <atomic>
#include <exception>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "campaign/results.h"
#include "generators/generator.h"
#include "kernels/registry.h"

namespace wtcheck {

// Cases per unit of work; a chunk never spans two generators.
inline constexpr std::uint64_t kChunkSize = 128;

struct CampaignConfig {
  std::vector<const KernelInfo*> kernels;
  std::vector<const GeneratorInfo*> generators;
  std::uint64_t cases = 0;  // per generator
  // Run only the shard_index-th of shard_count disjoint, contiguous slices of every
  // generator's case indices [0, cases) (`--shard I/N`); see shard_range.
  std::uint64_t shard_index = 0, shard_count = 1;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  unsigned max_failures = 5;  // saved examples per kernel and verdict
  std::vector<const KernelInfo*> gate;
  GatePremise gate_premise = GatePremise::all;  // which failures the gate counts
  bool gate_double_hits = false;                // single-hit violations fail the gate too
  bool shrink = true;                       // shrink the first failure of each kernel and kind
  std::uint64_t shrink_evaluations = 4000;  // budget per shrink
  // Called from worker threads with (cases done, cases total) after each chunk; may be empty.
  std::function<void(std::uint64_t, std::uint64_t)> progress;
  // Interruption: when *stop becomes true the workers finish the chunk they hold and take
  // no other, so the chunks done are always a prefix of the chunk order (generator-major,
  // kChunkSize cases each). `first_chunk` skips a prefix already done (`--resume`).
  const std::atomic<bool>* stop = nullptr;
  std::uint64_t first_chunk = 0;
};

// Runs the campaign. Failure examples are chosen deterministically (the lowest
// generator and case indices), so the result does not depend on `threads`;
// they are saved when `out_dir` is non-empty. A kernel that fails (a cmd:NAME peer that
// dies) stops every worker: without `error` its error is rethrown; with it, the error is
// stored there and the result is the partial one of the chunks before the failing one.
CampaignResult run_campaign(const CampaignConfig& cfg, const std::filesystem::path& out_dir,
                            std::exception_ptr* error = nullptr);

// The case indices [begin, end) of shard `index` of `count` over [0, cases).
struct CaseRange {
  std::uint64_t begin = 0, end = 0;
};
CaseRange shard_range(std::uint64_t cases, std::uint64_t index, std::uint64_t count);

}  // namespace wtcheck
