#include "reports/report_brief.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck {

namespace {

std::string campaign_table(const ReportDoc<CampaignResult>& d) {
  const std::string note = premise_note(d.data.gate_premise);
  std::string md = fmt::format("### Campaign `{}`\n\nseed {}, {} cases per generator, {} generators. FN + cracks "
                               "per million pairs over all generators; worst: the generator with the highest rate. "
                               "Outside the paper's premise (the float computation underflows or overflows): the FN "
                               "and cracks of column (out).{}\n\n",
                               md_cell(d.source), d.data.seed, group_digits(d.data.cases_per_generator),
                               campaign_generators(d.data).size(),
                               note.empty() ? "" : " **The gate counts failures " + note + "**; per M and worst count those.");
  md += "| kernel | FN | cracks | (out) | per M | worst | FP | ns/pair |\n|---|--:|--:|--:|--:|---|--:|--:|\n";
  for (const KernelTotals& t : campaign_totals(d.data))
    md += fmt::format("| {}{}{} | {} | {} | {} | {} | {} | {} | {} |\n", t.gated ? "**" : "", md_cell(t.kernel),
                      t.gated ? "** (gated)" : "", group_digits(t.false_negatives), group_digits(t.cracks),
                      group_digits(t.false_negatives_outside_premise + t.cracks_outside_premise),
                      short_number(per_million(t.failures(), t.pairs)),
                      t.worst_generator.empty() ? "-" : md_cell(t.worst_generator),
                      group_digits(t.false_positives), short_number(t.ns_per_pair()));
  return md + "\n";
}

std::string scene_table(const ReportDoc<SceneResult>& d) {
  struct Sum {
    std::uint64_t rays = 0, leaks = 0, wrong = 0, false_hits = 0;
    bool judged_closest = false, judged_grazing = false;
  };
  std::vector<std::string> order;
  std::map<std::string, Sum> sums;
  for (const SceneRow& r : d.data.rows) {
    const std::string k = tracer_name(r);
    if (!sums.count(k)) order.push_back(k);
    Sum& x = sums[k];
    x.rays += r.rays;
    x.leaks += r.leaks;
    if (r.judged_closest) {
      x.wrong += r.wrong_closest;
      x.judged_closest = true;
    }
    // False hits are judged by the grazing and the secondary effects.
    if (r.judged_grazing || r.judged_secondary) {
      x.false_hits += r.false_hits;
      x.judged_grazing = true;
    }
  }
  std::string md = fmt::format("### Scene `{}`\n\n{}, {} triangles; counts over all its effects.\n\n", md_cell(d.source),
                               md_cell(d.data.scene), group_digits(d.data.triangles));
  md += "| kernel + traversal | rays | leaks | wrong closest | false hits |\n|---|--:|--:|--:|--:|\n";
  for (const std::string& k : order) {
    const Sum& x = sums[k];
    const bool gated = is_gated(d.data, k);
    md += fmt::format("| {}{}{} | {} | {} | {} | {} |\n", gated ? "**" : "", md_cell(k), gated ? "** (gated)" : "",
                      group_digits(x.rays), group_digits(x.leaks), x.judged_closest ? group_digits(x.wrong) : "-",
                      x.judged_grazing ? group_digits(x.false_hits) : "-");
  }
  return md + "\n";
}

std::string paper_table(const ReportDoc<PaperTable>& d) {
  const std::vector<PaperTableCell>& cells = d.data.cells;
  std::string md = fmt::format("### Table 2 `{}`\n\nLeaks per {} rays per cell (the paper's per 100M in brackets).\n\n| "
                               "kernel + traversal |",
                               md_cell(d.source), group_digits(d.data.rays_per_cell));
  for (const PaperTableCell& c : cells) md += fmt::format(" {} |", md_cell(c.cell));
  md += "\n|---|";
  for (std::size_t i = 0; i < cells.size(); ++i) md += "--:|";
  md += "\n";
  for (const std::string& k : paper_table_configs(d.data)) {
    md += "| " + md_cell(k) + " |";
    for (const PaperTableCell& c : cells) {
      const PaperTableRow* r = find_config(c, k);
      md += ' ';
      md += r ? group_digits(r->leaks) + (r->paper.empty() ? "" : " [" + md_cell(r->paper) + "]") : "-";
      md += " |";
    }
    md += "\n";
  }
  return md + "\n";
}

std::string claims_line(const ReportDoc<Ledger>& d) {
  std::map<ClaimStatus, int> by;
  std::vector<std::string> refuted;
  for (const Claim& c : d.data.claims) {
    ++by[c.status];
    if (c.status == ClaimStatus::refuted)
      refuted.push_back(fmt::format("`{}`{}", c.id,
                                    breaks_guarantee(c) ? " (breaks the kernel's guarantee)"
                                    : c.kernel_depends  ? " (literal form; the guarantee holds)"
                                                        : ""));
  }
  return fmt::format("### Claims `{}`\n\n{} proved, {} hold, {} refuted, {} measured{}{}.\n\n", md_cell(d.source),
                     by[ClaimStatus::proved], by[ClaimStatus::holds], by[ClaimStatus::refuted], by[ClaimStatus::measured],
                     refuted.empty() ? "" : "; refuted: ", fmt::join(refuted, ", "));
}

}  // namespace

std::string report_brief_markdown(const ReportInputs& in, const std::string& where) {
  const Verdict v = overall_verdict(in);
  std::string md = !v.gated ? "## wtcheck: no gate\n\n"
                   : v.passed() ? "## wtcheck: gate PASSED\n\nNo gated kernel has false negatives, cracks or leaks; no "
                                  "claim the watertight kernel depends on is refuted.\n\n"
                                : "## wtcheck: gate FAILED\n\n";
  for (const std::string& f : v.failures) md += "- " + f + "\n";
  if (!v.failures.empty()) md += "\n";
  for (const auto& d : in.campaigns) md += campaign_table(d);
  for (const auto& d : in.scenes) md += scene_table(d);
  for (const auto& d : in.paper_tables) md += paper_table(d);
  for (const auto& d : in.claims) md += claims_line(d);
  md += "FN: false negatives, FP: false positives (outside the tolerance band). Full report: " + where + ".\n";
  return md;
}

}  // namespace wtcheck
