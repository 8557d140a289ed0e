// The shrinker: turns a failing case into a small one that fails the same way (same
// kernel, same failure kind), judged by the judge (judge_case) alone. Passes, repeated until
// nothing changes: drop triangles; then, for every distinct vertex (all its copies at
// once, so shared edges stay shared) and every ray component, try simpler floats
// (0, +-1, fewer significant bits, smaller exponents) in order of simplicity.
#pragma once

#include <cstdint>

#include "geometry/case.h"
#include "kernels/registry.h"

namespace wtcheck {

struct ShrinkStats {
  std::uint64_t evaluations = 0;
  std::size_t triangles_before = 0, triangles_after = 0;
  int bits_before = 0, bits_after = 0;  // significant bits summed over all coordinates
};

// Requires that `c` fails with `kind` (a failure_kinds.h index) on `kernel`.
Case shrink_case(const Case& c, const KernelInfo& kernel, int kind, ShrinkStats& stats,
                 std::uint64_t max_evaluations = 20000);

// Significant bits of a float's significand (0 for zero).
int significant_bits(float f);
// Significant bits summed over every coordinate of the case (vertex copies included).
int total_significant_bits(const Case& c);

}  // namespace wtcheck
