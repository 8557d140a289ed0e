#include "reports/report_json.h"

#include "reports/build_json.h"
#include "reports/category_names.h"

namespace wtcheck {

using nlohmann::json;

json report_to_json(const CampaignResult& r) {
  json rows = json::array();
  for (const ResultRow& row : r.rows) {
    const Counts& c = row.counts;
    rows.push_back({{"kernel", row.kernel},
                    {"generator", row.generator},
                    {"cases", c.cases},
                    {"pairs", c.pairs},
                    {"false_negatives", c.false_negatives},
                    {"false_positives", c.false_positives},
                    {"cracks", c.cracks},
                    {"double_hits", c.double_hits},
                    {"double_hits_by_place", {{"inner_edge", c.double_hits_inner_edge},
                                              {"silhouette_edge", c.double_hits_silhouette_edge},
                                              {"inner_vertex", c.double_hits_inner_vertex},
                                              {"boundary_vertex", c.double_hits_boundary_vertex}}},
                    {"single_hit_violations", c.single_hit_violations},
                    {"boundary_misses", c.boundary_misses},
                    {"boundary_hits", c.boundary_hits},
                    {"pairs_outside_premise", c.pairs_outside_premise},
                    {"false_negatives_outside_premise", c.false_negatives_outside_premise},
                    {"false_positives_outside_premise", c.false_positives_outside_premise},
                    {"cracks_outside_premise", c.cracks_outside_premise},
                    {"fallbacks", c.fallbacks},
                    {"nonfinite_results", c.nonfinite_results},
                    {"t_error_ulps_max", c.t_error_ulps_max},
                    {"metamorphic_violations", c.metamorphic_violations},
                    {"metamorphic_outside_band", c.metamorphic_outside_band},
                    {"metamorphic_by_relation", {{"cyclic", c.metamorphic_by_relation[0]},
                                                 {"winding", c.metamorphic_by_relation[1]},
                                                 {"scale", c.metamorphic_by_relation[2]},
                                                 {"relabel", c.metamorphic_by_relation[3]}}},
                    {"sign_checked_pairs", c.sign_checked_pairs},
                    {"sign_violations", c.sign_checked_pairs ? json(c.sign_violations()) : json(nullptr)},
                    {"sign_by_kind", c.sign_checked_pairs
                                         ? json{{"conservative", c.sign.conservative},
                                                {"anticommutative", c.sign.anticommutative},
                                                {"shared_sign_mismatch", c.sign.shared_sign_mismatch},
                                                {"fallback_wide", c.sign.fallback_wide}}
                                         : json(nullptr)},
                    {"fallback_sign_lost", c.sign_checked_pairs ? json(c.sign.fallback_cast) : json(nullptr)},
                    {"ns_per_pair", row.ns_per_pair()},
                    {"kernel_seconds", row.kernel_seconds}});
  }
  json gens = json::array();
  for (std::size_t k = 0; k < r.generators.size(); ++k) {
    const GeneratorSummary& g = r.generators[k];
    const GeneratorTiming tm = k < r.generator_timing.size() ? r.generator_timing[k] : GeneratorTiming{};
    json cats = json::object();
    for (std::size_t i = 0; i < g.categories.size(); ++i) cats[kCategoryNames[i]] = g.categories[i];
    gens.push_back({{"generator", g.generator},
                    {"cases", g.cases},
                    {"pairs", g.pairs},
                    {"oracle_categories", cats},
                    {"in_band", g.in_band},
                    {"outside_premise", g.outside_premise},
                    {"generation_fraction", tm.generation_fraction()},
                    {"oracle_ns_per_pair", g.pairs ? 1e9 * tm.oracle_seconds / double(g.pairs) : 0.0},
                    {"seconds", {{"generation", tm.generation_seconds}, {"oracle", tm.oracle_seconds},
                                 {"total", tm.total_seconds}}}});
  }
  json kernels = json::array();
  for (const KernelMeta& k : r.kernels)
    kernels.push_back({{"name", k.name},
                       {"culls_backfaces", k.culls_backfaces},
                       {"flags", k.flags.empty() ? r.build.flags : k.flags},
                       {"source", k.source}});
  json failures = json::array();
  for (const FailureRecord& f : r.failures)
    failures.push_back({{"kernel", f.kernel},
                        {"verdict", f.verdict},
                        {"generator", f.generator},
                        {"index", f.index},
                        {"file", f.file},
                        {"shrunk_file", f.shrunk_file}});
  return {{"format", kReportFormat},
          {"version", r.build.version},
          {"seed", r.seed},
          {"build", build_to_json(r.build)},
          {"threads", r.threads},
          {"cases_per_generator", r.cases_per_generator},
          {"shard", {{"index", r.shard.index}, {"count", r.shard.count}, {"case_begin", r.shard.case_begin},
                     {"case_end", r.shard.case_end}}},
          {"max_failures", r.max_failures},
          {"partial", r.progress.partial()},
          {"progress", {{"chunk_size", r.progress.size}, {"chunks_begin", r.progress.begin},
                        {"chunks_end", r.progress.end}, {"chunks_total", r.progress.total}}},
          {"wall_seconds", r.wall_seconds},
          {"oracle_ns_per_pair", r.oracle_ns_per_pair()},
          {"oracle_seconds", r.oracle_seconds},
          {"oracle", {{"pairs", r.oracle_pairs}, {"exact_path", r.oracle_exact_path},
                      {"exact_t", r.oracle_exact_t}}},
          {"kernels", kernels},
          {"generators", gens},
          {"results", rows},
          {"failures", failures},
          {"gate", {{"kernels", r.gate_kernels}, {"premise", to_string(r.gate_premise)},
                    {"double_hits", r.gate_double_hits},
                    {"passed", r.gate_passed()}, {"failed", r.gate_failed}}}};
}

}  // namespace wtcheck
