// The parts of the claims ledger that are not a computation of their own: the claim of the
// bounded exhaustive search and of the oracle's interval arithmetic, which Gappa script
// speaks to which claim (and what its proof adds), and where the paper's text disagrees
// with what the run measured (each statement added only when the run shows it).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "verify/claims.h"
#include "verify/exhaustive.h"
#include "verify/gappa_runner.h"

namespace wtcheck {

// The claim `exhaustive_low_precision` from a search on `grid` ("reduced" or "full").
Claim exhaustive_claim(const ExhaustiveResult& ex, std::string_view grid);

// The claim `interval_enclosure`: the oracle's interval arithmetic under this build's flags.
Claim interval_claim();

struct GappaAttachment {
  bool error_term_short = false;      // Appendix B's error term can fall short (proved)
  std::vector<std::string> unmapped;  // scripts that speak to no claim
};
// Adds each Gappa run to the claim its script speaks to (evidence, method, result; a
// claim is proved only when its script is proved and no counterexample stands).
GappaAttachment attach_gappa_runs(std::vector<Claim>& claims, const std::vector<GappaRun>& runs);

// The paper's statements the run contradicts, from the claims' results.
std::vector<std::string> paper_disagreements(const std::vector<Claim>& claims, bool error_term_short);

}  // namespace wtcheck
