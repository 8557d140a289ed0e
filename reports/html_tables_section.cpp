// report.html, the tables: Table 2 (paper-table.json and scene reports), the claims
// ledger, the build of every input.
#include <algorithm>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck::html {

namespace {

std::string leak_cell(std::uint64_t leaks, const std::string& extra) {
  return fmt::format("<td class=\"{}\">{}{}</td>", leaks ? "nonzero" : "zero", group_digits(leaks), extra);
}

std::string paper_table(const ReportDoc<PaperTable>& d) {
  const PaperTable& t = d.data;
  std::string h = fmt::format(
      "<h3>Table 2 from {}</h3><p>Leaks (rays from the centre that hit nothing) per {} rays per cell, seed {}; in brackets the "
      "paper's count per 100M rays where the file records it.</p><table class=\"num\"><thead><tr>"
      "<th>kernel + traversal</th>",
      code(d.source), group_digits(t.rays_per_cell), t.seed);
  for (const PaperTableCell& c : t.cells)
    h += fmt::format("<th>{}<br><span class=\"sub\">{} triangles, shift {}</span></th>", xml_escape(c.cell),
                     group_digits(c.triangles), short_number(c.shift));
  h += "</tr></thead><tbody>";
  // Rows in order of first appearance, matched across cells by kernel and traversal.
  for (const std::string& k : paper_table_configs(t)) {
    h += "<tr><td>" + code(k) + "</td>";
    for (const PaperTableCell& c : t.cells) {
      const PaperTableRow* row = find_config(c, k);
      if (!row) {
        h += "<td>-</td>";
        continue;
      }
      const std::string paper = row->paper.empty() ? "" : " <span class=\"paper\">[" + xml_escape(row->paper) + "]</span>";
      const std::string rays =
          row->rays != t.rays_per_cell ? " <span class=\"sub\">of " + group_digits(row->rays) + "</span>" : "";
      h += leak_cell(row->leaks, rays + paper);
    }
    h += "</tr>";
  }
  return h + "</tbody></table>";
}

// All scene reports in one table: a row per kernel+traversal, a column per scene and effect.
std::string scenes_table(const std::vector<ReportDoc<SceneResult>>& scenes) {
  struct Column {
    const ReportDoc<SceneResult>* doc;
    std::string effect;
  };
  std::vector<Column> columns;
  std::vector<std::string> configs;
  for (const auto& d : scenes)
    for (const SceneRow& r : d.data.rows) {
      if (r.judged_secondary) continue;  // secondary rows: their own section
      bool have = false;
      for (const Column& c : columns) have = have || (c.doc == &d && c.effect == r.effect);
      if (!have) columns.push_back({&d, r.effect});
      const std::string k = tracer_name(r);
      if (std::find(configs.begin(), configs.end(), k) == configs.end()) configs.push_back(k);
    }
  std::string h = "<h3>Scene reports</h3><p>Leaks per kernel + traversal (a leak: an interior ray, or a ray that must "
                  "hit, that hits nothing), then wrong closest hits or false hits where the effect judges them. "
                  "<b>Bold</b> rows are gated in that report.</p><table class=\"num\"><thead><tr><th>kernel + traversal</th>";
  for (const Column& c : columns)
    h += fmt::format("<th>{}<br><span class=\"sub\">{}; {} triangles; {}</span></th>", xml_escape(c.doc->data.scene),
                     xml_escape(c.effect), group_digits(c.doc->data.triangles), code(c.doc->source));
  h += "</tr></thead><tbody>";
  for (const std::string& k : configs) {
    bool gated = false;
    for (const auto& d : scenes) gated = gated || is_gated(d.data, k);
    h += fmt::format("<tr><td>{}{}{}</td>", gated ? "<b>" : "", code(k), gated ? "</b>" : "");
    for (const Column& c : columns) {
      const SceneRow* row = nullptr;
      for (const SceneRow& r : c.doc->data.rows)
        if (!r.judged_secondary && r.effect == c.effect && tracer_name(r) == k) row = &r;
      if (!row) {
        h += "<td>-</td>";
        continue;
      }
      std::string extra = " <span class=\"sub\">of " + group_digits(row->rays) + "</span>";
      if (row->judged_closest)
        extra += fmt::format("<br><span class=\"sub\">{} wrong closest</span>", group_digits(row->wrong_closest));
      if (row->judged_grazing)
        extra += fmt::format("<br><span class=\"sub\">{} false hits</span>", group_digits(row->false_hits));
      h += leak_cell(row->leaks, extra);
    }
    h += "</tr>";
  }
  return h + "</tbody></table>";
}

}  // namespace

std::string missing(const std::string& what, const std::string& command) {
  return fmt::format("<p class=\"missing\">Not among the inputs: {}. <code>{}</code> writes it; pass its folder to "
                     "<code>wtcheck report</code>.</p>",
                     xml_escape(what), xml_escape(command));
}

std::string code(const std::string& text) { return "<code>" + xml_escape(text) + "</code>"; }

