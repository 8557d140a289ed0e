// The paper's Table 2 as `wtcheck paper-table` writes it, paper-table.json
// ("wtcheck-paper-table/1"): per cell (a sphere and its shift) one row per kernel and
// traversal with its leaks and the paper's published count.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/build_meta.h"

namespace wtcheck {

inline constexpr const char* kPaperTableFormat = "wtcheck-paper-table/1";

struct PaperTableRow {
  std::string kernel, traversal;
  std::uint64_t rays = 0, leaks = 0;
  double rays_per_second = 0.0;
  std::string paper;  // the paper's count per 100M rays; "" where it has none
};

struct PaperTableCell {
  std::string cell;  // "Sphere40k", ...
  std::uint64_t triangles = 0;
  double shift = 0.0;
  std::vector<PaperTableRow> rows;
};

struct PaperTable {
  std::uint64_t rays_per_cell = 0, seed = 0;
  std::optional<BuildMeta> build;  // absent in files written before the build was recorded
  std::vector<PaperTableCell> cells;
};

// "kernel+traversal" of each row, in order of first appearance over the cells; the row of a
// cell with that name (nullptr if it has none).
std::vector<std::string> paper_table_configs(const PaperTable& t);
const PaperTableRow* find_config(const PaperTableCell& cell, const std::string& name);

nlohmann::json paper_table_to_json(const PaperTable& t);
// Strict: a missing or mistyped field is an InputError naming the file and field.
PaperTable paper_table_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace wtcheck
