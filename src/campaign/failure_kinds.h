// The kinds of failure a campaign records and the one function that decides them for
// a kernel on a case: the verdicts of verdicts.h, then the metamorphic relations. The
// campaign, `replay`, the shrinker and the tests all decide through `find_failures`.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/metamorphic.h"
#include "campaign/verdicts.h"

namespace wtcheck {

inline constexpr int kFailureKinds = kVerdictCount + kRelationCount;
using FailureMask = unsigned;  // bit per failure kind

std::string failure_kind_name(int kind);
std::optional<int> failure_kind_from_name(std::string_view name);

struct KernelOutcome {
  CaseOutcome verdicts;
  MetamorphicResult metamorphic;
  FailureMask failures = 0;
};

// Judges the kernel's `hits` on a case whose oracle context is `ctx`.
KernelOutcome find_failures(const KernelInfo& kernel, const Case& c, const CaseContext& ctx,
                            std::span<const std::optional<KernelHit>> hits, MetamorphicChecker& checker);

// Everything from the case alone: oracle, kernel, judgement.
FailureMask find_failures(const KernelInfo& kernel, const Case& c);

}  // namespace wtcheck
