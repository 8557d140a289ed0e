#include "reports/claims_report.h"

#include <fmt/format.h>

#include "reports/build_json.h"

namespace wtcheck {

using nlohmann::json;

json ledger_to_json(const Ledger& l) {
  json claims = json::array();
  for (const Claim& c : l.claims)
    claims.push_back({{"id", c.id},
                      {"section", c.section},
                      {"claim", c.claim},
                      {"method", c.method},
                      {"status", std::string(to_string(c.status))},
                      {"result", c.result},
                      {"evidence", c.evidence.size() == 1 ? json(c.evidence[0]) : json(c.evidence)},
                      {"counterexample", c.counterexample.empty() ? json(nullptr) : json(c.counterexample)},
                      {"guarantee", c.guarantee ? json{{"claim", c.guarantee->claim},
                                                        {"status", std::string(to_string(c.guarantee->status))},
                                                        {"result", c.guarantee->result},
                                                        {"counterexample", c.guarantee->counterexample.empty()
                                                                               ? json(nullptr)
                                                                               : json(c.guarantee->counterexample)}}
                                                  : json(nullptr)},
                      {"kernel_depends", c.kernel_depends},
                      {"data", c.data.is_null() ? json::object() : c.data}});
  return {{"format", kClaimsFormat},
          {"version", l.build.version},
          {"build", build_to_json(l.build)},
          {"cases_per_generator", l.cases},
          {"seed", l.seed},
          {"claims", claims},
          {"disagreements", l.disagreements}};
}

bool breaks_guarantee(const Claim& claim) {
  if (!claim.kernel_depends) return false;
  return (claim.guarantee ? claim.guarantee->status : claim.status) == ClaimStatus::refuted;
}

std::vector<std::string> broken_guarantees(const Ledger& ledger) {
  std::vector<std::string> out;
  for (const Claim& c : ledger.claims)
    if (breaks_guarantee(c)) out.push_back(c.id);
  return out;
}

std::string ledger_markdown(const Ledger& l) {
  std::string md = "# Claims ledger: Woop, Benthin, Wald 2013\n\n";
  md += fmt::format("Build: {} `{}`; seed {}; {} cases per generator.\n\n", l.build.compiler, l.build.flags, l.seed,
                    l.cases);
  md += "| id | section | status | result |\n|---|---|---|---|\n";
  for (const Claim& c : l.claims)
    md += fmt::format("| `{}` | {} | **{}**{}{} | {} |\n", c.id, c.section, to_string(c.status),
                      c.kernel_depends && !c.guarantee ? " (kernel)" : "",
                      c.guarantee ? fmt::format("; guarantee **{}**{}", to_string(c.guarantee->status),
                                                c.kernel_depends ? " (kernel)" : "")
                                  : "",
                      c.result);
  md += "\n";
  for (const Claim& c : l.claims) {
    md += fmt::format("## `{}` (Section {})\n\n{}\n\n- method: {}\n- status: **{}**: {}\n", c.id, c.section, c.claim,
                      c.method, to_string(c.status), c.result);
    for (const std::string& e : c.evidence) md += fmt::format("- evidence: `{}`\n", e);
    if (!c.counterexample.empty()) md += fmt::format("- counterexample: `{}` (`wtcheck replay` it)\n", c.counterexample);
    if (c.guarantee) {
      md += fmt::format("- the guarantee's form: {}\n  - status: **{}**: {}\n", c.guarantee->claim,
                        to_string(c.guarantee->status), c.guarantee->result);
      if (!c.guarantee->counterexample.empty())
        md += fmt::format("  - counterexample: `{}`\n", c.guarantee->counterexample);
    }
    md += "\n";
  }
  md += "## Where the paper's text and the arithmetic disagree\n\n";
  if (l.disagreements.empty()) md += "None found by the checks above.\n";
  for (const std::string& d : l.disagreements) md += "- " + d + "\n";
  return md;
}

}  // namespace wtcheck
