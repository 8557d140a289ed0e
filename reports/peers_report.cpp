#include "reports/peers_report.h"

#include <cctype>
#include <sstream>

#include <fmt/format.h>

#include "reports/build_json.h"
#include "reports/scene_report.h"
#include "reports/text_format.h"

namespace wtcheck {

using nlohmann::json;

void split_library(const std::string& text, std::string& library, std::string& version) {
  std::istringstream in(text);
  std::string word, before;
  library = text;
  version.clear();
  while (in >> word) {
    if (std::isdigit(static_cast<unsigned char>(word[0]))) {
      library = before;
      version = word;
      return;
    }
    before += (before.empty() ? "" : " ") + word;
  }
}

json peers_to_json(const PeersResult& r) {
  json rows = json::array();
  for (const SceneRow& row : r.rows) {
    std::string library, version;
    split_library(row.library.empty() ? "wtcheck " + r.build.version : row.library, library, version);
    json j = scene_row_to_json(row);
    j["library"] = library;
    j["version"] = version;
    rows.push_back(std::move(j));
  }
  return {{"format", kPeersFormat},
          {"version", r.build.version},
          {"seed", r.seed},
          {"rays", r.rays},
          {"threads", r.threads},
          {"wall_seconds", r.wall_seconds},
          {"build", build_to_json(r.build)},
          {"scenes", r.scenes},
          {"results", rows},
          {"interrupted", r.interrupted.empty() ? json(nullptr) : json(r.interrupted)}};
}

std::string peers_markdown(const PeersResult& r) {
  std::string md = fmt::format("# wtcheck peers\n\nseed {}, {} rays per effect (interior_visibility; half as many for "
                               "exact_closest_hit, grazing_visibility and hit_parity, a hundredth for secondary_visibility), {} threads, {:.1f} s; build: {} `{}`\n\n",
                               r.seed, group_digits(r.rays), r.threads, r.wall_seconds, r.build.compiler, r.build.flags);
  for (const std::string& s : r.scenes) md += "- " + s + "\n";
  if (!r.interrupted.empty()) md += "\n**Interrupted**: " + md_cell(r.interrupted) + ". The table holds what was judged before.\n";
  md += "\n| tracer | scene | effect | rays | leaks | wrong closest | false hits | parity errors (extra, missing) | "
        "invalid hits | Mrays/s | library |\n"
        "|---|---|---|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for (const SceneRow& row : r.rows) {
    if (row.judged_secondary) continue;  // the table below
    md += fmt::format("| {}+{} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} | {} |\n", md_cell(row.kernel),
                      md_cell(row.traversal), md_cell(row.scene), row.effect, group_digits(row.rays), group_digits(row.leaks),
                      row.judged_closest ? group_digits(row.wrong_closest) : "-",
                      row.judged_grazing ? group_digits(row.false_hits) : "-",
                      row.judged_parity ? fmt::format("{} ({}, {})", group_digits(row.parity_errors),
                                                      group_digits(row.extra_hits), group_digits(row.missing_hits))
                                        : "-",
                      group_digits(row.invalid_hits),
                      row.rays_per_second() / 1e6, md_cell(row.library.empty() ? "wtcheck" : row.library));
  }
  md += "\n## secondary_visibility\n\nA hundredth as many primary rays; from each hit, a secondary ray per direction "
        "and spawn policy (docs/secondary.md). normal_bound needs the kernel's hit-point bound: unspawned elsewhere.\n\n"
        "| tracer | scene | direction | policy | secondary rays | self hits | skipped hits | missed hits | false hits | "
        "origins inside | unspawned | Mrays/s |\n|---|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const SceneRow& row : r.rows)
    if (row.judged_secondary)
      md += fmt::format("| {}+{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n", md_cell(row.kernel),
                        md_cell(row.traversal), md_cell(row.scene), md_cell(row.direction), md_cell(row.policy),
                        group_digits(row.secondary_rays), group_digits(row.self_hits), group_digits(row.skipped_hits),
                        group_digits(row.missed_hits), group_digits(row.false_hits), group_digits(row.origins_inside),
                        group_digits(row.unspawned), row.rays_per_second() / 1e6);
  md += "\nEvery ray caster here passed the positive control of tests/test_adapters.cpp (right triangle and t on "
        "robust hits, no hit on robust misses, leaks through a hole). Saved failing rays: peers.json, `saved`.\n";
  return md;
}

}  // namespace wtcheck
