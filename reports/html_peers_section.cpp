// report.html, section 4: the peer table (peers.json), a row per ray caster, a column per
// scene and effect, with what each counts and its library.
#include <algorithm>

#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/text_format.h"

namespace wtcheck::html {
namespace {

using nlohmann::json;

std::string text(const json& j, const char* key) { return j.at(key).get<std::string>(); }
std::uint64_t count(const json& j, const char* key) { return j.at(key).is_null() ? 0 : j.at(key).get<std::uint64_t>(); }

// One cell: leaks of rays, then the effect's other failures where it judges them.
std::string cell(const json& row) {
  const std::uint64_t bad = count(row, "leaks") + count(row, "wrong_closest") + count(row, "false_hits") +
                            count(row, "invalid_hits");
  std::string h = fmt::format("<td class=\"{}\">{} <span class=\"sub\">of {}</span>", bad ? "nonzero" : "zero",
                              group_digits(count(row, "leaks")), group_digits(count(row, "rays")));
  if (!row.at("wrong_closest").is_null())
    h += fmt::format("<br><span class=\"sub\">{} wrong closest</span>", group_digits(count(row, "wrong_closest")));
  if (!row.at("false_hits").is_null())
    h += fmt::format("<br><span class=\"sub\">{} false hits</span>", group_digits(count(row, "false_hits")));
  if (count(row, "invalid_hits"))
    h += fmt::format("<br><span class=\"sub\">{} invalid hits</span>", group_digits(count(row, "invalid_hits")));
  return h + fmt::format("<br><span class=\"sub\">{:.2f} Mrays/s</span></td>", row.at("rays_per_second").get<double>() / 1e6);
}

std::string peer_table(const ReportDoc& d) {
  std::vector<std::pair<std::string, std::string>> columns;  // scene, effect
  std::vector<std::string> tracers;
  for (const json& r : d.json.at("results")) {
    if (is_secondary_row(r)) continue;  // secondary rows: their own section
    const std::pair col{text(r, "scene"), text(r, "effect")};
    if (std::find(columns.begin(), columns.end(), col) == columns.end()) columns.push_back(col);
    const std::string k = text(r, "kernel") + "+" + text(r, "traversal");
    if (std::find(tracers.begin(), tracers.end(), k) == tracers.end()) tracers.push_back(k);
  }
  std::string h = fmt::format("<h3>{}</h3><p class=\"meta\">seed {}, {} interior rays per scene (half as many for the "
                              "other effects).</p>",
                              code(d.source), d.json.at("seed").get<std::uint64_t>(), group_digits(count(d.json, "rays")));
  if (d.json.contains("interrupted") && d.json.at("interrupted").is_string())
    h += "<p class=\"missing\">Interrupted: " + xml_escape(text(d.json, "interrupted")) +
         ". The table holds what was judged before.</p>";
  h += "<table class=\"num\"><thead><tr><th>ray caster</th><th>library</th>";
  for (const auto& [scene, effect] : columns)
    h += fmt::format("<th>{}<br><span class=\"sub\">{}</span></th>", xml_escape(scene), xml_escape(effect));
  h += "</tr></thead><tbody>";
  for (const std::string& k : tracers) {
    std::string library;
    std::string cells;
    for (const auto& [scene, effect] : columns) {
      const json* row = nullptr;
      for (const json& r : d.json.at("results"))
        if (text(r, "scene") == scene && text(r, "effect") == effect && text(r, "kernel") + "+" + text(r, "traversal") == k)
          row = &r;
      if (!row) {
        cells += "<td>-</td>";
        continue;
      }
      library = text(*row, "library") + " " + text(*row, "version");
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
  for (const ReportDoc& d : in.peers) h += peer_table(d);
  return h + "</section>";
}

}  // namespace wtcheck::html
