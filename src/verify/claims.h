// The claims ledger of `wtcheck verify`: one entry per claim of the paper, with how it
// was checked, what came out, and the files that show it (docs/claims.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace wtcheck {

enum class ClaimStatus { proved, holds, refuted, measured };
inline std::string_view to_string(ClaimStatus s) {
  switch (s) {
    case ClaimStatus::proved: return "proved";
    case ClaimStatus::holds: return "holds";
    case ClaimStatus::refuted: return "refuted";
    case ClaimStatus::measured: return "measured";
  }
  return "measured";
}
// The inverse of to_string; nullopt for any other text.
inline std::optional<ClaimStatus> claim_status_from(std::string_view s) {
  for (ClaimStatus c : {ClaimStatus::proved, ClaimStatus::holds, ClaimStatus::refuted, ClaimStatus::measured})
    if (to_string(c) == s) return c;
  return std::nullopt;
}

struct Claim {
  std::string id;       // stable key, e.g. "sign_conservative"
  std::string section;  // the paper's section
  std::string claim;    // in our own words
  std::string method;   // exact check on N cases, Gappa proof, bounded exhaustive search, ...
  ClaimStatus status = ClaimStatus::measured;
  std::string result;   // one line: counts, slack, measured value
  std::vector<std::string> evidence;  // files under the output folder
  std::string counterexample;         // a replayable case file, when refuted
  // The statement the kernel's guarantee needs, where the paper's literal claim is
  // stronger than that: the literal form above is then a finding (reported, refuted or
  // not), and only this form can break the guarantee. Absent: the literal claim is itself
  // what the guarantee needs. docs/claims.md says which claim has which form and why.
  struct Guarantee {
    std::string claim;
    ClaimStatus status = ClaimStatus::holds;
    std::string result;
    std::string counterexample;  // a replayable case file, when refuted
  };
  std::optional<Guarantee> guarantee;
  // The shipped `watertight` kernel's correctness rests on this claim: its guarantee form
  // refuted makes `wtcheck verify` exit 1 (breaks_guarantee in reports/claims_report.h).
  bool kernel_depends = false;
  nlohmann::json data;  // the numbers behind `result`
};

}  // namespace wtcheck
