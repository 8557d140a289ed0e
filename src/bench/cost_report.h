// cost.md: what each guarantee costs, from one `wtcheck bench` run. Per-pair times are
// divided by moller_trumbore's on the same generator and rays/s by embree_robust's on the
// same sphere, both measured side by side in the same run (medians of repetitions), and
// put beside the failures the campaign found on the very same cases.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/results.h"

namespace wtcheck::bench {

// One benchmark's result as cost.md uses it: the median over repetitions (the only run
// when there was one repetition).
struct Measurement {
  double items_per_second = 0.0;  // pairs or rays per second of CPU time
  double cv = -1.0;               // coefficient of variation of the CPU time, -1 if unknown
  double fastest_seconds_per_item = 0.0;  // the fastest repetition's ("min"), 0 if unknown
  std::map<std::string, double> counters;
  double seconds_per_item() const { return items_per_second > 0 ? 1.0 / items_per_second : 0.0; }
};

// By `run_name`, from Google Benchmark's JSON output.
std::map<std::string, Measurement> measurements(const nlohmann::json& bench);

struct CostInputs {
  const nlohmann::json* bench = nullptr;  // bench.json
  const CampaignResult* campaign = nullptr;  // the campaign on the benchmark's cases
  std::vector<std::string> kernels;     // measured, in order, the reference kernel included
  std::vector<std::string> generators;  // in order
  std::vector<std::string> spheres;     // in order
  std::vector<std::string> tracers;     // "<kernel>+<traversal>", in order
  std::uint64_t cases = 0, seed = 0, rays = 0;
  double min_time = 0.0;
  int repetitions = 0;
  unsigned hardware_threads = 0;
  BuildMeta build;
  bool oracle_lanes = false;  // oracle::oracle_lanes_available() in the measuring process
  std::vector<std::string> notes;  // extra lines for the method paragraph
};

std::string cost_markdown(const CostInputs& in);

}  // namespace wtcheck::bench
