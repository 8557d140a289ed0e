// Small reports built in memory for the report writers' unit tests: a campaign report
// ("wtcheck-report/1"), a scene report and a claims ledger, each made as the typed result
// its command would compute and written by that command's own writer, so the tests read
// exactly the format the commands write.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/results.h"
#include "reports/claims_report.h"
#include "reports/report_json.h"
#include "reports/scene_report.h"
#include "scene/scene_results.h"

namespace wtcheck::testing {

struct RowCounts {
  std::uint64_t pairs = 1000, false_negatives = 0, cracks = 0, false_positives = 0;
  // Of those, outside the paper's premise.
  std::uint64_t pairs_outside_premise = 0, false_negatives_outside_premise = 0, cracks_outside_premise = 0;
  std::uint64_t single_hit_violations = 0;
  double ns_per_pair = 10;
};

inline BuildMeta test_build() { return {"GNU 12.2.0", "-O3 -ffp-contract=off", "-ffp-contract=off", "Release", "0.1.0"}; }

inline nlohmann::json campaign_doc(const std::vector<std::string>& kernels, const std::vector<std::string>& generators,
                                   const std::vector<std::string>& gate,
                                   const std::function<RowCounts(const std::string&, const std::string&)>& counts,
                                   const std::string& premise = "all", bool gate_double_hits = false) {
  CampaignResult r;
  r.seed = 1;
  r.cases_per_generator = 100;
  r.wall_seconds = 1.5;
  r.build = test_build();
  r.progress = {128, 0, 1, 1};
  for (const std::string& k : kernels) r.kernels.push_back({k, false, "", ""});
  for (const std::string& g : generators) {
    r.generators.push_back({g, 100, 0, {}, 0, 0});
    r.generator_timing.push_back({});
  }
  for (const std::string& k : kernels)
    for (const std::string& g : generators) {
      const RowCounts c = counts(k, g);
      ResultRow row{k, g, {}, c.ns_per_pair * double(c.pairs) / 1e9};
      row.counts.cases = 100;
      row.counts.pairs = c.pairs;
      row.counts.false_negatives = c.false_negatives;
      row.counts.false_positives = c.false_positives;
      row.counts.cracks = c.cracks;
      row.counts.single_hit_violations = c.single_hit_violations;
      row.counts.pairs_outside_premise = c.pairs_outside_premise;
      row.counts.false_negatives_outside_premise = c.false_negatives_outside_premise;
      row.counts.cracks_outside_premise = c.cracks_outside_premise;
      r.rows.push_back(row);
    }
  r.gate_kernels = gate;
  r.gate_premise = gate_premise_from(premise).value();
  r.gate_double_hits = gate_double_hits;
  r.gate_failed = failed_gates(r);
  return report_to_json(r);
}

struct SceneRowSpec {
  std::string kernel, traversal, effect = "interior_visibility";
  std::uint64_t rays = 1000, leaks = 0;
};

inline nlohmann::json scene_doc(const std::string& scene, const std::vector<SceneRowSpec>& rows,
                                const std::vector<std::string>& gate) {
  SceneResult r;
  r.scene = scene;
  r.triangles = 40000;
  r.seed = 1;
  r.build = test_build();
  for (const SceneRowSpec& spec : rows) {
    SceneRow row;
    row.kernel = spec.kernel;
    row.traversal = spec.traversal;
    row.scene = scene;
    row.effect = spec.effect;
    row.rays = spec.rays;
    row.leaks = spec.leaks;
    row.seconds = 1e-3 * double(spec.rays) / 1e3;  // 1M rays per second
    r.rows.push_back(row);
  }
  r.gate = gate;
  r.gate_failed = failed_scene_gates(r);
  return scene_report_to_json(r);
}

// A ledger of claims with the given ids and statuses ("proved", "holds", "refuted", "measured").
inline Ledger claims_ledger(const std::vector<std::pair<std::string, std::string>>& id_status, bool kernel_depends) {
  Ledger l;
  l.cases = 50;
  l.seed = 1;
  l.build = test_build();
  for (const auto& [id, status] : id_status) {
    Claim c;
    c.id = id;
    c.section = "3.1";
    c.claim = "a claim";
    c.method = "a method";
    c.status = claim_status_from(status).value();
    c.result = "0 counterexamples";
    c.kernel_depends = kernel_depends;
    l.claims.push_back(std::move(c));
  }
  return l;
}

inline nlohmann::json claims_doc(const std::vector<std::pair<std::string, std::string>>& id_status, bool kernel_depends) {
  return ledger_to_json(claims_ledger(id_status, kernel_depends));
}

}  // namespace wtcheck::testing
