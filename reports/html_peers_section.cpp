// report.html, section 4: the peer table (peers.json), a row per ray caster, a column per
// scene and effect, with what each counts and its library.
#include <algorithm>

#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck::html {
namespace {

// One cell: leaks of rays, then the effect's other failures where it judges them.
std::string cell(const SceneRow& row) {
  const bool judges_false_hits = row.judged_grazing || row.judged_secondary;
  const std::uint64_t bad = row.leaks + row.wrong_closest + row.false_hits + row.invalid_hits;
  std::string h = fmt::format("<td class=\"{}\">{} <span class=\"sub\">of {}</span>", bad ? "nonzero" : "zero",
                              group_digits(row.leaks), group_digits(row.rays));
  if (row.judged_closest)
    h += fmt::format("<br><span class=\"sub\">{} wrong closest</span>", group_digits(row.wrong_closest));
  if (judges_false_hits)
    h += fmt::format("<br><span class=\"sub\">{} false hits</span>", group_digits(row.false_hits));
  if (row.invalid_hits)
    h += fmt::format("<br><span class=\"sub\">{} invalid hits</span>", group_digits(row.invalid_hits));
  return h + fmt::format("<br><span class=\"sub\">{:.2f} Mrays/s</span></td>", row.rays_per_second() / 1e6);
}

std::string peer_table(const ReportDoc<PeersResult>& d) {
  const PeersResult& p = d.data;
  std::vector<std::pair<std::string, std::string>> columns;  // scene, effect
  std::vector<std::string> tracers;
  for (const SceneRow& r : p.rows) {
    if (r.judged_secondary) continue;  // secondary rows: their own section
    const std::pair col{r.scene, r.effect};
    if (std::find(columns.begin(), columns.end(), col) == columns.end()) columns.push_back(col);
    const std::string k = tracer_name(r);
    if (std::find(tracers.begin(), tracers.end(), k) == tracers.end()) tracers.push_back(k);
  }
  std::string h = fmt::format("<h3>{}</h3><p class=\"meta\">seed {}, {} interior rays per scene (half as many for the "
                              "other effects).</p>",
                              code(d.source), p.seed, group_digits(p.rays));
  if (!p.interrupted.empty())
    h += "<p class=\"missing\">Interrupted: " + xml_escape(p.interrupted) + ". The table holds what was judged before.</p>";
  h += "<table class=\"num\"><thead><tr><th>ray caster</th><th>library</th>";
  for (const auto& [scene, effect] : columns)
    h += fmt::format("<th>{}<br><span class=\"sub\">{}</span></th>", xml_escape(scene), xml_escape(effect));
  h += "</tr></thead><tbody>";
  for (const std::string& k : tracers) {
    std::string library;
    std::string cells;
    for (const auto& [scene, effect] : columns) {
      const SceneRow* row = nullptr;
      for (const SceneRow& r : p.rows)
        if (!r.judged_secondary && r.scene == scene && r.effect == effect && tracer_name(r) == k) row = &r;
      if (!row) {
        cells += "<td>-</td>";
        continue;
      }
      library = row->library;
      cells += cell(*row);
    }
    h += fmt::format("<tr><td>{}</td><td class=\"text\">{}</td>{}</tr>", code(k), xml_escape(library), cells);
  }
  return h + "</tbody></table>";
}

}  // namespace

std::string peers_section(const ReportInputs& in) {
  std::string h = "<section id=\"peers\"><h2>4. Peer ray casters</h2>";
  if (in.peers.empty()) return h + missing("a peers.json (\"wtcheck-peers/1\")", "wtcheck peers --out DIR") + "</section>";
  h += "<p>Every ray caster on the same rays of the same scenes. A leak: a ray that must hit (from inside a closed "
       "mesh, or with a robust hit) and hits nothing; wrong closest: a reported hit that is not an acceptable closest "
       "one; false hit: a hit where every candidate is a robust miss; invalid: an answer that cannot be a hit. Each "
       "count has saved rays that <code>wtcheck replay</code> re-runs through the same ray caster.</p>";
  for (const auto& d : in.peers) h += peer_table(d);
  return h + "</section>";
}

}  // namespace wtcheck::html
