#include "reports/report_markdown.h"

#include <fmt/format.h>

#include "reports/category_names.h"

namespace wtcheck {
namespace {

constexpr const char* kColumns[] = {"pairs",     "FN",         "FP",        "cracks",    "out_prem",
                                    "FN_out",    "FP_out",     "crack_out", "double",    "bnd_miss",
                                    "bnd_hit",   "fallback",   "nonfinite", "t_ulps_max", "metamorph",
                                    "sign_viol", "ns/pair"};

std::vector<std::string> cells(const ResultRow& row) {
  const Counts& c = row.counts;
  return {fmt::format("{}", c.pairs),           fmt::format("{}", c.false_negatives),
          fmt::format("{}", c.false_positives), fmt::format("{}", c.cracks),
          fmt::format("{}", c.pairs_outside_premise), fmt::format("{}", c.false_negatives_outside_premise),
          fmt::format("{}", c.false_positives_outside_premise), fmt::format("{}", c.cracks_outside_premise),
          fmt::format("{}", c.double_hits),     fmt::format("{}", c.boundary_misses),
          fmt::format("{}", c.boundary_hits),   fmt::format("{}", c.fallbacks),
          fmt::format("{}", c.nonfinite_results), fmt::format("{}", c.t_error_ulps_max),
          fmt::format("{}", c.metamorphic_violations),
          c.sign_checked_pairs ? fmt::format("{}", c.sign_violations()) : std::string("-"),
          fmt::format("{:.1f}", row.ns_per_pair())};
}

std::string gate_line(const CampaignResult& r) {
  if (r.gate_kernels.empty()) return "gate: none";
  const char* premise = r.gate_premise == GatePremise::paper ? "; inside the paper's premise only" : "";
  if (r.gate_passed()) return fmt::format("gate: PASSED ({}{})", fmt::join(r.gate_kernels, ", "), premise);
  return fmt::format("gate: FAILED, false negatives or cracks{} in: {}", premise, fmt::join(r.gate_failed, ", "));
}

}  // namespace

std::string summary_table(const CampaignResult& r) {
  std::string out = fmt::format("{:<24} {:<12}", "kernel", "generator");
  for (const char* c : kColumns) out += fmt::format(" {:>10}", c);
  out += "\n";
  for (const ResultRow& row : r.rows) {
    out += fmt::format("{:<24} {:<12}", row.kernel, row.generator);
    for (const std::string& c : cells(row)) out += fmt::format(" {:>10}", c);
    out += "\n";
  }
  out += "generation share of campaign time:";
  for (std::size_t k = 0; k < r.generators.size() && k < r.generator_timing.size(); ++k)
    out += fmt::format(" {} {:.1f}%", r.generators[k].generator, 100.0 * r.generator_timing[k].generation_fraction());
  out += "\n";
  out += fmt::format("oracle: {:.1f} ns/pair, {} pairs, exact path {}, exact t {}; wall {:.1f} s\n",
                     r.oracle_ns_per_pair(), r.oracle_pairs, r.oracle_exact_path, r.oracle_exact_t,
                     r.wall_seconds);
  out += gate_line(r) + "\n";
  return out;
}

std::string report_markdown(const CampaignResult& r) {
  std::string md = "# wtcheck campaign\n\n";
  md += fmt::format("seed {}, {} cases per generator, {} threads, {:.1f} s; build: {} `{}`\n\n", r.seed,
                    r.cases_per_generator, r.threads, r.wall_seconds, r.build.compiler, r.build.flags);
  md += fmt::format("**{}**\n\n", gate_line(r));
  md += "| kernel | generator |";
  for (const char* c : kColumns) md += fmt::format(" {} |", c);
  md += "\n|---|---|";
  for (std::size_t i = 0; i < std::size(kColumns); ++i) md += "---:|";
  md += "\n";
  for (const ResultRow& row : r.rows) {
    md += fmt::format("| {} | {} |", row.kernel, row.generator);
    for (const std::string& c : cells(row)) md += fmt::format(" {} |", c);
    md += "\n";
  }
  md += "\nFN: false negatives, FP: false positives (outside the tolerance band); bnd_miss / bnd_hit: "
        "disagreements inside the band (tolerated). out_prem: pairs outside the paper's premise (their float "
        "computation underflows or overflows); FN_out, FP_out, crack_out: the failures among FN, FP, cracks that "
        "lie there (docs/band.md). Backface-culling kernels are expected to hit front faces only.\n\n";
  md += "## What the oracle saw\n\n| generator | generation share | pairs | in band | outside premise |";
  for (const char* n : kCategoryNames) md += fmt::format(" {} |", n);
  md += "\n|---|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < std::size(kCategoryNames); ++i) md += "---:|";
  md += "\n";
  for (std::size_t k = 0; k < r.generators.size(); ++k) {
    const GeneratorSummary& g = r.generators[k];
    const double share = k < r.generator_timing.size() ? r.generator_timing[k].generation_fraction() : 0.0;
    md += fmt::format("| {} | {:.1f}% | {} | {} | {} |", g.generator, 100.0 * share, g.pairs, g.in_band,
                      g.outside_premise);
    for (std::uint64_t c : g.categories) md += fmt::format(" {} |", c);
    md += "\n";
  }
  md += fmt::format("\nOracle: {:.1f} ns per pair; {} of {} pairs took the exact-rational path.\n",
                    r.oracle_ns_per_pair(), r.oracle_exact_path, r.oracle_pairs);
  if (!r.failures.empty()) {
    md += "\n## Saved failures (replay with `wtcheck replay FILE`)\n\n";
    for (const FailureRecord& f : r.failures)
      md += fmt::format("- {} {} ({} #{}): `{}`{}\n", f.kernel, f.verdict, f.generator, f.index, f.file,
                        f.shrunk_file.empty() ? "" : fmt::format(", shrunk: `{}`", f.shrunk_file));
  }
  return md;
}

}  // namespace wtcheck
