#include "reports/scene_report_parse.h"

#include <cmath>

#include "io/input_error.h"
#include "reports/build_json.h"
#include "reports/json_fields.h"
#include "reports/scene_report.h"

namespace wtcheck {
namespace {

using nlohmann::json;

using Reader = JsonFields;

}  // namespace

SceneRow scene_row_from_json(const JsonFields& r, const json& x, const std::string& w) {
  SceneRow row;
  row.kernel = r.text(x, "kernel", w);
  row.traversal = r.text(x, "traversal", w);
  row.scene = r.text(x, "scene", w);
  row.effect = r.text(x, "effect", w);
  row.rays = r.count(x, "rays", w);
  row.leaks = r.count(x, "leaks", w);
  row.judged_closest = !r.field(x, "wrong_closest", w).is_null();
  row.wrong_closest = r.count_or_null(x, "wrong_closest", w);
  row.t_error_max_ulps = r.count_or_null(x, "t_error_max_ulps", w);
  row.t_error_sum_ulps = r.number(x, "t_error_sum_ulps", w);
  row.t_error_count = r.count(x, "t_error_count", w);
  row.judged_grazing = !r.field(x, "must_hit", w).is_null();
  row.must_hit = r.count_or_null(x, "must_hit", w);
  row.must_miss = r.count_or_null(x, "must_miss", w);
  row.false_hits = r.count_or_null(x, "false_hits", w);  // grazing and secondary rows
  // The hit_parity and secondary_visibility effects' keys: a row the effect judged carries
  // its counts (and its parity_errors, or its policy, is not null); every other row has
  // them null, or, written before the effect existed, has none of them.
  const auto judged_by = [&](const char* key) {
    const auto it = x.find(key);
    return it != x.end() && !it->is_null();
  };
  const auto effect_count = [&](bool judged, const char* key) -> std::uint64_t {
    if (judged) return r.count(x, key, w);
    return x.contains(key) ? r.count_or_null(x, key, w) : 0;
  };
  row.judged_parity = judged_by("parity_errors");
  row.parity_judged = effect_count(row.judged_parity, "parity_judged");
  row.parity_errors = effect_count(row.judged_parity, "parity_errors");
  row.extra_hits = effect_count(row.judged_parity, "extra_hits");
  row.missing_hits = effect_count(row.judged_parity, "missing_hits");
  row.judged_secondary = judged_by("policy");
  if (row.judged_secondary) {
    row.policy = r.text(x, "policy", w);
    row.direction = r.text(x, "direction", w);
  }
  for (const auto& [field, key] : {std::pair{&row.secondary_rays, "secondary_rays"}, {&row.self_hits, "self_hits"},
                                   {&row.skipped_hits, "skipped_hits"}, {&row.missed_hits, "missed_hits"},
                                   {&row.origins_inside, "origins_inside"}, {&row.unspawned, "unspawned"}})
    *field = effect_count(row.judged_secondary, key);
  row.invalid_hits = r.count(x, "invalid_hits", w);
  row.library = r.text(x, "library", w);
  row.saved_cases = r.count(x, "saved_cases", w);
  row.max_saved = r.count(x, "max_saved", w);
  row.fallbacks = r.count(x, "fallbacks", w);
  row.box_tests = r.count(x, "box_tests", w);
  row.triangle_tests = r.count(x, "triangle_tests", w);
  row.counted = r.flag(x, "counted", w);
  row.seconds = r.number(x, "seconds", w);
  const json& saved = r.array(x, "saved", w);
  for (std::size_t k = 0; k < saved.size(); ++k) {
    const std::string ws = w + ".saved[" + std::to_string(k) + "]";
    row.saved.push_back({r.count(saved[k], "ray_index", ws), r.text(saved[k], "finding", ws), r.text(saved[k], "file", ws)});
  }
  return row;
}

SceneResult scene_report_from_json(const json& j, const std::string& file) {
  const Reader r(file);
  r.expect_format(j, kSceneReportFormat);
  SceneResult s;
  s.seed = r.count(j, "seed", "", UINT64_MAX);
  s.threads = unsigned(r.count(j, "threads", "", UINT32_MAX));
  s.scene = r.text(j, "scene", "");
  const json& sf = r.field(j, "scene_file", "");
  if (!sf.is_null() && !sf.is_string()) throw InputError(file, "scene_file", "expected a string or null");
  s.scene_file = sf.is_string() ? sf.get<std::string>() : "";
  s.triangles = r.count(j, "triangles", "");
  // BVH memory is written per triangle; the byte counts are integers, recovered exactly.
  const json& bvh = r.field(j, "bvh", "");
  const auto bytes = [&](const char* key) {
    return std::uint64_t(std::llround(r.number(bvh, key, "bvh") * double(s.triangles)));
  };
  s.bvh_node_bytes = bytes("node_bytes_per_triangle");
  s.bvh_index_bytes = bytes("index_bytes_per_triangle");
  s.bvh_triangle_bytes = bytes("triangle_bytes_per_triangle");
  const json& sh = r.field(j, "shard", "");
  s.shard_index = r.count(sh, "index", "shard");
  s.shard_count = r.count(sh, "count", "shard");
  const json& orc = r.field(j, "oracle", "");
  s.oracle_pairs = r.count(orc, "pairs", "oracle");
  s.oracle_exact_path = r.count(orc, "exact_path", "oracle");
  s.build_seconds = r.number(j, "bvh_build_seconds", "");
  s.wall_seconds = r.number(j, "wall_seconds", "");
  s.build = build_from_json(r, j);
  const json& rows = r.array(j, "results", "");
  for (std::size_t i = 0; i < rows.size(); ++i) s.rows.push_back(scene_row_from_json(r, rows[i], "results[" + std::to_string(i) + "]"));
  if (auto it = j.find("interrupted"); it != j.end() && !it->is_null()) s.interrupted = r.text(j, "interrupted", "");
  const json& gate = r.field(j, "gate", "");
  s.gate = r.names(gate, "kernels", "gate");
  s.gate_failed = r.names(gate, "failed", "gate");
  return s;
}

}  // namespace wtcheck
