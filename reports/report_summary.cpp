#include "reports/report_summary.h"

#include "reports/claims_report.h"

#include <algorithm>

#include <fmt/format.h>

#include "reports/text_format.h"

namespace wtcheck {

using nlohmann::json;

namespace {

std::uint64_t u(const json& row, const char* key) { return row.at(key).get<std::uint64_t>(); }

std::vector<std::string> first_appearance(const json& report, const char* key) {
  std::vector<std::string> out;
  for (const json& row : report.at("results")) {
    std::string name = row.at(key).get<std::string>();
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(std::move(name));
  }
  return out;
}

}  // namespace

GatePremise gate_premise_of(const json& report) {
  return gate_premise_from(report.at("gate").at("premise").get<std::string>()).value_or(GatePremise::all);
}

GateRule gate_rule_of(const json& report) {
  return {gate_premise_of(report), report.at("gate").at("double_hits").get<bool>()};
}

GatedFailures row_gated_failures(const json& row, const GateRule& rule) {
  Counts c;
  c.false_negatives = u(row, "false_negatives");
  c.cracks = u(row, "cracks");
  c.false_negatives_outside_premise = u(row, "false_negatives_outside_premise");
  c.cracks_outside_premise = u(row, "cracks_outside_premise");
  c.single_hit_violations = u(row, "single_hit_violations");
  return gated_failures(c, rule);
}

std::string premise_note(GatePremise premise) {
  return premise == GatePremise::paper ? "inside the paper's premise only (--premise paper)" : "";
}

double per_million(std::uint64_t failures, std::uint64_t pairs) {
  return pairs ? 1e6 * double(failures) / double(pairs) : 0.0;
}

std::vector<std::string> campaign_kernels(const json& report) { return first_appearance(report, "kernel"); }
std::vector<std::string> campaign_generators(const json& report) { return first_appearance(report, "generator"); }

const json* find_result(const json& report, const std::string& kernel, const std::string& generator) {
  for (const json& row : report.at("results"))
    if (row.at("kernel") == kernel && row.at("generator") == generator) return &row;
  return nullptr;
}

bool is_gated(const json& report, const std::string& name) {
  const json& g = report.at("gate").at("kernels");
  return std::find(g.begin(), g.end(), json(name)) != g.end();
}

std::vector<KernelTotals> campaign_totals(const json& report) {
  std::vector<KernelTotals> out;
  const GateRule rule = gate_rule_of(report);
  for (const std::string& k : campaign_kernels(report)) {
    KernelTotals t;
    t.kernel = k;
    t.gated = is_gated(report, k);
    for (const json& row : report.at("results")) {
      if (row.at("kernel") != k) continue;
      const std::uint64_t pairs = u(row, "pairs");
      t.pairs += pairs;
      t.false_negatives += u(row, "false_negatives");
      t.cracks += u(row, "cracks");
      t.false_negatives_outside_premise += u(row, "false_negatives_outside_premise");
      t.cracks_outside_premise += u(row, "cracks_outside_premise");
      t.false_positives += u(row, "false_positives");
      t.double_hits += u(row, "double_hits");
      t.ns_sum += row.at("ns_per_pair").get<double>() * double(pairs);
      t.single_hit_violations += u(row, "single_hit_violations");
      const GatedFailures g = row_gated_failures(row, rule);
      t.gated_counts.false_negatives += g.false_negatives;
      t.gated_counts.cracks += g.cracks;
      t.gated_counts.single_hit_violations += g.single_hit_violations;
      const double rate = per_million(g.total(), pairs);
      if (rate > t.worst_per_million) {
        t.worst_per_million = rate;
        t.worst_generator = row.at("generator").get<std::string>();
      }
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<SceneGate> scene_gates(const json& report) {
  std::vector<SceneGate> out;
  for (const json& name : report.at("gate").at("kernels")) {
    SceneGate g;
    g.name = name.get<std::string>();
    for (const json& row : report.at("results")) {
      if (row.at("kernel").get<std::string>() + "+" + row.at("traversal").get<std::string>() != g.name) continue;
      g.rays += u(row, "rays");
      g.leaks += u(row, "leaks");
      g.effect_leaks.push_back(fmt::format("{}: {} leaks in {} rays", row.at("effect").get<std::string>(),
                                           group_digits(u(row, "leaks")), group_digits(u(row, "rays"))));
    }
    out.push_back(std::move(g));
  }
  return out;
}

Verdict overall_verdict(const ReportInputs& in) {
  Verdict v;
  for (const ReportDoc& d : in.campaigns) {
    const std::string note = premise_note(gate_premise_of(d.json));
    for (const KernelTotals& t : campaign_totals(d.json)) {
      if (!t.gated) continue;
      v.gated = true;
      if (t.failures() > 0)
        v.failures.push_back(fmt::format("{} in {}: {} false negatives + {} cracks{} in {} pairs{}", t.kernel, d.source,
                                         group_digits(t.gated_counts.false_negatives), group_digits(t.gated_counts.cracks),
                                         gate_rule_of(d.json).double_hits
                                             ? " + " + group_digits(t.gated_counts.single_hit_violations) +
                                                   " single-hit violations"
                                             : "",
                                         group_digits(t.pairs), note.empty() ? "" : ", " + note));
    }
  }
  // A run that stopped early proves nothing about the rays it did not judge.
  for (const auto* docs : {&in.scenes, &in.peers})
    for (const ReportDoc& d : *docs)
      if (auto it = d.json.find("interrupted"); it != d.json.end() && it->is_string()) {
        v.gated = true;
        v.failures.push_back(fmt::format("{} was interrupted: {}", d.source, it->get<std::string>()));
      }
  for (const ReportDoc& d : in.scenes) {
    for (const SceneGate& g : scene_gates(d.json)) {
      v.gated = true;
      if (g.leaks > 0)
        v.failures.push_back(fmt::format("{} in {}: {} leaks in {} rays", g.name, d.source, group_digits(g.leaks),
                                         group_digits(g.rays)));
    }
  }
  for (const ReportDoc& d : in.claims) {
    for (const json& c : d.json.at("claims")) {
      if (!c.at("kernel_depends").get<bool>()) continue;
      v.gated = true;
      if (breaks_guarantee(c))
        v.failures.push_back(fmt::format("claim {} in {} is refuted in the form the watertight kernel's guarantee "
                                         "needs",
                                         c.at("id").get<std::string>(), d.source));
    }
  }
  return v;
}

}  // namespace wtcheck
