#include "bench/cost_report.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "bench/bench_names.h"
#include "bench/bench_setup.h"

namespace wtcheck::bench {
namespace {

using nlohmann::json;

// The speed targets cost.md judges: watertight per pair against moller_trumbore, the oracle against CGAL.
constexpr double kWatertightTarget = 1.05;   // at most this many times moller_trumbore per pair
constexpr double kOracleTarget = 8.0;        // at least this many times faster than CGAL's do_intersect
constexpr double kOracleRandomTarget = 2.0;  // ... and at least this many times on `random` alone

std::string context_string(const json& ctx, const char* key) {
  if (!ctx.contains(key)) return "?";
  const json& v = ctx.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::optional<double> geomean(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  double s = 0.0;
  for (double x : v) {
    if (!(x > 0)) return std::nullopt;
    s += std::log(x);
  }
  return std::exp(s / double(v.size()));
}

std::string ratio(std::optional<double> r) { return r ? fmt::format("{:.2f}x", *r) : std::string("n/a"); }

class Lookup {
 public:
  explicit Lookup(const json& bench) : m_(measurements(bench)) {}
  const Measurement* find(const std::string& name) const {
    const auto it = m_.find(name);
    return it == m_.end() || it->second.items_per_second <= 0 ? nullptr : &it->second;
  }
  // Time per item of a over b: medians, or (fastest) the fastest repetitions.
  std::optional<double> time_ratio(const std::string& a, const std::string& b, bool fastest = false) const {
    const Measurement *x = find(a), *y = find(b);
    if (!x || !y) return std::nullopt;
    if (!fastest) return x->seconds_per_item() / y->seconds_per_item();
    if (x->fastest_seconds_per_item <= 0 || y->fastest_seconds_per_item <= 0) return std::nullopt;
    return x->fastest_seconds_per_item / y->fastest_seconds_per_item;
  }
  std::optional<double> ns(const std::string& name) const {
    const Measurement* x = find(name);
    return x ? std::optional<double>(1e9 * x->seconds_per_item()) : std::nullopt;
  }
  std::optional<double> counter(const std::string& name, const std::string& key) const {
    const Measurement* x = find(name);
    if (!x) return std::nullopt;
    const auto it = x->counters.find(key);
    return it == x->counters.end() ? std::nullopt : std::optional<double>(it->second);
  }
  // The largest coefficient of variation of the CPU time among benchmarks named prefix*.
  std::pair<double, std::string> max_cv(const std::string& prefix) const {
    std::pair<double, std::string> best{-1.0, ""};
    for (const auto& [name, m] : m_)
      if (name.rfind(prefix, 0) == 0 && m.cv > best.first) best = {m.cv, name};
    return best;
  }

 private:
  std::map<std::string, Measurement> m_;
};

struct Failures {
  std::uint64_t count = 0, pairs = 0;
  std::uint64_t outside = 0;  // of `count`, on pairs outside the paper's premise
  double per_million() const { return pairs ? 1e6 * double(count) / double(pairs) : 0.0; }
};

Failures campaign_failures(const CampaignResult& c, const std::string& kernel, const std::string* generator) {
  Failures f;
  for (const ResultRow& r : c.rows)
    if (r.kernel == kernel && (!generator || r.generator == *generator)) {
      const std::uint64_t all = gated_failures(r.counts, GateRule{}).total();
      f.count += all;
      f.outside += all - gated_failures(r.counts, GateRule{GatePremise::paper}).total();
      f.pairs += r.counts.pairs;
    }
  return f;
}

std::uint64_t campaign_fallbacks(const CampaignResult& c, const std::string& kernel, std::uint64_t& pairs) {
  std::uint64_t n = 0;
  pairs = 0;
  for (const ResultRow& r : c.rows)
    if (r.kernel == kernel) {
      n += r.counts.fallbacks;
      pairs += r.counts.pairs;
    }
  return n;
}

// A table row: the label, the geometric mean of the ratios (when every column has one),
// then each column's ratio, `ratio_of(column)`.
template <class RatioOf>
std::string ratio_row(const std::string& label, const std::vector<std::string>& columns, RatioOf ratio_of) {
  std::vector<double> ok;
  std::string cells;
  for (const std::string& c : columns) {
    const std::optional<double> r = ratio_of(c);
    if (r) ok.push_back(*r);
    cells += fmt::format(" {} |", ratio(r));
  }
  return fmt::format("| {} | {} |{}\n", label, ratio(ok.size() == columns.size() ? geomean(ok) : std::nullopt), cells);
}

std::string per_million_text(double v) { return v == 0 ? std::string("0") : fmt::format("{:.1f}", v); }

void header_row(std::string& md, const std::string& first, const std::vector<std::string>& cols, bool summary) {
  md += fmt::format("| {} |", first);
  if (summary) md += " geomean |";
  for (const std::string& c : cols) md += fmt::format(" {} |", c);
  md += "\n|---|";
  if (summary) md += "---:|";
  for (std::size_t i = 0; i < cols.size(); ++i) md += "---:|";
  md += "\n";
}

}  // namespace

std::map<std::string, Measurement> measurements(const json& bench) {
  std::map<std::string, Measurement> out;
  std::map<std::string, bool> have_median;
  static const std::vector<std::string> kFields = {
      "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
      "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
      "aggregate_unit", "items_per_second", "error_occurred", "error_message", "label"};
  for (const json& b : bench.value("benchmarks", json::array())) {
    const std::string name = b.value("run_name", b.value("name", std::string()));
    if (b.value("error_occurred", false)) continue;
    const std::string type = b.value("run_type", std::string("iteration"));
    const std::string agg = b.value("aggregate_name", std::string());
    if (type == "aggregate" && agg == "cv") {
      const json cv = b.value("cpu_time", json());
      out[name].cv = cv.is_number() ? cv.get<double>() : -1.0;
      continue;
    }
    if (type == "aggregate" && agg == "min") {
      // CPU time per iteration over the items of one iteration.
      const json t = b.value("cpu_time", json());
      const std::string unit = b.value("time_unit", std::string("ns"));
      const double scale = unit == "s" ? 1.0 : unit == "ms" ? 1e-3 : unit == "us" ? 1e-6 : 1e-9;
      const json items = b.contains("pairs") ? b.at("pairs") : b.value("rays", json());
      if (t.is_number() && items.is_number() && items.get<double>() > 0)
        out[name].fastest_seconds_per_item = t.get<double>() * scale / items.get<double>();
      continue;
    }
    const bool median = type == "aggregate" && agg == "median";
    if (!median && (type != "iteration" || have_median[name])) continue;
    Measurement& m = out[name];
    const json rate = b.value("items_per_second", json());
    m.items_per_second = rate.is_number() ? rate.get<double>() : 0.0;
    m.counters.clear();
    for (const auto& [key, value] : b.items())
      if (value.is_number() && std::find(kFields.begin(), kFields.end(), key) == kFields.end())
        m.counters[key] = value.get<double>();
    if (median) have_median[name] = true;
  }
  return out;
}

std::string cost_markdown(const CostInputs& in) {
  const json& ctx = in.bench->value("context", json::object());
  const Lookup L(*in.bench);
  const std::string ref = kReferenceKernel;
  const std::size_t G = in.generators.size();

  std::string md = "# What accuracy costs\n\n";
  md += fmt::format(
      "Measured by `wtcheck bench` on {} on `{}` ({} hardware threads, {} MHz, CPU scaling {}).\n"
      "Build: {} `{}` ({}; floating point `{}`), wtcheck {}; Google Benchmark library built as {}.\n\n",
      context_string(ctx, "date"), context_string(ctx, "host_name"), in.hardware_threads,
      context_string(ctx, "mhz_per_cpu"), context_string(ctx, "cpu_scaling_enabled") == "true" ? "on" : "off",
      in.build.compiler, in.build.flags, in.build.build_type, in.build.fp_flags, in.build.version,
      context_string(ctx, "library_build_type"));
  md += fmt::format(
      "Method: one process, single-threaded benchmarks, {} repetitions of at least {} s each, the repetitions of all "
      "benchmarks shuffled together (random interleaving); each figure is the median over repetitions of CPU "
      "time per item. A kernel's time per pair is one pass over all {} cases of a generator (seed {}, the "
      "campaign's cases) through the per-triangle test (per-ray set-up, then every triangle of the case), divided by "
      "the pairs; the batch path the campaign times (lane screens first) has its own section. Speeds are ratios of "
      "figures measured side by side in this run; absolute "
      "times are listed last and are noise on a shared machine. Failures are false negatives plus cracks from "
      "`run_campaign` on the same cases in the same run.\n",
      in.repetitions, in.min_time, in.cases, in.seed);
  for (const std::string& n : in.notes) md += fmt::format("{}\n", n);
  const auto [cv, cv_name] = L.max_cv("");
  if (cv >= 0) md += fmt::format("Largest coefficient of variation over repetitions: {:.1f}% (`{}`).\n", 100 * cv, cv_name);

  // Per kernel: ratios per generator and their geometric mean, from medians and (check)
  // from the fastest repetitions.
  std::map<std::string, std::vector<std::optional<double>>> ratios;
  std::map<std::string, std::optional<double>> gm, gm_fast;
  for (const std::string& k : in.kernels) {
    std::vector<double> ok, ok_fast;
    for (const std::string& g : in.generators) {
      ratios[k].push_back(L.time_ratio(kernel_bench_name(k, g), kernel_bench_name(ref, g)));
      if (ratios[k].back()) ok.push_back(*ratios[k].back());
      if (auto f = L.time_ratio(kernel_bench_name(k, g), kernel_bench_name(ref, g), true)) ok_fast.push_back(*f);
    }
    gm[k] = ok.size() == G ? geomean(ok) : std::nullopt;
    gm_fast[k] = ok_fast.size() == G ? geomean(ok_fast) : std::nullopt;
  }
  // Oracle against CGAL: speed-up = CGAL time / oracle time.
  std::vector<std::optional<double>> speedups;
  std::vector<double> ok_speedups, ok_speedups_fast;
  for (const std::string& g : in.generators) {
    speedups.push_back(L.time_ratio(cgal_bench_name(g), oracle_bench_name(g)));
    if (speedups.back()) ok_speedups.push_back(*speedups.back());
    if (auto f = L.time_ratio(cgal_bench_name(g), oracle_bench_name(g), true)) ok_speedups_fast.push_back(*f);
  }
  const std::optional<double> speedup_gm = ok_speedups.size() == G ? geomean(ok_speedups) : std::nullopt;
  const std::optional<double> speedup_gm_fast = ok_speedups_fast.size() == G ? geomean(ok_speedups_fast) : std::nullopt;

  md += "\n## Targets\n\nJudged on the medians; the same ratio from each benchmark's fastest repetition is "
        "a check against noise from other processes (it can only lower times).\n\n"
        "| target | measured (medians) | fastest repetitions | met |\n|---|---:|---:|---|\n";
  {
    const auto it = gm.find("watertight");
    if (it == gm.end() || !it->second) {
      md += fmt::format("| `watertight` at most {:.2f}x `{}` per pair | not measured in this run | | n/a |\n",
                        kWatertightTarget, ref);
    } else {
      std::size_t within = 0;
      for (const auto& r : ratios["watertight"]) within += r && *r <= kWatertightTarget;
      md += fmt::format("| `watertight` at most {:.2f}x `{}` per pair (geometric mean over {} generators) | {} "
                        "({} of {} generators within) | {} | {} |\n",
                        kWatertightTarget, ref, G, ratio(it->second), within, G, ratio(gm_fast["watertight"]),
                        *it->second <= kWatertightTarget ? "**met**" : "**not met**");
    }
    if (!speedup_gm)
      md += fmt::format("| the oracle at least {:.0f}x faster than the CGAL baseline | not measured | | n/a |\n",
                        kOracleTarget);
    else
      md += fmt::format("| the oracle at least {:.0f}x faster than `CGAL::do_intersect` per pair (geometric mean of CGAL's "
                        "time over the oracle's) | {} | {} | {} |\n",
                        kOracleTarget, ratio(speedup_gm), ratio(speedup_gm_fast),
                        *speedup_gm >= kOracleTarget ? "**met**" : "**not met**");
    // On `random` (one triangle per ray) both pay every set-up for each pair.
    const auto random = std::find(in.generators.begin(), in.generators.end(), "random");
    if (random != in.generators.end()) {
      const std::optional<double> r = speedups[std::size_t(random - in.generators.begin())];
      md += fmt::format("| the oracle at least {:.0f}x faster than `CGAL::do_intersect` per pair on `random` | {} | {} | {} |\n",
                        kOracleRandomTarget, ratio(r), ratio(L.time_ratio(cgal_bench_name("random"), oracle_bench_name("random"), true)),
                        !r ? "n/a" : *r >= kOracleRandomTarget ? "**met**" : "**not met**");
    }
  }

  // For context (not a target): the same comparison inside a traversal, where the per-ray
  // set-up is shared by every triangle the ray meets.
  if (!in.spheres.empty()) {
    std::vector<double> in_trace, in_trace_fast;
    for (const std::string& s : in.spheres) {
      const std::string a = trace_bench_name("watertight+standard", s), b = trace_bench_name(ref + "+standard", s);
      if (auto r = L.time_ratio(a, b)) in_trace.push_back(*r);
      if (auto r = L.time_ratio(a, b, true)) in_trace_fast.push_back(*r);
    }
    if (in_trace.size() == in.spheres.size())
      md += fmt::format("| (context, not a target) `watertight` time per ray over `{}`'s, both with `standard` traversal "
                        "on the spheres (geometric mean) | {} | {} | |\n",
                        ref, ratio(geomean(in_trace)),
                        ratio(in_trace_fast.size() == in.spheres.size() ? geomean(in_trace_fast) : std::nullopt));
  }

  md += fmt::format(
      "\n## Price of each guarantee\n\nTime per pair relative to `{}` (geometric mean over generators of the "
      "medians, the same from the fastest repetitions, and the median on `random`) beside the failures the campaign "
      "finds on the same cases.\n\n"
      "| kernel | time per pair vs {} | fastest repetitions | on random | false negatives + cracks | "
      "of them outside the premise | per M pairs | fallbacks per M tests |\n|---|---:|---:|---:|---:|---:|---:|---:|\n",
      ref, ref);
  const auto random_it = std::find(in.generators.begin(), in.generators.end(), std::string("random"));
  for (const std::string& k : in.kernels) {
    const Failures f = campaign_failures(*in.campaign, k, nullptr);
    std::uint64_t pairs = 0;
    const std::uint64_t fb = campaign_fallbacks(*in.campaign, k, pairs);
    const std::optional<double> on_random =
        random_it == in.generators.end() ? std::nullopt : ratios[k][std::size_t(random_it - in.generators.begin())];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", k, ratio(gm[k]), ratio(gm_fast[k]), ratio(on_random),
                      f.count, f.outside, per_million_text(f.per_million()), per_million_text(pairs ? 1e6 * double(fb) / double(pairs) : 0.0));
  }

