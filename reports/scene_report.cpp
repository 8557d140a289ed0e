#include "reports/scene_report.h"

#include <fmt/format.h>

#include "reports/build_json.h"

namespace wtcheck {

using nlohmann::json;

namespace {

json saved_json(const std::vector<SavedRay>& saved) {
  json a = json::array();
  for (const SavedRay& s : saved) a.push_back({{"ray_index", s.ray_index}, {"finding", s.finding}, {"file", s.file}});
  return a;
}

}  // namespace

json scene_row_to_json(const SceneRow& row) {
  const double n = row.rays ? double(row.rays) : 1.0;
  return json{{"kernel", row.kernel},
              {"traversal", row.traversal},
              {"scene", row.scene},
              {"effect", row.effect},
              {"rays", row.rays},
              {"leaks", row.leaks},
              {"wrong_closest", row.judged_closest ? json(row.wrong_closest) : json(nullptr)},
              {"t_error_max_ulps", row.judged_closest ? json(row.t_error_max_ulps) : json(nullptr)},
              {"t_error_mean_ulps", row.judged_closest && row.t_error_count
                                        ? json(row.t_error_sum_ulps / double(row.t_error_count))
                                        : json(nullptr)},
              {"must_hit", row.judged_grazing ? json(row.must_hit) : json(nullptr)},
              {"must_miss", row.judged_grazing ? json(row.must_miss) : json(nullptr)},
              {"false_hits", row.judged_grazing || row.judged_secondary ? json(row.false_hits) : json(nullptr)},
              {"parity_judged", row.judged_parity ? json(row.parity_judged) : json(nullptr)},
              {"parity_errors", row.judged_parity ? json(row.parity_errors) : json(nullptr)},
              {"extra_hits", row.judged_parity ? json(row.extra_hits) : json(nullptr)},
              {"missing_hits", row.judged_parity ? json(row.missing_hits) : json(nullptr)},
              {"policy", row.judged_secondary ? json(row.policy) : json(nullptr)},
              {"direction", row.judged_secondary ? json(row.direction) : json(nullptr)},
              {"secondary_rays", row.judged_secondary ? json(row.secondary_rays) : json(nullptr)},
              {"self_hits", row.judged_secondary ? json(row.self_hits) : json(nullptr)},
              {"skipped_hits", row.judged_secondary ? json(row.skipped_hits) : json(nullptr)},
              {"missed_hits", row.judged_secondary ? json(row.missed_hits) : json(nullptr)},
              {"origins_inside", row.judged_secondary ? json(row.origins_inside) : json(nullptr)},
              {"unspawned", row.judged_secondary ? json(row.unspawned) : json(nullptr)},
              {"invalid_hits", row.invalid_hits},
              {"library", row.library},
              {"saved_cases", row.saved_cases},
              {"max_saved", row.max_saved},
              {"saved", saved_json(row.saved)},
              {"t_error_sum_ulps", row.t_error_sum_ulps},
              {"t_error_count", row.t_error_count},
              {"box_tests", row.box_tests},
              {"triangle_tests", row.triangle_tests},
              {"counted", row.counted},
              {"seconds", row.seconds},
              {"fallbacks", row.fallbacks},
              {"rays_per_second", row.rays_per_second()},
              {"box_tests_per_ray", row.counted ? json(double(row.box_tests) / n) : json(nullptr)},
              {"triangle_tests_per_ray", row.counted ? json(double(row.triangle_tests) / n) : json(nullptr)}};
}

json scene_report_to_json(const SceneResult& r) {
  auto per_tri = [&](std::uint64_t bytes) { return r.triangles ? double(bytes) / double(r.triangles) : 0.0; };
  json rows = json::array();
  for (const SceneRow& row : r.rows) rows.push_back(scene_row_to_json(row));
  return {{"format", kSceneReportFormat},
          {"version", r.build.version},
          {"seed", r.seed},
          {"build", build_to_json(r.build)},
          {"threads", r.threads},
          {"shard", {{"index", r.shard_index}, {"count", r.shard_count}}},
          {"scene", r.scene},
          {"scene_file", r.scene_file.empty() ? json(nullptr) : json(r.scene_file)},
          {"triangles", r.triangles},
          {"bvh",
           {{"bytes_per_triangle_beyond_mesh", per_tri(r.bvh_node_bytes + r.bvh_index_bytes)},
            {"node_bytes_per_triangle", per_tri(r.bvh_node_bytes)},
            {"index_bytes_per_triangle", per_tri(r.bvh_index_bytes)},
            {"triangle_bytes_per_triangle", per_tri(r.bvh_triangle_bytes)}}},
          {"oracle", {{"pairs", r.oracle_pairs}, {"exact_path", r.oracle_exact_path}}},
          {"bvh_build_seconds", r.build_seconds},
          {"wall_seconds", r.wall_seconds},
          {"results", rows},
          {"interrupted", r.interrupted.empty() ? json(nullptr) : json(r.interrupted)},
          {"gate", {{"kernels", r.gate}, {"passed", r.gate_failed.empty() && r.interrupted.empty()}, {"failed", r.gate_failed}}}};
}

std::string scene_summary(const SceneResult& r) {
  std::string out = fmt::format("scene {} ({} triangles, BVH built in {:.2f} s)\n", r.scene, r.triangles, r.build_seconds);
  std::string effect;
  for (const SceneRow& row : r.rows) {
    if (row.effect != effect) {
      effect = row.effect;
      out += fmt::format("{}:\n{:<24} {:<13} {:>12} {:>10} {:>12} {:>10} {:>10} {}\n", effect, "kernel", "traversal", "rays",
                         "leaks", "rays/s", "boxes/ray", "tris/ray", row.judged_closest ? "wrong_closest t_err_max(ulp)"
                                                                    : row.judged_grazing ? "must_hit must_miss false_hits"
                                                                    : row.effect == "hit_parity"
                                                                        ? "judged parity_errors extra_hits missing_hits"
                                                                    : row.judged_secondary
                                                                        ? "direction  policy             self  skipped missed false inside unspawned"
                                                                        : "");
    }
    const double n = row.rays ? double(row.rays) : 1.0;
    const std::string boxes = row.counted ? fmt::format("{:.1f}", double(row.box_tests) / n) : "-";
    const std::string trist = row.counted ? fmt::format("{:.1f}", double(row.triangle_tests) / n) : "-";
    std::string extra;
    if (row.judged_closest) extra = fmt::format("{:>13} {:>16}", row.wrong_closest, row.t_error_max_ulps);
    if (row.judged_grazing) extra = fmt::format("{:>8} {:>9} {:>10}", row.must_hit, row.must_miss, row.false_hits);
    if (row.judged_secondary)
      extra = fmt::format("{:<10} {:<17} {:>5} {:>8} {:>6} {:>5} {:>6} {:>9}", row.direction, row.policy, row.self_hits,
                          row.skipped_hits, row.missed_hits, row.false_hits, row.origins_inside, row.unspawned);
    if (row.judged_parity)
      extra = fmt::format("{:>6} {:>13} {:>10} {:>12}", row.parity_judged, row.parity_errors, row.extra_hits, row.missing_hits);
    else if (row.effect == "hit_parity")
      extra = "(cannot list every hit, or culls: not judged)";
    if (row.invalid_hits) extra += fmt::format(" invalid_hits {}", row.invalid_hits);
    out += fmt::format("{:<24} {:<13} {:>12} {:>10} {:>12.0f} {:>10} {:>10} {}\n", row.kernel, row.traversal, row.rays,
                       row.leaks, row.rays_per_second(), boxes, trist, extra);
  }
  if (!r.interrupted.empty()) out += "INTERRUPTED, the rows above are what was judged before: " + r.interrupted + "\n";
  if (!r.gate.empty())
    out += r.gate_failed.empty() ? fmt::format("gate: PASSED ({})\n", fmt::join(r.gate, ", "))
                                 : fmt::format("gate: FAILED, leaks in: {}\n", fmt::join(r.gate_failed, ", "));
  return out;
}

}  // namespace wtcheck
