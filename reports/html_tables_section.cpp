// report.html, the tables: Table 2 (paper-table.json and scene reports), the claims
// ledger, the build of every input.
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "reports/claims_report.h"
#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck::html {

using nlohmann::json;

namespace {

std::uint64_t u(const json& j, const char* key) { return j.at(key).get<std::uint64_t>(); }
std::string s(const json& j, const char* key) { return j.at(key).get<std::string>(); }

std::string leak_cell(std::uint64_t leaks, const std::string& extra) {
  return fmt::format("<td class=\"{}\">{}{}</td>", leaks ? "nonzero" : "zero", group_digits(leaks), extra);
}

std::string paper_table(const ReportDoc& d) {
  const json& cells = d.json.at("cells");
  std::string h = fmt::format(
      "<h3>Table 2 from {}</h3><p>Leaks (rays from the centre that hit nothing) per {} rays per cell, seed {}; in brackets the "
      "paper's count per 100M rays where the file records it.</p><table class=\"num\"><thead><tr>"
      "<th>kernel + traversal</th>",
      code(d.source), group_digits(u(d.json, "rays_per_cell")), u(d.json, "seed"));
  for (const json& c : cells)
    h += fmt::format("<th>{}<br><span class=\"sub\">{} triangles, shift {}</span></th>", xml_escape(s(c, "cell")),
                     group_digits(u(c, "triangles")), short_number(c.at("shift").get<double>()));
  h += "</tr></thead><tbody>";
  // Rows in order of first appearance, matched across cells by kernel and traversal.
  std::vector<std::string> configs;
  for (const json& c : cells)
    for (const json& r : c.at("rows")) {
      const std::string k = s(r, "kernel") + "+" + s(r, "traversal");
      if (std::find(configs.begin(), configs.end(), k) == configs.end()) configs.push_back(k);
    }
  for (const std::string& k : configs) {
    h += "<tr><td>" + code(k) + "</td>";
    for (const json& c : cells) {
      const json* row = nullptr;
      for (const json& r : c.at("rows"))
        if (s(r, "kernel") + "+" + s(r, "traversal") == k) row = &r;
      if (!row) {
        h += "<td>-</td>";
        continue;
      }
      const std::string paper = row->contains("paper") && !s(*row, "paper").empty()
                                    ? " <span class=\"paper\">[" + xml_escape(s(*row, "paper")) + "]</span>"
                                    : "";
      const std::string rays = u(*row, "rays") != u(d.json, "rays_per_cell")
                                   ? " <span class=\"sub\">of " + group_digits(u(*row, "rays")) + "</span>"
                                   : "";
      h += leak_cell(u(*row, "leaks"), rays + paper);
    }
    h += "</tr>";
  }
  return h + "</tbody></table>";
}

// All scene reports in one table: a row per kernel+traversal, a column per scene and effect.
std::string scenes_table(const std::vector<ReportDoc>& scenes) {
  struct Column {
    const ReportDoc* doc;
    std::string effect;
  };
  std::vector<Column> columns;
  std::vector<std::string> configs;
  for (const ReportDoc& d : scenes)
    for (const json& r : d.json.at("results")) {
      if (is_secondary_row(r)) continue;  // secondary rows: their own section
      bool have = false;
      for (const Column& c : columns) have = have || (c.doc == &d && c.effect == s(r, "effect"));
      if (!have) columns.push_back({&d, s(r, "effect")});
      const std::string k = s(r, "kernel") + "+" + s(r, "traversal");
      if (std::find(configs.begin(), configs.end(), k) == configs.end()) configs.push_back(k);
    }
  std::string h = "<h3>Scene reports</h3><p>Leaks per kernel + traversal (a leak: an interior ray, or a ray that must "
                  "hit, that hits nothing), then wrong closest hits or false hits where the effect judges them. "
                  "<b>Bold</b> rows are gated in that report.</p><table class=\"num\"><thead><tr><th>kernel + traversal</th>";
  for (const Column& c : columns)
    h += fmt::format("<th>{}<br><span class=\"sub\">{}; {} triangles; {}</span></th>", xml_escape(s(c.doc->json, "scene")),
                     xml_escape(c.effect), group_digits(u(c.doc->json, "triangles")), code(c.doc->source));
  h += "</tr></thead><tbody>";
  for (const std::string& k : configs) {
    bool gated = false;
    for (const ReportDoc& d : scenes) gated = gated || is_gated(d.json, k);
    h += fmt::format("<tr><td>{}{}{}</td>", gated ? "<b>" : "", code(k), gated ? "</b>" : "");
    for (const Column& c : columns) {
      const json* row = nullptr;
      for (const json& r : c.doc->json.at("results"))
        if (s(r, "effect") == c.effect && s(r, "kernel") + "+" + s(r, "traversal") == k) row = &r;
      if (!row) {
        h += "<td>-</td>";
        continue;
      }
      std::string extra = " <span class=\"sub\">of " + group_digits(u(*row, "rays")) + "</span>";
      if (!row->at("wrong_closest").is_null())
        extra += fmt::format("<br><span class=\"sub\">{} wrong closest</span>", group_digits(u(*row, "wrong_closest")));
      if (!row->at("false_hits").is_null())
        extra += fmt::format("<br><span class=\"sub\">{} false hits</span>", group_digits(u(*row, "false_hits")));
      h += leak_cell(u(*row, "leaks"), extra);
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
  for (const ReportDoc& d : in.paper_tables) h += paper_table(d);
  if (!in.scenes.empty()) h += scenes_table(in.scenes);
  return h + "</section>";
}

std::string claims_section(const ReportInputs& in) {
  std::string h = "<section id=\"claims\"><h2>6. Claims ledger</h2>";
  if (in.claims.empty())
    return h + missing("a claims.json (\"wtcheck-claims/1\")", "wtcheck verify --out DIR") + "</section>";
  for (const ReportDoc& d : in.claims) {
    std::map<std::string, int> by_status;
    for (const json& c : d.json.at("claims")) ++by_status[s(c, "status")];
    std::string counts;
    for (const char* st : {"proved", "holds", "refuted", "measured"})
      counts += fmt::format("{}<span class=\"status {}\">{}</span> {}", counts.empty() ? "" : ", ", st, st, by_status[st]);
    h += fmt::format("<h3>Ledger {}</h3><p class=\"meta\">seed {}, {} cases per generator; {}</p>", code(d.source),
                     u(d.json, "seed"), group_digits(u(d.json, "cases_per_generator")), counts);
    h += "<table><thead><tr><th>id</th><th>section</th><th>status</th><th>kernel depends</th><th>result</th></tr>"
         "</thead><tbody>";
    for (const json& c : d.json.at("claims")) {
      const std::string st = s(c, "status");
      // A claim with a guarantee form shows both: the paper's literal claim, then the form
      // the kernel's guarantee needs (only that one can fail the gate).
      std::string guarantee;
      if (c.contains("guarantee") && c.at("guarantee").is_object()) {
        const json& g = c.at("guarantee");
        guarantee = fmt::format("<br><b>guarantee</b> <span class=\"status {0}\">{0}</span> <span class=\"sub\">{1}"
                                "</span><br>{2}",
                                xml_escape(s(g, "status")), xml_escape(s(g, "claim")), xml_escape(s(g, "result")));
      }
      h += fmt::format("<tr{}><td>{}</td><td>{}</td><td><span class=\"status {}\">{}</span></td><td>{}</td>"
                       "<td class=\"text\"><span class=\"sub\">{}</span><br>{}{}</td></tr>",
                       breaks_guarantee(c) ? " class=\"fail\"" : "", code(s(c, "id")), xml_escape(s(c, "section")), st,
                       st, c.at("kernel_depends").get<bool>() ? "yes" : "", xml_escape(s(c, "claim")),
                       xml_escape(s(c, "result")), guarantee);
    }
    h += "</tbody></table>";
    const json& dis = d.json.at("disagreements");
    h += "<h4>Where the paper's text and the arithmetic disagree</h4>";
    if (dis.empty()) h += "<p>None recorded.</p>";
    else {
      h += "<ul>";
      for (const json& x : dis) h += "<li>" + xml_escape(x.get<std::string>()) + "</li>";
      h += "</ul>";
    }
  }
  return h + "</section>";
}

std::string build_section(const ReportInputs& in) {
  std::string h = "<section id=\"build\"><h2>7. Build</h2><table class=\"build\"><thead><tr><th>input</th><th>version</th>"
                  "<th>compiler</th><th>build type</th><th>floating-point flags</th><th>all flags</th></tr></thead><tbody>";
  auto row = [&](const ReportDoc& d) {
    const std::string version = d.json.contains("version") ? xml_escape(s(d.json, "version")) : "-";
    if (!d.json.contains("build")) {
      h += fmt::format("<tr><td>{}</td><td>{}</td><td colspan=\"4\" class=\"missing\">not recorded in this file "
                       "(paper-table files from before it recorded the build)</td></tr>",
                       code(d.source), version);
      return;
    }
    const json& b = d.json.at("build");
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"flags\">{}</td></tr>",
                     code(d.source), version, xml_escape(s(b, "compiler")), xml_escape(s(b, "build_type")),
                     code(s(b, "fp_flags")), code(s(b, "flags")));
  };
  for (const auto* docs : {&in.campaigns, &in.scenes, &in.paper_tables, &in.claims, &in.peers})
    for (const ReportDoc& d : *docs) row(d);
  h += "</tbody></table>";
  // Kernels compiled with other flags (flag variants, plugins), where the campaign records them.
  std::string variants;
  for (const ReportDoc& d : in.campaigns) {
    const json* kernels = d.json.contains("kernels") && d.json.at("kernels").is_array() ? &d.json.at("kernels") : nullptr;
    if (!kernels) continue;
    for (const json& k : *kernels) {
      if (!k.is_object() || !k.contains("name") || !k.contains("flags") || !k.at("flags").is_string() ||
          !k.at("name").is_string() || k.at("flags") == d.json.at("build").at("flags"))
        continue;
      variants += fmt::format("<li>{} in {}: {}</li>", code(s(k, "name")), code(d.source), code(s(k, "flags")));
    }
  }
  if (!variants.empty()) h += "<p>Kernels built with other flags:</p><ul>" + variants + "</ul>";
  return h + "</section>";
}

}  // namespace wtcheck::html
