#include "reports/paper_table.h"

#include <algorithm>
#include <cmath>

#include "io/input_error.h"
#include "reports/build_json.h"
#include "reports/json_fields.h"

namespace wtcheck {

using nlohmann::json;

namespace {
std::string config_name(const PaperTableRow& r) { return r.kernel + "+" + r.traversal; }
}  // namespace

std::vector<std::string> paper_table_configs(const PaperTable& t) {
  std::vector<std::string> out;
  for (const PaperTableCell& c : t.cells)
    for (const PaperTableRow& r : c.rows)
      if (std::find(out.begin(), out.end(), config_name(r)) == out.end()) out.push_back(config_name(r));
  return out;
}

const PaperTableRow* find_config(const PaperTableCell& cell, const std::string& name) {
  for (const PaperTableRow& r : cell.rows)
    if (config_name(r) == name) return &r;
  return nullptr;
}

json paper_table_to_json(const PaperTable& t) {
  json cells = json::array();
  for (const PaperTableCell& c : t.cells) {
    json rows = json::array();
    for (const PaperTableRow& r : c.rows)
      rows.push_back({{"kernel", r.kernel}, {"traversal", r.traversal}, {"rays", r.rays}, {"leaks", r.leaks},
                      {"rays_per_second", r.rays_per_second}, {"paper", r.paper}});
    cells.push_back({{"cell", c.cell}, {"triangles", c.triangles}, {"shift", c.shift}, {"rows", rows}});
  }
  json j = {{"format", kPaperTableFormat}, {"rays_per_cell", t.rays_per_cell}, {"seed", t.seed}};
  if (t.build) {
    j["version"] = t.build->version;
    j["build"] = build_to_json(*t.build);
  }
  j["cells"] = cells;
  return j;
}

PaperTable paper_table_from_json(const json& j, const std::string& file) {
  const JsonFields r(file);
  r.expect_format(j, kPaperTableFormat);
  PaperTable t;
  t.rays_per_cell = r.count(j, "rays_per_cell", "");
  t.seed = r.count(j, "seed", "", UINT64_MAX);
  if (j.contains("build")) t.build = build_from_json(r, j);
  const json& cells = r.array(j, "cells", "");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string w = "cells[" + std::to_string(i) + "]";
    PaperTableCell c;
    c.cell = r.text(cells[i], "cell", w);
    c.triangles = r.count(cells[i], "triangles", w);
    c.shift = r.number(cells[i], "shift", w);
    if (!std::isfinite(c.shift)) throw InputError(file, w + ".shift", "expected a finite number");
    const json& rows = r.array(cells[i], "rows", w);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::string wr = w + ".rows[" + std::to_string(k) + "]";
      PaperTableRow row;
      row.kernel = r.text(rows[k], "kernel", wr);
      row.traversal = r.text(rows[k], "traversal", wr);
      row.rays = r.count(rows[k], "rays", wr);
      row.leaks = r.count(rows[k], "leaks", wr);
      row.rays_per_second = r.number(rows[k], "rays_per_second", wr);
      if (rows[k].contains("paper")) row.paper = r.text(rows[k], "paper", wr);
      c.rows.push_back(std::move(row));
    }
    t.cells.push_back(std::move(c));
  }
  return t;
}

}  // namespace wtcheck