  md += fmt::format("\n## Time per pair relative to `{}`, per generator\n\n", ref);
  header_row(md, "kernel", in.generators, true);
  for (const std::string& k : in.kernels) {
    md += fmt::format("| {} | {} |", k, ratio(gm[k]));
    for (const auto& r : ratios[k]) md += fmt::format(" {} |", ratio(r));
    md += "\n";
  }
  md += "\n## The batch path against the per-triangle test\n\n"
        "The campaign runs each kernel through its batch path: a lane screen decides four triangles at once from "
        "the cases' triangles by columns, and the per-triangle test runs only where the screen does not reject "
        "(kernels without a screen run the per-triangle test alone). The answers are the same; the speed-up is the "
        "per-triangle test's time over the batch path's, on the same cases in this run.\n\n";
  header_row(md, "kernel", in.generators, true);
  for (const std::string& k : in.kernels)
    md += ratio_row(k, in.generators, [&](const std::string& g) {
      return L.time_ratio(kernel_bench_name(k, g), kernel_batch_bench_name(k, g));
    });
  md += "\n## False negatives + cracks per million pairs, per generator\n\n";
  header_row(md, "kernel", in.generators, false);
  for (const std::string& k : in.kernels) {
    md += fmt::format("| {} |", k);
    for (const std::string& g : in.generators) md += fmt::format(" {} |", per_million_text(campaign_failures(*in.campaign, k, &g).per_million()));
    md += "\n";
  }

