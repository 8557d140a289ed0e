// The kinds of failure a campaign records for a kernel on a case: the verdicts of
// verdicts.h, then the metamorphic relations of metamorphic.h. The judge (judge.h)
// decides them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "judge/metamorphic.h"
#include "judge/verdicts.h"

namespace wtcheck {

inline constexpr int kFailureKinds = kVerdictCount + kRelationCount;
using FailureMask = unsigned;  // bit per failure kind

std::string failure_kind_name(int kind);
std::optional<int> failure_kind_from_name(std::string_view name);

}  // namespace wtcheck
