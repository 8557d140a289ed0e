// The claims ledger files of `wtcheck verify`: claims.json ("wtcheck-claims/1") and
// claims.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/results.h"
#include "verify/claims.h"

namespace wtcheck {

inline constexpr const char* kClaimsFormat = "wtcheck-claims/1";

struct Ledger {
  std::vector<Claim> claims;
  std::uint64_t cases = 0, seed = 0;
  BuildMeta build;
  std::vector<std::string> disagreements;  // where the paper's text and the arithmetic differ
};

nlohmann::json ledger_to_json(const Ledger& l);

// The gate's rule on a ledger: a claim the kernel depends on breaks its guarantee when its
// guarantee form (or, without one, the claim itself) is refuted. A refuted literal form
// alone is a finding, not a failure.
bool breaks_guarantee(const Claim& claim);
std::vector<std::string> broken_guarantees(const Ledger& ledger);
std::string ledger_markdown(const Ledger& l);

}  // namespace wtcheck
