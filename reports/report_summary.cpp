#include "reports/report_summary.h"

#include <algorithm>

#include <fmt/format.h>

#include "reports/text_format.h"

namespace wtcheck {

namespace {

template <class Name>
std::vector<std::string> first_appearance(const std::vector<ResultRow>& rows, Name name) {
  std::vector<std::string> out;
  for (const ResultRow& row : rows)
    if (std::find(out.begin(), out.end(), name(row)) == out.end()) out.push_back(name(row));
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string premise_note(GatePremise premise) {
  return premise == GatePremise::paper ? "inside the paper's premise only (--premise paper)" : "";
}

double per_million(std::uint64_t failures, std::uint64_t pairs) {
  return pairs ? 1e6 * double(failures) / double(pairs) : 0.0;
}

std::vector<std::string> campaign_kernels(const CampaignResult& report) {
  return first_appearance(report.rows, [](const ResultRow& r) { return r.kernel; });
}
std::vector<std::string> campaign_generators(const CampaignResult& report) {
  return first_appearance(report.rows, [](const ResultRow& r) { return r.generator; });
}

const ResultRow* find_result(const CampaignResult& report, const std::string& kernel, const std::string& generator) {
  for (const ResultRow& row : report.rows)
    if (row.kernel == kernel && row.generator == generator) return &row;
  return nullptr;
}

bool is_gated(const CampaignResult& report, const std::string& kernel) { return contains(report.gate_kernels, kernel); }
bool is_gated(const SceneResult& report, const std::string& name) { return contains(report.gate, name); }

std::vector<KernelTotals> campaign_totals(const CampaignResult& report) {
  std::vector<KernelTotals> out;
  const GateRule rule = report.gate_rule();
  for (const std::string& k : campaign_kernels(report)) {
    KernelTotals t;
    t.kernel = k;
    t.gated = is_gated(report, k);
    for (const ResultRow& row : report.rows) {
      if (row.kernel != k) continue;
      const Counts& c = row.counts;
      t.pairs += c.pairs;
      t.false_negatives += c.false_negatives;
      t.cracks += c.cracks;
      t.false_negatives_outside_premise += c.false_negatives_outside_premise;
      t.cracks_outside_premise += c.cracks_outside_premise;
      t.false_positives += c.false_positives;
      t.double_hits += c.double_hits;
      t.ns_sum += row.ns_per_pair() * double(c.pairs);
      t.single_hit_violations += c.single_hit_violations;
      const GatedFailures g = gated_failures(c, rule);
      t.gated_counts.false_negatives += g.false_negatives;
      t.gated_counts.cracks += g.cracks;
      t.gated_counts.single_hit_violations += g.single_hit_violations;
      const double rate = per_million(g.total(), c.pairs);
      if (rate > t.worst_per_million) {
        t.worst_per_million = rate;
        t.worst_generator = row.generator;
      }
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<SceneGate> scene_gates(const SceneResult& report) {
  std::vector<SceneGate> out;
  for (const std::string& name : report.gate) {
    SceneGate g;
    g.name = name;
    for (const SceneRow& row : report.rows) {
      if (tracer_name(row) != g.name) continue;
      g.rays += row.rays;
      g.leaks += row.leaks;
      g.effect_leaks.push_back(
          fmt::format("{}: {} leaks in {} rays", row.effect, group_digits(row.leaks), group_digits(row.rays)));
    }
    out.push_back(std::move(g));
  }
  return out;
}

Verdict overall_verdict(const ReportInputs& in) {
  Verdict v;
  for (const ReportDoc<CampaignResult>& d : in.campaigns) {
    const std::string note = premise_note(d.data.gate_premise);
    for (const KernelTotals& t : campaign_totals(d.data)) {
      if (!t.gated) continue;
      v.gated = true;
      if (t.failures() > 0)
        v.failures.push_back(fmt::format("{} in {}: {} false negatives + {} cracks{} in {} pairs{}", t.kernel, d.source,
                                         group_digits(t.gated_counts.false_negatives), group_digits(t.gated_counts.cracks),
                                         d.data.gate_double_hits
                                             ? " + " + group_digits(t.gated_counts.single_hit_violations) +
                                                   " single-hit violations"
                                             : "",
                                         group_digits(t.pairs), note.empty() ? "" : ", " + note));
    }
  }
  // A run that stopped early proves nothing about the rays it did not judge.
  const auto interrupted = [&](const std::string& source, const std::string& why) {
    if (why.empty()) return;
    v.gated = true;
    v.failures.push_back(fmt::format("{} was interrupted: {}", source, why));
  };
  for (const ReportDoc<SceneResult>& d : in.scenes) interrupted(d.source, d.data.interrupted);
  for (const ReportDoc<PeersResult>& d : in.peers) interrupted(d.source, d.data.interrupted);
  for (const ReportDoc<SceneResult>& d : in.scenes) {
    for (const SceneGate& g : scene_gates(d.data)) {
      v.gated = true;
      if (g.leaks > 0)
        v.failures.push_back(fmt::format("{} in {}: {} leaks in {} rays", g.name, d.source, group_digits(g.leaks),
                                         group_digits(g.rays)));
    }
  }
  for (const ReportDoc<Ledger>& d : in.claims) {
    for (const Claim& c : d.data.claims) {
      if (!c.kernel_depends) continue;
      v.gated = true;
      if (breaks_guarantee(c))
        v.failures.push_back(fmt::format("claim {} in {} is refuted in the form the watertight kernel's guarantee "
                                         "needs",
                                         c.id, d.source));
    }
  }
  return v;
}

}  // namespace wtcheck
