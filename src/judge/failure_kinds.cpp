#include "judge/failure_kinds.h"

namespace wtcheck {

std::string failure_kind_name(int kind) {
  if (kind < kVerdictCount) return std::string(to_string(Verdict(kind)));
  return "metamorphic_" + std::string(to_string(Relation(kind - kVerdictCount)));
}

std::optional<int> failure_kind_from_name(std::string_view name) {
  for (int k = 0; k < kFailureKinds; ++k)
    if (failure_kind_name(k) == name) return k;
  return std::nullopt;
}

}  // namespace wtcheck
