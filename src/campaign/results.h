// What a campaign computed: plain data, the only input of the report writers.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/build_meta.h"
#include "judge/counts.h"
#include "judge/gate_rule.h"

namespace wtcheck {

struct ResultRow {
  std::string kernel;
  std::string generator;
  Counts counts;
  double kernel_seconds = 0.0;  // time spent in the kernel itself, summed over threads
  double ns_per_pair() const { return counts.pairs ? 1e9 * kernel_seconds / double(counts.pairs) : 0.0; }
};

// What the oracle said about one generator's pairs.
struct GeneratorSummary {
  std::string generator;
  std::uint64_t cases = 0;
  std::uint64_t pairs = 0;
  std::array<std::uint64_t, 7> categories{};  // indexed by oracle::Category
  std::uint64_t in_band = 0;
  std::uint64_t outside_premise = 0;  // pairs outside the paper's premise
  bool operator==(const GeneratorSummary&) const = default;
};

// Where one generator's campaign time went (sums over threads; not deterministic).
struct GeneratorTiming {
  double generation_seconds = 0.0;
  double oracle_seconds = 0.0;
  double total_seconds = 0.0;  // generation, oracle, kernels and judging
  double generation_fraction() const { return total_seconds > 0 ? generation_seconds / total_seconds : 0.0; }
};

struct FailureRecord {
  std::string kernel;
  std::string verdict;  // false_negative, false_positive, crack, double_hit, nonfinite_result
  std::string generator;
  std::uint64_t index = 0;
  std::string file;         // path relative to the output folder
  std::string shrunk_file;  // the first failure of each kernel and kind, shrunk (relative path)
};

struct KernelMeta {
  std::string name;
  bool culls_backfaces = false;
  std::string flags;   // compiler flags of a flag variant or plugin; "" = this build's
  std::string source;  // a plugin's shared object
};

// Which slice of the case indices a campaign ran (`--shard I/N`; 0/1 is all of them).
struct ShardMeta {
  std::uint64_t index = 0, count = 1;
  std::uint64_t case_begin = 0, case_end = 0;  // per generator, [begin, end)
};

// Which chunks of the (shard's) case space a campaign computed: [begin, end) of `total`,
// `size` cases each, generator-major. A run stopped by a signal has end < total.
struct ChunkProgress {
  std::uint64_t size = 0, begin = 0, end = 0, total = 0;
  bool partial() const { return begin != 0 || end != total; }
};

// The bounds `campaign` holds its flags to (--cases, --max-failures, --shard); a report
// read back by `merge` or `--resume` is held to the same. Memory does not grow with the
// case count (cases run in chunks of 128), only time does.
inline constexpr std::uint64_t kMaxCasesPerGenerator = 1'000'000'000'000ull;
inline constexpr std::uint64_t kMaxSavedFailures = 100'000;
inline constexpr std::uint64_t kMaxShards = 1'000'000;

struct CampaignResult {
  std::uint64_t seed = 0;
  ShardMeta shard;
  ChunkProgress progress;
  unsigned max_failures = 0;  // saved examples per kernel and verdict
  unsigned threads = 1;
  std::uint64_t cases_per_generator = 0;
  double wall_seconds = 0.0;
  double oracle_seconds = 0.0;
  std::uint64_t oracle_pairs = 0;
  std::uint64_t oracle_exact_path = 0;
  std::uint64_t oracle_exact_t = 0;
  std::vector<KernelMeta> kernels;
  std::vector<ResultRow> rows;
  std::vector<GeneratorSummary> generators;
  std::vector<GeneratorTiming> generator_timing;  // aligned with `generators`
  std::vector<FailureRecord> failures;
  std::vector<std::string> gate_kernels;
  GatePremise gate_premise = GatePremise::all;
  bool gate_double_hits = false;  // single-hit violations fail the gate too
  std::vector<std::string> gate_failed;  // gated kernels with gated_failures(...).total() > 0
  BuildMeta build;

  double oracle_ns_per_pair() const {
    return oracle_pairs ? 1e9 * oracle_seconds / double(oracle_pairs) : 0.0;
  }
  bool gate_passed() const { return gate_failed.empty(); }
  GateRule gate_rule() const { return {gate_premise, gate_double_hits}; }
};

// The gated kernels of `r` whose rows, summed over its generators, fail the gate rule.
inline std::vector<std::string> failed_gates(const CampaignResult& r) {
  std::vector<std::string> out;
  for (const std::string& k : r.gate_kernels) {
    std::uint64_t bad = 0;
    for (const ResultRow& row : r.rows)
      if (row.kernel == k) bad += gated_failures(row.counts, r.gate_rule()).total();
    if (bad > 0) out.push_back(k);
  }
  return out;
}

}  // namespace wtcheck
