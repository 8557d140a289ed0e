// Gating a kernel from a user's own test suite: `find_package(wtcheck)`, link
// `wtcheck::wtcheck`, and run the harness's campaign on a kernel written to the plugin
// ABI (include/wtcheck/plugin.h). See include/wtcheck/cxx/gtest.h for GoogleTest macros.
#pragma once

#include <cstdint>
#include <string>

#include "wtcheck/plugin.h"

namespace wtcheck {

struct GateOptions {
  std::uint64_t seed = 1;
  unsigned threads = 0;                 // 0: all cores
  std::string out_dir = "wtcheck-gate";  // failing cases are saved under out_dir/<kernel>/<generator>/
};

struct GateResult {
  bool ran = false;        // false: bad arguments (see `message`)
  std::uint64_t cases = 0, pairs = 0;
  std::uint64_t false_negatives = 0, cracks = 0, false_positives = 0, double_hits = 0;
  std::string failures_dir;  // where the failing cases were saved ("" when none)
  std::string message;       // one line with the counts, or what was wrong
  bool passed() const { return ran && false_negatives == 0 && cracks == 0; }
};

// Runs `cases` cases of generator `generator` (names as in `wtcheck generators`) through
// `kernel` and the exact oracle. The kernel is registered as plugin:NAME on first use.
GateResult run_gate(const wtcheck_kernel* kernel, const std::string& generator, std::uint64_t cases,
                    const GateOptions& options = {});

// The generator names, comma-separated.
std::string gate_generator_names();

}  // namespace wtcheck
