// The gate rule: what makes a gated kernel fail. Defined here once; every writer,
// reader and command that gates (campaign, merge, gate, reports, JUnit, HTML, the
// verifier's user-kernel claim, the library's run_gate) calls it.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "judge/counts.h"

namespace wtcheck {

// Which failures the gate counts: all of them (the default), or only those inside the
// paper's premise (`--premise paper`, for users who accept the paper's domain).
enum class GatePremise { all, paper };

// What a gated kernel fails on: false negatives and cracks (of them only those inside the
// premise with GatePremise::paper) and, with `double_hits` (`--gate-double-hits`),
// single-hit violations too.
struct GateRule {
  GatePremise premise = GatePremise::all;
  bool double_hits = false;
};

// A gated kernel fails on any of these.
struct GatedFailures {
  std::uint64_t false_negatives = 0, cracks = 0, single_hit_violations = 0;
  std::uint64_t total() const { return false_negatives + cracks + single_hit_violations; }
};
inline GatedFailures gated_failures(const Counts& c, const GateRule& rule) {
  GatedFailures g{c.false_negatives, c.cracks, rule.double_hits ? c.single_hit_violations : 0};
  if (rule.premise == GatePremise::paper) {
    g.false_negatives -= c.false_negatives_outside_premise;
    g.cracks -= c.cracks_outside_premise;
  }
  return g;
}
inline const char* to_string(GatePremise p) { return p == GatePremise::all ? "all" : "paper"; }
inline std::optional<GatePremise> gate_premise_from(std::string_view text) {
  if (text == "all") return GatePremise::all;
  if (text == "paper") return GatePremise::paper;
  return std::nullopt;
}

}  // namespace wtcheck
