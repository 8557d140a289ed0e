#include "reports/scene_report.h"

#include <fmt/format.h>

namespace wtcheck {

using nlohmann::json;

json scene_report_to_json(const SceneResult& r) {
  json rows = json::array();
  for (const SceneRow& row : r.rows) {
    const double n = row.rays ? double(row.rays) : 1.0;
    rows.push_back({{"kernel", row.kernel},
                    {"traversal", row.traversal},
                    {"scene", row.scene},
                    {"effect", row.effect},
                    {"rays", row.rays},
                    {"leaks", row.leaks},
                    {"wrong_closest", nullptr},  // not measured by interior_visibility
                    {"fallbacks", row.fallbacks},
                    {"rays_per_second", row.rays_per_second()},
                    {"box_tests_per_ray", row.counted ? json(double(row.box_tests) / n) : json(nullptr)},
                    {"triangle_tests_per_ray", row.counted ? json(double(row.triangle_tests) / n) : json(nullptr)}});
  }
  return {{"format", kSceneReportFormat},
          {"version", r.build.version},
          {"seed", r.seed},
          {"build", {{"compiler", r.build.compiler}, {"flags", r.build.flags}, {"fp_flags", r.build.fp_flags},
                     {"build_type", r.build.build_type}}},
          {"threads", r.threads},
          {"scene", r.scene},
          {"triangles", r.triangles},
          {"bvh_build_seconds", r.build_seconds},
          {"wall_seconds", r.wall_seconds},
          {"results", rows},
          {"gate", {{"kernels", r.gate}, {"passed", r.gate_failed.empty()}, {"failed", r.gate_failed}}}};
}

std::string scene_summary(const SceneResult& r) {
  std::string out = fmt::format("scene {} ({} triangles, BVH built in {:.2f} s)\n", r.scene, r.triangles, r.build_seconds);
  out += fmt::format("{:<24} {:<13} {:>12} {:>10} {:>12} {:>10} {:>10}\n", "kernel", "traversal", "rays", "leaks",
                     "rays/s", "boxes/ray", "tris/ray");
  for (const SceneRow& row : r.rows) {
    const double n = row.rays ? double(row.rays) : 1.0;
    const std::string boxes = row.counted ? fmt::format("{:.1f}", double(row.box_tests) / n) : "-";
    const std::string trist = row.counted ? fmt::format("{:.1f}", double(row.triangle_tests) / n) : "-";
    out += fmt::format("{:<24} {:<13} {:>12} {:>10} {:>12.0f} {:>10} {:>10}\n", row.kernel, row.traversal, row.rays,
                       row.leaks, row.rays_per_second(), boxes, trist);
  }
  if (!r.gate.empty())
    out += r.gate_failed.empty() ? fmt::format("gate: PASSED ({})\n", fmt::join(r.gate, ", "))
                                 : fmt::format("gate: FAILED, leaks in: {}\n", fmt::join(r.gate_failed, ", "));
  return out;
}

}  // namespace wtcheck