std::string table2_section(const ReportInputs& in) {
  std::string h = "<section id=\"table2\"><h2>3. Table 2 reproduction</h2>";
  if (in.paper_tables.empty() && in.scenes.empty())
    return h + missing("a paper-table.json (\"wtcheck-paper-table/1\") or a scene report", "wtcheck paper-table --out DIR") +
           "</section>";
  if (in.paper_tables.empty())
    h += missing("a paper-table.json (\"wtcheck-paper-table/1\"); the scene reports below are not the paper's four cells",
                 "wtcheck paper-table --out DIR");
  for (const auto& d : in.paper_tables) h += paper_table(d);
  if (!in.scenes.empty()) h += scenes_table(in.scenes);
  return h + "</section>";
}

std::string claims_section(const ReportInputs& in) {
  std::string h = "<section id=\"claims\"><h2>6. Claims ledger</h2>";
  if (in.claims.empty())
    return h + missing("a claims.json (\"wtcheck-claims/1\")", "wtcheck verify --out DIR") + "</section>";
  for (const auto& d : in.claims) {
    const Ledger& l = d.data;
    std::map<ClaimStatus, int> by_status;
    for (const Claim& c : l.claims) ++by_status[c.status];
    std::string counts;
    for (ClaimStatus st : {ClaimStatus::proved, ClaimStatus::holds, ClaimStatus::refuted, ClaimStatus::measured})
      counts += fmt::format("{}<span class=\"status {}\">{}</span> {}", counts.empty() ? "" : ", ", to_string(st),
                            to_string(st), by_status[st]);
    h += fmt::format("<h3>Ledger {}</h3><p class=\"meta\">seed {}, {} cases per generator; {}</p>", code(d.source),
                     l.seed, group_digits(l.cases), counts);
    h += "<table><thead><tr><th>id</th><th>section</th><th>status</th><th>kernel depends</th><th>result</th></tr>"
         "</thead><tbody>";
    for (const Claim& c : l.claims) {
      const std::string_view st = to_string(c.status);
      // A claim with a guarantee form shows both: the paper's literal claim, then the form
      // the kernel's guarantee needs (only that one can fail the gate).
      std::string guarantee;
      if (c.guarantee)
        guarantee = fmt::format("<br><b>guarantee</b> <span class=\"status {0}\">{0}</span> <span class=\"sub\">{1}"
                                "</span><br>{2}",
                                to_string(c.guarantee->status), xml_escape(c.guarantee->claim),
                                xml_escape(c.guarantee->result));
      h += fmt::format("<tr{}><td>{}</td><td>{}</td><td><span class=\"status {}\">{}</span></td><td>{}</td>"
                       "<td class=\"text\"><span class=\"sub\">{}</span><br>{}{}</td></tr>",
                       breaks_guarantee(c) ? " class=\"fail\"" : "", code(c.id), xml_escape(c.section), st, st,
                       c.kernel_depends ? "yes" : "", xml_escape(c.claim), xml_escape(c.result), guarantee);
    }
    h += "</tbody></table>";
    h += "<h4>Where the paper's text and the arithmetic disagree</h4>";
    if (l.disagreements.empty()) h += "<p>None recorded.</p>";
    else {
      h += "<ul>";
      for (const std::string& x : l.disagreements) h += "<li>" + xml_escape(x) + "</li>";
      h += "</ul>";
    }
  }
  return h + "</section>";
}

std::string build_section(const ReportInputs& in) {
  std::string h = "<section id=\"build\"><h2>7. Build</h2><table class=\"build\"><thead><tr><th>input</th><th>version</th>"
                  "<th>compiler</th><th>build type</th><th>floating-point flags</th><th>all flags</th></tr></thead><tbody>";
  const auto row = [&](const std::string& source, const std::optional<BuildMeta>& b) {
    if (!b) {
      h += fmt::format("<tr><td>{}</td><td>-</td><td colspan=\"4\" class=\"missing\">not recorded in this file "
                       "(paper-table files from before it recorded the build)</td></tr>",
                       code(source));
      return;
    }
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"flags\">{}</td></tr>",
                     code(source), xml_escape(b->version), xml_escape(b->compiler), xml_escape(b->build_type),
                     code(b->fp_flags), code(b->flags));
  };
  for (const auto& d : in.campaigns) row(d.source, d.data.build);
  for (const auto& d : in.scenes) row(d.source, d.data.build);
  for (const auto& d : in.paper_tables) row(d.source, d.data.build);
  for (const auto& d : in.claims) row(d.source, d.data.build);
  for (const auto& d : in.peers) row(d.source, d.data.build);
  h += "</tbody></table>";
  // Kernels compiled with other flags (flag variants, plugins), where the campaign records them.
  std::string variants;
  for (const auto& d : in.campaigns)
    for (const KernelMeta& k : d.data.kernels)
      if (!k.flags.empty() && k.flags != d.data.build.flags)
        variants += fmt::format("<li>{} in {}: {}</li>", code(k.name), code(d.source), code(k.flags));
  if (!variants.empty()) h += "<p>Kernels built with other flags:</p><ul>" + variants + "</ul>";
  return h + "</section>";
}

}  // namespace wtcheck::html
