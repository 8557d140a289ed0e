#include "reports/report_brief.h"

#include "reports/claims_report.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck {

using nlohmann::json;

namespace {

std::uint64_t u(const json& j, const char* key) { return j.at(key).get<std::uint64_t>(); }
std::string s(const json& j, const char* key) { return j.at(key).get<std::string>(); }

std::string campaign_table(const ReportDoc& d) {
  const std::string note = premise_note(gate_premise_of(d.json));
  std::string md = fmt::format("### Campaign `{}`\n\nseed {}, {} cases per generator, {} generators. FN + cracks "
                               "per million pairs over all generators; worst: the generator with the highest rate. "
                               "Outside the paper's premise (the float computation underflows or overflows): the FN "
                               "and cracks of column (out).{}\n\n",
                               md_cell(d.source), u(d.json, "seed"), group_digits(u(d.json, "cases_per_generator")),
                               campaign_generators(d.json).size(),
                               note.empty() ? "" : " **The gate counts failures " + note + "**; per M and worst count those.");
  md += "| kernel | FN | cracks | (out) | per M | worst | FP | ns/pair |\n|---|--:|--:|--:|--:|---|--:|--:|\n";
  for (const KernelTotals& t : campaign_totals(d.json))
    md += fmt::format("| {}{}{} | {} | {} | {} | {} | {} | {} | {} |\n", t.gated ? "**" : "", md_cell(t.kernel),
                      t.gated ? "** (gated)" : "", group_digits(t.false_negatives), group_digits(t.cracks),
                      group_digits(t.false_negatives_outside_premise + t.cracks_outside_premise),
                      short_number(per_million(t.failures(), t.pairs)),
                      t.worst_generator.empty() ? "-" : md_cell(t.worst_generator),
                      group_digits(t.false_positives), short_number(t.ns_per_pair()));
  return md + "\n";
}

std::string scene_table(const ReportDoc& d) {
  struct Sum {
    std::uint64_t rays = 0, leaks = 0, wrong = 0, false_hits = 0;
    bool judged_closest = false, judged_grazing = false;
  };
  std::vector<std::string> order;
  std::map<std::string, Sum> sums;
  for (const json& r : d.json.at("results")) {
    const std::string k = s(r, "kernel") + "+" + s(r, "traversal");
    if (!sums.count(k)) order.push_back(k);
    Sum& x = sums[k];
    x.rays += u(r, "rays");
    x.leaks += u(r, "leaks");
    if (!r.at("wrong_closest").is_null()) {
      x.wrong += u(r, "wrong_closest");
      x.judged_closest = true;
    }
    if (!r.at("false_hits").is_null()) {
      x.false_hits += u(r, "false_hits");
      x.judged_grazing = true;
    }
  }
  std::string md = fmt::format("### Scene `{}`\n\n{}, {} triangles; counts over all its effects.\n\n", md_cell(d.source),
                               md_cell(s(d.json, "scene")), group_digits(u(d.json, "triangles")));
  md += "| kernel + traversal | rays | leaks | wrong closest | false hits |\n|---|--:|--:|--:|--:|\n";
  for (const std::string& k : order) {
    const Sum& x = sums[k];
    const bool gated = is_gated(d.json, k);
    md += fmt::format("| {}{}{} | {} | {} | {} | {} |\n", gated ? "**" : "", md_cell(k), gated ? "** (gated)" : "",
                      group_digits(x.rays), group_digits(x.leaks), x.judged_closest ? group_digits(x.wrong) : "-",
                      x.judged_grazing ? group_digits(x.false_hits) : "-");
  }
  return md + "\n";
}

std::string paper_table(const ReportDoc& d) {
  const json& cells = d.json.at("cells");
  std::string md = fmt::format("### Table 2 `{}`\n\nLeaks per {} rays per cell (the paper's per 100M in brackets).\n\n| "
                               "kernel + traversal |",
                               md_cell(d.source), group_digits(u(d.json, "rays_per_cell")));
  for (const json& c : cells) md += fmt::format(" {} |", md_cell(s(c, "cell")));
  md += "\n|---|";
  for (std::size_t i = 0; i < cells.size(); ++i) md += "--:|";
  md += "\n";
  std::vector<std::string> configs;
  for (const json& c : cells)
    for (const json& r : c.at("rows")) {
      const std::string k = s(r, "kernel") + "+" + s(r, "traversal");
      if (std::find(configs.begin(), configs.end(), k) == configs.end()) configs.push_back(k);
    }
  for (const std::string& k : configs) {
    md += "| " + md_cell(k) + " |";
    for (const json& c : cells) {
      std::string cell = "-";
      for (const json& r : c.at("rows"))
        if (s(r, "kernel") + "+" + s(r, "traversal") == k)
          cell = group_digits(u(r, "leaks")) +
                 (r.contains("paper") && !s(r, "paper").empty() ? " [" + md_cell(s(r, "paper")) + "]" : "");
      md += " " + cell + " |";
    }
    md += "\n";
  }
  return md + "\n";
}

std::string claims_line(const ReportDoc& d) {
  std::map<std::string, int> by;
  std::vector<std::string> refuted;
  for (const json& c : d.json.at("claims")) {
    ++by[s(c, "status")];
    if (s(c, "status") == "refuted")
      refuted.push_back(fmt::format("`{}`{}", s(c, "id"),
                                    breaks_guarantee(c)                   ? " (breaks the kernel's guarantee)"
                                    : c.at("kernel_depends").get<bool>() ? " (literal form; the guarantee holds)"
                                                                         : ""));
  }
  return fmt::format("### Claims `{}`\n\n{} proved, {} hold, {} refuted, {} measured{}{}.\n\n", md_cell(d.source),
                     by["proved"], by["holds"], by["refuted"], by["measured"], refuted.empty() ? "" : "; refuted: ",
                     fmt::join(refuted, ", "));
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
  for (const ReportDoc& d : in.campaigns) md += campaign_table(d);
  for (const ReportDoc& d : in.scenes) md += scene_table(d);
  for (const ReportDoc& d : in.paper_tables) md += paper_table(d);
  for (const ReportDoc& d : in.claims) md += claims_line(d);
  md += "FN: false negatives, FP: false positives (outside the tolerance band). Full report: " + where + ".\n";
  return md;
}

}  // namespace wtcheck
