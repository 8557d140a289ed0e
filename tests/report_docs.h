// Small, valid JSON reports built in memory for the report writers' unit tests: a campaign
// report ("wtcheck-report/1"), a scene report and a claims ledger, with only the keys the
// writers read plus what the formats require.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wtcheck::testing {

struct RowCounts {
  std::uint64_t pairs = 1000, false_negatives = 0, cracks = 0, false_positives = 0;
  // Of those, outside the paper's premise.
  std::uint64_t pairs_outside_premise = 0, false_negatives_outside_premise = 0, cracks_outside_premise = 0;
  std::uint64_t single_hit_violations = 0;
  double ns_per_pair = 10;
};

inline nlohmann::json build_json() {
  return {{"compiler", "GNU 12.2.0"}, {"flags", "-O3 -ffp-contract=off"}, {"fp_flags", "-ffp-contract=off"},
          {"build_type", "Release"}};
}

inline nlohmann::json campaign_doc(const std::vector<std::string>& kernels, const std::vector<std::string>& generators,
                                   const std::vector<std::string>& gate,
                                   const std::function<RowCounts(const std::string&, const std::string&)>& counts,
                                   const std::string& premise = "all", bool gate_double_hits = false) {
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& k : kernels)
    for (const std::string& g : generators) {
      const RowCounts c = counts(k, g);
      rows.push_back({{"kernel", k}, {"generator", g}, {"cases", 100}, {"pairs", c.pairs},
                      {"false_negatives", c.false_negatives}, {"false_positives", c.false_positives},
                      {"cracks", c.cracks}, {"double_hits", 0}, {"single_hit_violations", c.single_hit_violations},
                      {"pairs_outside_premise", c.pairs_outside_premise},
                      {"false_negatives_outside_premise", c.false_negatives_outside_premise},
                      {"false_positives_outside_premise", 0}, {"cracks_outside_premise", c.cracks_outside_premise},
                      {"ns_per_pair", c.ns_per_pair}});
    }
  return {{"format", "wtcheck-report/1"}, {"version", "0.1.0"}, {"seed", 1}, {"build", build_json()},
          {"cases_per_generator", 100}, {"wall_seconds", 1.5}, {"results", rows},
          {"failures", nlohmann::json::array()}, {"gate", {{"kernels", gate}, {"premise", premise}, {"double_hits", gate_double_hits}}}};
}

struct SceneRowSpec {
  std::string kernel, traversal, effect = "interior_visibility";
  std::uint64_t rays = 1000, leaks = 0;
};

inline nlohmann::json scene_doc(const std::string& scene, const std::vector<SceneRowSpec>& rows,
                                const std::vector<std::string>& gate) {
  nlohmann::json out = nlohmann::json::array();
  for (const SceneRowSpec& r : rows)
    out.push_back({{"kernel", r.kernel}, {"traversal", r.traversal}, {"scene", scene}, {"effect", r.effect},
                   {"rays", r.rays}, {"leaks", r.leaks}, {"wrong_closest", nullptr}, {"false_hits", nullptr},
                   {"invalid_hits", 0},
                   {"rays_per_second", 1e6}});
  return {{"format", "wtcheck-scene-report/1"}, {"version", "0.1.0"}, {"seed", 1}, {"build", build_json()},
          {"scene", scene}, {"triangles", 40000}, {"results", out}, {"gate", {{"kernels", gate}}}};
}

inline nlohmann::json claims_doc(const std::vector<std::pair<std::string, std::string>>& id_status,
                                 bool kernel_depends) {
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& [id, status] : id_status)
    claims.push_back({{"id", id}, {"section", "3.1"}, {"claim", "a claim"}, {"method", "a method"}, {"status", status},
                      {"result", "0 counterexamples"}, {"kernel_depends", kernel_depends}});
  return {{"format", "wtcheck-claims/1"}, {"version", "0.1.0"}, {"build", build_json()}, {"cases_per_generator", 50},
          {"seed", 1}, {"claims", claims}, {"disagreements", nlohmann::json::array()}};
}

}  // namespace wtcheck::testing
