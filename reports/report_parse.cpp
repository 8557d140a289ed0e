#include "reports/report_parse.h"

#include "io/input_error.h"
#include "reports/build_json.h"
#include "reports/json_fields.h"
#include "reports/category_names.h"
#include "reports/report_json.h"

namespace wtcheck {
namespace {

using nlohmann::json;

using Reader = JsonFields;

Counts read_counts(const Reader& r, const json& row, const std::string& w) {
  Counts c;
  c.cases = r.count(row, "cases", w);
  c.pairs = r.count(row, "pairs", w);
  c.false_negatives = r.count(row, "false_negatives", w);
  c.false_positives = r.count(row, "false_positives", w);
  c.cracks = r.count(row, "cracks", w);
  c.double_hits = r.count(row, "double_hits", w);
  const json& places = r.field(row, "double_hits_by_place", w);
  const std::string wp = w + ".double_hits_by_place";
  c.double_hits_inner_edge = r.count(places, "inner_edge", wp);
  c.double_hits_silhouette_edge = r.count(places, "silhouette_edge", wp);
  c.double_hits_inner_vertex = r.count(places, "inner_vertex", wp);
  c.double_hits_boundary_vertex = r.count(places, "boundary_vertex", wp);
  c.single_hit_violations = r.count(row, "single_hit_violations", w);
  c.boundary_misses = r.count(row, "boundary_misses", w);
  c.boundary_hits = r.count(row, "boundary_hits", w);
  // Of each count, the part outside the paper's premise: no larger than the count itself.
  const auto part = [&](const char* key, const char* whole, std::uint64_t whole_count) {
    const std::uint64_t n = r.count(row, key, w);
    if (n > whole_count)
      throw InputError(r.file(), JsonFields::path(w, key),
                       std::to_string(n) + " is larger than " + whole + " (" + std::to_string(whole_count) + ")");
    return n;
  };
  c.pairs_outside_premise = part("pairs_outside_premise", "pairs", c.pairs);
  c.false_negatives_outside_premise = part("false_negatives_outside_premise", "false_negatives", c.false_negatives);
  c.false_positives_outside_premise = part("false_positives_outside_premise", "false_positives", c.false_positives);
  c.cracks_outside_premise = part("cracks_outside_premise", "cracks", c.cracks);
  c.fallbacks = r.count(row, "fallbacks", w);
  c.nonfinite_results = r.count(row, "nonfinite_results", w);
  c.t_error_ulps_max = r.count(row, "t_error_ulps_max", w);
  c.metamorphic_violations = r.count(row, "metamorphic_violations", w);
  c.metamorphic_outside_band = r.count(row, "metamorphic_outside_band", w);
  const json& rel = r.field(row, "metamorphic_by_relation", w);
  const char* names[4] = {"cyclic", "winding", "scale", "relabel"};
  for (int i = 0; i < 4; ++i) c.metamorphic_by_relation[i] = r.count(rel, names[i], w + ".metamorphic_by_relation");
  c.sign_checked_pairs = r.count(row, "sign_checked_pairs", w);
  if (c.sign_checked_pairs) {
    const json& s = r.field(row, "sign_by_kind", w);
    const std::string ws = w + ".sign_by_kind";
    c.sign.conservative = r.count(s, "conservative", ws);
    c.sign.anticommutative = r.count(s, "anticommutative", ws);
    c.sign.shared_sign_mismatch = r.count(s, "shared_sign_mismatch", ws);
    c.sign.fallback_wide = r.count(s, "fallback_wide", ws);
    c.sign.fallback_cast = r.count_or_null(row, "fallback_sign_lost", w);
  }
  return c;
}

}  // namespace

CampaignResult report_from_json(const json& j, const std::string& file) {
  const Reader r(file);
  r.expect_format(j, kReportFormat);
  CampaignResult res;
  res.seed = r.count(j, "seed", "", UINT64_MAX);
  res.threads = unsigned(r.count(j, "threads", "", UINT32_MAX));
  res.cases_per_generator = r.count(j, "cases_per_generator", "", kMaxCasesPerGenerator);
  res.max_failures = unsigned(r.count(j, "max_failures", "", kMaxSavedFailures));
  const json& sh = r.field(j, "shard", "");
  res.shard = {r.count(sh, "index", "shard"), r.count(sh, "count", "shard", kMaxShards), r.count(sh, "case_begin", "shard"),
               r.count(sh, "case_end", "shard")};
  if (res.shard.count == 0 || res.shard.index >= res.shard.count)
    throw InputError(file, "shard", "index must be below count (and count at least 1)");
  const json& pr = r.field(j, "progress", "");
  res.progress = {r.count(pr, "chunk_size", "progress"), r.count(pr, "chunks_begin", "progress"),
                  r.count(pr, "chunks_end", "progress"), r.count(pr, "chunks_total", "progress")};
  if (res.progress.begin > res.progress.end || res.progress.end > res.progress.total)
    throw InputError(file, "progress", "chunks_begin <= chunks_end <= chunks_total does not hold");
  if (r.flag(j, "partial", "") != res.progress.partial())
    throw InputError(file, "partial", "disagrees with progress");
  res.wall_seconds = r.number(j, "wall_seconds", "");
  res.oracle_seconds = r.number(j, "oracle_seconds", "");
  const json& orc = r.field(j, "oracle", "");
  res.oracle_pairs = r.count(orc, "pairs", "oracle");
  res.oracle_exact_path = r.count(orc, "exact_path", "oracle");
  res.oracle_exact_t = r.count(orc, "exact_t", "oracle");
  res.build = build_from_json(r, j);
  const json& ks = r.array(j, "kernels", "");
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const std::string w = "kernels[" + std::to_string(i) + "]";
    KernelMeta k{r.text(ks[i], "name", w), r.flag(ks[i], "culls_backfaces", w), r.text(ks[i], "flags", w),
                 r.text(ks[i], "source", w)};
    if (k.flags == res.build.flags) k.flags.clear();  // written as the build's when empty
    res.kernels.push_back(k);
  }
  const json& gs = r.array(j, "generators", "");
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const std::string w = "generators[" + std::to_string(i) + "]";
    GeneratorSummary g;
    g.generator = r.text(gs[i], "generator", w);
    g.cases = r.count(gs[i], "cases", w);
    g.pairs = r.count(gs[i], "pairs", w);
    g.in_band = r.count(gs[i], "in_band", w);
    g.outside_premise = r.count(gs[i], "outside_premise", w, g.pairs);
    const json& cats = r.field(gs[i], "oracle_categories", w);
    for (int c = 0; c < 7; ++c) g.categories[c] = r.count(cats, kCategoryNames[c], w + ".oracle_categories");
    res.generators.push_back(g);
    const json& s = r.field(gs[i], "seconds", w);
    res.generator_timing.push_back({r.number(s, "generation", w + ".seconds"), r.number(s, "oracle", w + ".seconds"),
                                    r.number(s, "total", w + ".seconds")});
  }
  const json& rows = r.array(j, "results", "");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string w = "results[" + std::to_string(i) + "]";
    res.rows.push_back({r.text(rows[i], "kernel", w), r.text(rows[i], "generator", w), read_counts(r, rows[i], w),
                        r.number(rows[i], "kernel_seconds", w)});
  }
  const json& fs = r.array(j, "failures", "");
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const std::string w = "failures[" + std::to_string(i) + "]";
    res.failures.push_back({r.text(fs[i], "kernel", w), r.text(fs[i], "verdict", w), r.text(fs[i], "generator", w),
                            r.count(fs[i], "index", w), r.text(fs[i], "file", w), r.text(fs[i], "shrunk_file", w)});
  }
  const json& gate = r.field(j, "gate", "");
  res.gate_kernels = r.names(gate, "kernels", "gate");
  const std::string premise_text = r.text(gate, "premise", "gate");
  const std::optional<GatePremise> premise = gate_premise_from(premise_text);
  if (!premise) throw InputError(file, "gate.premise", "expected \"all\" or \"paper\", got " + quote_input(premise_text));
  res.gate_premise = *premise;
  res.gate_double_hits = r.flag(gate, "double_hits", "gate");
  res.gate_failed = r.names(gate, "failed", "gate");
  return res;
}

}  // namespace wtcheck
