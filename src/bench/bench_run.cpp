#include "bench/bench_run.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench/bench_names.h"
#include "bench/tee_reporter.h"
#include "oracle/cgal_baseline.h"
#include "oracle/oracle.h"

namespace wtcheck::bench {
namespace {

double per_million(double count, double total) { return total > 0 ? 1e6 * count / total : 0.0; }

// The failures (false negatives + cracks) per million pairs the campaign found for this
// kernel on this generator, or nothing when there is no campaign row.
std::optional<double> campaign_failures(const CampaignResult* c, std::string_view kernel, std::string_view generator) {
  if (!c) return std::nullopt;
  for (const ResultRow& r : c->rows)
    if (r.kernel == kernel && r.generator == generator)
      return per_million(double(gated_failures(r.counts, GateRule{}).total()), double(r.counts.pairs));
  return std::nullopt;
}

// One kernel over all of a generator's cases per iteration, per-ray set-up then every
// triangle of the case: through the per-triangle test (the published forms), or through
// the batch path the campaign times (`batch`: the cases' columns given, so that lane
// screens decide most misses four at a time).
void kernel_pairs(benchmark::State& state, const KernelInfo& k, const GeneratorCases& g, bool batch,
                  std::optional<double> failures) {
  std::vector<std::vector<std::optional<KernelHit>>> hits(g.cases.size());
  for (std::size_t i = 0; i < g.cases.size(); ++i) hits[i].resize(g.cases[i].triangles.size());
  KernelStats stats;
  for (auto _ : state) {
    for (std::size_t i = 0; i < g.cases.size(); ++i) {
      if (batch)
        k.impl->intersect_batch(g.cases[i].ray, {g.cases[i].triangles, &g.columns[i].columns()}, hits[i], stats);
      else
        k.impl->intersect(g.cases[i].ray, g.cases[i].triangles, hits[i], stats);
    }
    benchmark::ClobberMemory();
  }
  const double tests = double(state.iterations()) * double(g.pairs);
  state.SetItemsProcessed(std::int64_t(tests));
  state.counters["pairs"] = double(g.pairs);
  state.counters["fallbacks_per_M_tests"] = per_million(double(stats.fallbacks), tests);
  if (batch) state.counters["screened_per_M_tests"] = per_million(double(stats.screened), tests);
  if (failures) state.counters["failures_per_M_pairs"] = *failures;
}

void oracle_pairs(benchmark::State& state, const GeneratorCases& g) {
  oracle::Stats stats;
  for (auto _ : state)
    for (const Case& c : g.cases)
      for (const Triangle& t : c.triangles) {
        oracle::PairResult r = oracle::classify(c.ray, t, stats);
        benchmark::DoNotOptimize(r);
      }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(g.pairs));
  state.counters["pairs"] = double(g.pairs);
  state.counters["exact_path_per_M_pairs"] = per_million(double(stats.exact_path), double(stats.pairs));
}

void cgal_pairs(benchmark::State& state, const GeneratorCases& g) {
  for (auto _ : state)
    for (const Case& c : g.cases)
      for (const Triangle& t : c.triangles) {
        bool hit = cgal_do_intersect(c.ray, t);
        benchmark::DoNotOptimize(hit);
      }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(g.pairs));
  state.counters["pairs"] = double(g.pairs);
  state.counters["disagreements_with_oracle"] = double(g.cgal_disagreements);
}

