#include "verify/ledger_notes.h"

#include <fmt/format.h>

#include "oracle/oracle.h"

namespace wtcheck {
namespace {

Claim* find(std::vector<Claim>& claims, const std::string& id) {
  for (Claim& c : claims)
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace

Claim exhaustive_claim(const ExhaustiveResult& ex, std::string_view grid) {
  Claim c;
  c.id = "exhaustive_low_precision";
  c.section = "3.1-3.2";
  c.claim = "The watertight test's structural argument holds at any precision: with P-bit floats and a fallback of "
            "2P + 1 bits, shared edges and closed fans have no crack, and claims 1-3 hold.";
  std::string per;
  for (const PrecisionResult& p : ex.precisions) {
    per += fmt::format("{}P = {}: {} patches, {} rays, {} cracks, claim 1/2/3 violations {}/{}/{}", per.empty() ? "" : "; ",
                       p.precision, p.configurations, p.rays, p.cracks, p.claim1_violations,
                       p.claim2_violations + p.claim2_final_sign_violations, p.claim3_violations);
    c.data[fmt::format("P{}", p.precision)] = {{"configurations", p.configurations}, {"rays", p.rays},
                                                 {"cracks", p.cracks}, {"claim1_violations", p.claim1_violations},
                                                 {"claim2_violations", p.claim2_violations},
                                                 {"claim3_violations", p.claim3_violations}};
  }
  c.method = "bounded exhaustive search (" + std::string(grid) + " grid): " + ex.grid_description +
             "; exact judgement in integer arithmetic, cross-checked with GMP rationals";
  c.status = ex.ok() ? ClaimStatus::holds : ClaimStatus::refuted;
  c.result = per;
  c.evidence = {"exhaustive.txt"};
  c.kernel_depends = true;
  return c;
}

Claim interval_claim() {
  const oracle::IntervalSelfCheck iv = oracle::interval_self_check();
  Claim c;
  c.id = "interval_enclosure";
  c.section = "(oracle)";
  c.claim = "The oracle's interval arithmetic (CGAL Interval_nt under upward rounding) encloses the true value "
            "under this build's flags.";
  c.method = fmt::format("exact check of {} known values against rationals", iv.checked);
  c.status = iv.contained == iv.checked ? ClaimStatus::holds : ClaimStatus::refuted;
  c.result = fmt::format("{} of {} enclosures contain the true value{}", iv.contained, iv.checked,
                         iv.detail.empty() ? "" : ": " + iv.detail);
  c.kernel_depends = false;
  return c;
}

GappaAttachment attach_gappa_runs(std::vector<Claim>& claims, const std::vector<GappaRun>& runs) {
  // Which claim each script speaks to, and what its proof adds.
  struct Role {
    const char* script;
    const char* claim;
    const char* adds;  // appended to the claim's result when proved
    bool proves_claim;
  };
  const Role roles[] = {
      {"shear_bound.g", "shear_bound", "Gappa proves the 5 eps bound without underflow", true},
      {"shear_bound_sharp.g", "shear_bound", "Gappa also proves the sharper 3.5625 eps", false},
      {"shear_bound_subnormal.g", "shear_bound_underflow",
       "Gappa proves the bound with an added absolute 2^-150, subnormals included", false},
      {"counterexamples.g", "shear_bound_underflow",
       "Gappa computes exact counterexamples to the bound without its 2^-150 term and to Appendix B's error term as "
       "written", false},
      {"appendix_b_rounding.g", "rounding_workaround",
       "Gappa proves Up/Dn (and up/dn) move every float a with 2^-127 < |a| <= 2^127 by a relative 2^-24 to 2^-22", false},
      {"appendix_b_round_to_nearest.g", "rounding_workaround",
       "Gappa proves Dn(round(y)) <= y <= Up(round(y)) for every real y in [2^-126, 2^127]", false},
      {"det3_filter.g", "exact_sign_filter",
       "Gappa proves |value - det| <= 28u of the computed magnitude (u = 2^-53) where no product underflows, inside "
       "the filter's 2^-48 = 32u", true},
      {"appendix_b_error_term.g", "conservative_traversal",
       "Gappa: Appendix B's per-ray error term as written (distances rounded down by Dn) can fall short of "
       "5 eps (|Kxmin - Px| + max |Kz - Pz|); it proves 5 eps (1 - 2^-21) (...), which still covers the sharp "
       "3.5625 eps shear error", false},
  };
  GappaAttachment out;
  for (const GappaRun& g : runs) {
    const Role* role = nullptr;
    for (const Role& r : roles)
      if (g.script == r.script) role = &r;
    Claim* c = role ? find(claims, role->claim) : nullptr;
    if (!c) {
      out.unmapped.push_back(g.script);
      continue;
    }
    c->evidence.push_back("gappa/" + g.script);
    c->evidence.push_back(g.log);
    c->method += fmt::format("; Gappa script {} ({})", g.script, !g.ran ? "gappa not run" : g.proved ? "proved" : "NOT proved");
    if (g.proved) {
      c->result += std::string("; ") + role->adds;
      if (role->proves_claim && c->status == ClaimStatus::holds) c->status = ClaimStatus::proved;
      if (g.script == "appendix_b_error_term.g") out.error_term_short = true;
    }
  }
  return out;
}

std::vector<std::string> paper_disagreements(const std::vector<Claim>& claims, bool error_term_short) {
  std::vector<std::string> out;
  if (error_term_short)
    out.push_back("Appendix B computes the per-ray error term from distances rounded down "
                                   "(Dn(|org - box.lower|)), so it can fall short of Section 3.3's "
                                   "5 eps (|Kxmin - Px| + max |Kz - Pz|) (by 9 * 2^-47 in Gappa's counterexample); "
                                   "the true shear error is at most 3.5625 eps (...), which the computed term covers.");
  for (const Claim& c : claims) {
    if (c.id == "shear_range" && c.status == ClaimStatus::refuted)
      out.push_back("Section 3.3 states |Sx|, |Sy| in [1/2, 1]; they lie in [0, 1] (" + c.result + ").");
    if (c.id == "shear_bound_underflow" && c.status == ClaimStatus::refuted)
      out.push_back("Section 3.3's bound 5 eps (|x - Px| + |z - Pz|) uses a relative-error model that "
                                     "fails when an intermediate is subnormal (" + c.result + ").");
    if (c.id == "rounding_workaround" && c.status == ClaimStatus::refuted)
      out.push_back("Appendix B's multiply-by-(1 +/- 2^-23) rounding does not move subnormal numbers or "
                                     "zero (" + c.result + ").");
    if (c.id == "det_zero_parallel" && c.status == ClaimStatus::refuted)
      out.push_back("Section 3.1: det = U + V + W can be 0 in float for a ray that is not parallel (" +
                                     c.result + ").");
    if (c.id == "fallback_cast" && c.status == ClaimStatus::refuted)
      out.push_back("Appendix A casts the fallback's exact double back to float: a nonzero value below "
                                     "2^-150 becomes 0 and counts as inside, so the fallback is exact in double but not "
                                     "as used (" + c.result + ").");
    if (c.id == "anticommutativity" && c.data.value("shared_zero_edges", std::uint64_t(0)) > 0)
      out.push_back("Section 3.1's anti-commutativity holds as numbers, not bit for bit: an exactly "
                                     "zero edge is +0 from both triangles.");
  }
  return out;
}

}  // namespace wtcheck
