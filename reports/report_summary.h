// What report.md, report.html and junit.xml compute from the reports (see
// report_inputs.h): per-kernel totals of a campaign, the gated outcomes of campaigns and
// scenes, and the overall verdict. Gated failures are counted here once, for all three.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "campaign/results.h"
#include "reports/report_inputs.h"

namespace wtcheck {

// How a gate's premise reads in a report: "" for all failures.
std::string premise_note(GatePremise premise);
// Failures per million pairs (0 when pairs is 0).
double per_million(std::uint64_t failures, std::uint64_t pairs);

// Names in order of first appearance in the rows.
std::vector<std::string> campaign_kernels(const CampaignResult& report);
std::vector<std::string> campaign_generators(const CampaignResult& report);
const ResultRow* find_result(const CampaignResult& report, const std::string& kernel, const std::string& generator);
bool is_gated(const CampaignResult& report, const std::string& kernel);  // in the gate's kernels
bool is_gated(const SceneResult& report, const std::string& name);       // name: kernel+traversal

// One kernel over all generators of a campaign.
struct KernelTotals {
  std::string kernel;
  bool gated = false;
  std::uint64_t pairs = 0, false_negatives = 0, cracks = 0, false_positives = 0, double_hits = 0;
  std::uint64_t single_hit_violations = 0;
  std::uint64_t false_negatives_outside_premise = 0, cracks_outside_premise = 0;
  GatedFailures gated_counts;  // what the gate counts under the report's premise
  double ns_sum = 0;  // sum of ns_per_pair * pairs
  std::string worst_generator;  // highest gated failures per million pairs; empty if none
  double worst_per_million = 0;
  std::uint64_t failures() const { return gated_counts.total(); }
  double ns_per_pair() const { return pairs ? ns_sum / double(pairs) : 0.0; }
};
std::vector<KernelTotals> campaign_totals(const CampaignResult& report);

// A gated kernel+traversal of a scene report over all its effects.
struct SceneGate {
  std::string name;  // kernel+traversal
  std::uint64_t rays = 0, leaks = 0;
  std::vector<std::string> effect_leaks;  // "interior_visibility: 3 of 1000 rays", per row
};
std::vector<SceneGate> scene_gates(const SceneResult& report);

// Across all inputs: what the commands that wrote them would have exited with.
struct Verdict {
  bool gated = false;                  // some input has a gate (or kernel-dependent claims)
  std::vector<std::string> failures;   // one line per failed gate, with counts
  bool passed() const { return failures.empty(); }
};
Verdict overall_verdict(const ReportInputs& in);

}  // namespace wtcheck