// All of a sphere's rays through one tracer per iteration; items are rays.
void trace_rays(benchmark::State& state, const SceneTracer& tracer, const SphereScene& s) {
  TraversalStats ts;
  KernelStats ks;
  std::uint64_t misses = 0;
  // In batches, as the scene effects trace (a tracer behind an ABI or a process answers a
  // batch in one call; ours loop over it).
  constexpr std::size_t kBatch = 4096;
  std::vector<std::optional<TraceResult>> hits(kBatch);
  for (auto _ : state)
    for (std::size_t first = 0; first < s.rays.size(); first += kBatch) {
      const std::size_t n = std::min(kBatch, s.rays.size() - first);
      tracer.trace_many(std::span(s.rays).subspan(first, n), std::span(hits).first(n), ts, ks);
      for (std::size_t i = 0; i < n; ++i) misses += !hits[i];
      benchmark::DoNotOptimize(hits.data());
    }
  const double rays = double(state.iterations()) * double(s.rays.size());
  state.SetItemsProcessed(std::int64_t(rays));
  state.counters["rays"] = double(s.rays.size());
  state.counters["leaks_per_M_rays"] = per_million(double(misses), rays);
  if (tracer.counts_tests()) {
    state.counters["fallbacks_per_M_tests"] = per_million(double(ks.fallbacks), double(ts.triangle_tests));
    state.counters["triangle_tests_per_ray"] = rays > 0 ? double(ts.triangle_tests) / rays : 0.0;
    state.counters["box_tests_per_ray"] = rays > 0 ? double(ts.box_tests) / rays : 0.0;
  }
}

double fastest(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

// Times per iteration in microseconds; besides the library's mean, median, stddev and cv,
// the fastest repetition ("min"), which noise from other processes cannot lower.
void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", fastest);
}

}  // namespace

std::string run_benchmarks(const RunInputs& in, const RunOptions& opt) {
  // Set as the library's flags, not per benchmark, so that the names stay bare (a
  // benchmark's own MinTime or Repetitions would be appended to its name). Repetitions of
  // all benchmarks are shuffled together, so that a slow spell on a shared machine hits
  // every benchmark alike and ratios of medians stay stable.
  std::vector<std::string> args = {"wtcheck-bench", fmt::format("--benchmark_min_time={}", opt.min_time),
                                   fmt::format("--benchmark_repetitions={}", opt.repetitions),
                                   "--benchmark_enable_random_interleaving=true"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int argc = int(args.size());
  benchmark::Initialize(&argc, argv.data());
  if (argc != 1) throw std::logic_error("Google Benchmark did not take its flags");
  for (const auto& [key, value] : opt.context) benchmark::AddCustomContext(key, value);

  for (const GeneratorCases& g : in.generators) {
    for (const KernelInfo* k : in.kernels) {
      const auto failures = campaign_failures(in.campaign, k->name, g.generator->name);
      configure(benchmark::RegisterBenchmark(kernel_bench_name(k->name, g.generator->name).c_str(),
                                             [k, &g, failures](benchmark::State& st) { kernel_pairs(st, *k, g, false, failures); }));
      configure(benchmark::RegisterBenchmark(kernel_batch_bench_name(k->name, g.generator->name).c_str(),
                                             [k, &g](benchmark::State& st) { kernel_pairs(st, *k, g, true, std::nullopt); }));
    }
    configure(benchmark::RegisterBenchmark(oracle_bench_name(g.generator->name).c_str(),
                                           [&g](benchmark::State& st) { oracle_pairs(st, g); }));
    configure(benchmark::RegisterBenchmark(cgal_bench_name(g.generator->name).c_str(),
                                           [&g](benchmark::State& st) { cgal_pairs(st, g); }));
  }
  for (const auto& s : in.spheres)
    for (const auto& t : s->tracers) {
      const SceneTracer* tracer = t.get();
      const SphereScene* scene = s.get();
      configure(benchmark::RegisterBenchmark(trace_bench_name(tracer_name(*t), s->spec.name).c_str(),
                                             [tracer, scene](benchmark::State& st) { trace_rays(st, *tracer, *scene); }));
    }

  std::ostringstream discard;
  TeeReporter reporter(opt.console ? *opt.console : discard, opt.color);
  benchmark::RunSpecifiedBenchmarks(&reporter, "all");
  benchmark::ClearRegisteredBenchmarks();
  benchmark::Shutdown();
  return reporter.json();
}

}  // namespace wtcheck::bench
