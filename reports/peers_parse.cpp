#include "reports/peers_parse.h"

#include "io/input_error.h"
#include "reports/build_json.h"
#include "reports/json_fields.h"
#include "reports/scene_report_parse.h"

namespace wtcheck {

using nlohmann::json;

PeersResult peers_from_json(const json& j, const std::string& file) {
  const JsonFields r(file);
  r.expect_format(j, kPeersFormat);
  PeersResult p;
  p.seed = r.count(j, "seed", "", UINT64_MAX);
  p.rays = r.count(j, "rays", "");
  p.threads = unsigned(r.count(j, "threads", "", UINT32_MAX));
  p.wall_seconds = r.number(j, "wall_seconds", "");
  p.build = build_from_json(r, j);
  p.scenes = r.names(j, "scenes", "");
  const json& rows = r.array(j, "results", "");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string w = "results[" + std::to_string(i) + "]";
    SceneRow row = scene_row_from_json(r, rows[i], w);
    // The table writes a row's library text split in two (split_library); joined back here.
    const std::string version = r.text(rows[i], "version", w);
    if (!version.empty()) row.library += (row.library.empty() ? "" : " ") + version;
    p.rows.push_back(std::move(row));
  }
  if (auto it = j.find("interrupted"); it != j.end() && !it->is_null()) p.interrupted = r.text(j, "interrupted", "");
  return p;
}

}  // namespace wtcheck