  md += "\n## The exact oracle against `CGAL::do_intersect`\n\n"
        "`oracle::classify` (category, band, exact t) against `CGAL::do_intersect(Ray_3, Triangle_3)` with "
        "`Exact_predicates_inexact_constructions_kernel` on the same pairs (oracle/cgal_baseline.h: it ignores the "
        "ray's range and rounds `org + dir` in double, so it may disagree with the oracle's hit/miss). The speed-up is CGAL's time over the oracle's: below 1 the oracle "
        "is the slower. ";
  md += in.oracle_lanes ? "This CPU has AVX2: the oracle computed in four-double lanes"
                        : "This CPU has no AVX2: the oracle computed one value at a time";
  md += " (docs/band.md, \"The band in lanes\" and \"The screen in lanes\").\n\n"
        "| generator | oracle speed-up | oracle ns/pair | CGAL ns/pair | oracle exact path per M pairs | "
        "CGAL disagrees with the oracle |\n|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < G; ++i) {
    const std::string& g = in.generators[i];
    const auto on = L.ns(oracle_bench_name(g)), cn = L.ns(cgal_bench_name(g));
    const auto ex = L.counter(oracle_bench_name(g), "exact_path_per_M_pairs");
    const auto dis = L.counter(cgal_bench_name(g), "disagreements_with_oracle");
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", g, ratio(speedups[i]), on ? fmt::format("{:.0f}", *on) : "n/a",
                      cn ? fmt::format("{:.0f}", *cn) : "n/a", ex ? per_million_text(*ex) : "n/a",
                      dis ? fmt::format("{:.0f}", *dis) : "n/a");
  }
  md += fmt::format("| geometric mean | {} | | | | |\n", ratio(speedup_gm));

  if (!in.spheres.empty()) {
    md += fmt::format(
        "\n## Rays per second relative to `{}`\n\nThe paper's spheres (UV spheres of radius 1 at the origin or "
        "shifted 1000 in x), {} rays from the centre per pass, closest hit; above 1 is faster.\n\n",
        kReferenceTracer, in.rays);
    const std::string robust = fmt::format("{}+{}", kReferenceTracer, kReferenceTracer);
    header_row(md, "kernel + traversal", in.spheres, true);
    for (const std::string& t : in.tracers)
      md += ratio_row(t, in.spheres, [&](const std::string& s) {
        // Rays per second over the reference's = the reference's time per ray over ours.
        return L.time_ratio(trace_bench_name(robust, s), trace_bench_name(t, s));
      });
    md += "\nAbsolute (Mrays/s) and fallbacks per million triangle tests (Embree does not count its tests):\n\n";
    std::vector<std::string> cols;
    for (const std::string& s : in.spheres) {
      cols.push_back(fmt::format("{} Mrays/s", s));
      cols.push_back("fallbacks/M");
    }
    header_row(md, "kernel + traversal", cols, false);
    for (const std::string& t : in.tracers) {
      md += fmt::format("| {} |", t);
      for (const std::string& s : in.spheres) {
        const Measurement* m = L.find(trace_bench_name(t, s));
        const auto fb = L.counter(trace_bench_name(t, s), "fallbacks_per_M_tests");
        md += fmt::format(" {} | {} |", m ? fmt::format("{:.2f}", m->items_per_second / 1e6) : "n/a",
                          fb ? per_million_text(*fb) : "-");
      }
      md += "\n";
    }
  }

  md += "\n## Absolute time per pair (ns; noise on a shared machine)\n\n";
  header_row(md, "kernel", in.generators, false);
  for (const std::string& k : in.kernels) {
    md += fmt::format("| {} |", k);
    for (const std::string& g : in.generators) {
      const auto n = L.ns(kernel_bench_name(k, g));
      md += fmt::format(" {} |", n ? fmt::format("{:.1f}", *n) : "n/a");
    }
    md += "\n";
  }
  return md;
}

}  // namespace wtcheck::bench
