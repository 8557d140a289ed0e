// `wtcheck bench [--out DIR]`: what accuracy costs in time. Google Benchmark, in process and
// in one run: every kernel's time per pair on every generator, the exact oracle against
// CGAL::do_intersect, rays/s of every kernel x traversal (and Embree) on the paper's
// spheres, fallback rates; the campaign on the same cases gives the failures. Writes the
// library's JSON as DIR/bench.json and the ratios as DIR/cost.md (docs/cost.md).
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/bench_run.h"
#include "bench/bench_setup.h"
#include "bench/cost_report.h"
#include "campaign/campaign.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "oracle/oracle.h"

namespace wtcheck::cli {
namespace {

struct BenchOptions {
  std::string kernels = "all", cases = "4096", seed = "1", min_time = "0.05", repetitions = "9", rays = "8192",
              spheres = "small", out = "wtcheck-bench";
  // Plugins (`--plugin PATH.so`, cli/plugins.h) are not handled here: main loads them
  // before this command's action runs, and --kernels is parsed inside the action, so a
  // plugin's kernel is part of "all" and is benchmarked like the built-ins.
};

// A positive, finite number of seconds, at most an hour.
double parse_seconds(const std::string& flag, const std::string& text) {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e || !std::isfinite(v))
    throw InputError(flag, "", quote_input(text) + " is not a number of seconds");
  if (v <= 0.0 || v > 3600.0) throw InputError(flag, "", quote_input(text) + " is not in (0, 3600] seconds");
  return v;
}

int run(const BenchOptions& o) {
  // Validate everything before any work or output.
  std::vector<const KernelInfo*> kernels = parse_kernels("--kernels", o.kernels);
  std::vector<std::string> notes;
  const KernelInfo* ref = find_kernel(bench::kReferenceKernel);
  if (!ref) throw std::logic_error("the reference kernel is not registered");
  if (std::find(kernels.begin(), kernels.end(), ref) == kernels.end()) {
    kernels.insert(kernels.begin(), ref);
    notes.push_back(fmt::format("`{}` was added to --kernels as the reference.", bench::kReferenceKernel));
  }
  // The cases and rays are held in memory: about 30 KB per case over the 13 generators and
  // 32 bytes per ray and sphere, so at most about 3 GB and 1.3 GB.
  const std::uint64_t cases = parse_count("--cases", o.cases, 100'000);
  const std::uint64_t seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  const double min_time = parse_seconds("--min-time", o.min_time);
  const int repetitions = int(parse_count("--repetitions", o.repetitions, 1000));
  const std::uint64_t rays = parse_count("--rays", o.rays, 10'000'000);
  if (o.spheres != "small" && o.spheres != "all")
    throw InputError("--spheres", "", "expected small or all, got '" + o.spheres + "'");
  const std::filesystem::path out = check_out_folder("--out", o.out);
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());

  std::vector<bench::GeneratorCases> gens;
  std::cerr << fmt::format("bench: {} cases per generator...\n", cases);
  for (const GeneratorInfo& g : all_generators()) gens.push_back(bench::make_cases(g, seed, cases));

  // The failures on the very same cases, from the campaign engine itself.
  std::cerr << "bench: campaign on the same cases...\n";
  CampaignConfig cfg;
  cfg.kernels = kernels;
  for (const auto& g : gens) cfg.generators.push_back(g.generator);
  cfg.cases = cases;
  cfg.seed = seed;
  cfg.threads = threads;
  cfg.max_failures = 0;
  cfg.shrink = false;
  const CampaignResult campaign = run_campaign(cfg, {});
  for (std::size_t i = 0; i < gens.size(); ++i)
    if (campaign.generators[i].pairs != gens[i].pairs)
      throw std::logic_error("bench: the campaign's cases differ from the benchmark's on " +
                             std::string(gens[i].generator->name));

  std::vector<std::unique_ptr<bench::SphereScene>> spheres;
  for (const bench::SphereSpec& s : bench::sphere_specs(o.spheres == "all")) {
    std::cerr << fmt::format("bench: {} (BVH, Embree scenes, {} rays)...\n", s.name, rays);
    spheres.push_back(bench::make_sphere(s, kernels, rays, seed));
  }

  const BuildMeta build = this_build();
  bench::RunOptions ro;
  ro.min_time = min_time;
  ro.repetitions = repetitions;
  ro.console = &std::cerr;
  ro.color = ::isatty(2) != 0;
  ro.context = {{"wtcheck_version", build.version},
                {"wtcheck_compiler", build.compiler},
                {"wtcheck_flags", build.flags},
                {"wtcheck_fp_flags", build.fp_flags},
                {"wtcheck_build_type", build.build_type},
                {"wtcheck_hardware_threads", std::to_string(threads)},
                {"wtcheck_cases_per_generator", std::to_string(cases)},
                {"wtcheck_seed", std::to_string(seed)},
                {"wtcheck_rays_per_sphere", std::to_string(rays)}};
  bench::RunInputs ri;
  ri.kernels = kernels;
  ri.generators = gens;
  ri.spheres = spheres;
  ri.campaign = &campaign;
  const std::string json_text = bench::run_benchmarks(ri, ro);
  const nlohmann::json bench_json = nlohmann::json::parse(json_text);

  bench::CostInputs ci;
  ci.bench = &bench_json;
  ci.campaign = &campaign;
  for (const KernelInfo* k : kernels) ci.kernels.emplace_back(k->name);
  for (const auto& g : gens) ci.generators.emplace_back(g.generator->name);
  for (const auto& s : spheres) ci.spheres.emplace_back(s->spec.name);
  if (!spheres.empty())
    for (const auto& t : spheres.front()->tracers) ci.tracers.push_back(bench::tracer_name(*t));
  ci.cases = cases;
  ci.seed = seed;
  ci.rays = rays;
  ci.min_time = min_time;
  ci.repetitions = repetitions;
  ci.hardware_threads = threads;
  ci.build = build;
  ci.oracle_lanes = oracle::oracle_lanes_available();
  ci.notes = notes;
  const std::string md = bench::cost_markdown(ci);

  // Everything is measured; only now is anything written (each file atomically).
  write_file_atomic(out / "bench.json", json_text);
  write_file_atomic(out / "cost.md", md);
  std::cout << md << "\nbench: " << (out / "bench.json").string() << ", " << (out / "cost.md").string() << "\n";
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<BenchOptions>();
  auto* b = app.add_subcommand("bench", "what accuracy costs: kernel, oracle and traversal speed (Google Benchmark)");
  b->add_option("--kernels", opts->kernels, "comma-separated kernel names, or all (moller_trumbore is always added)")
      ->capture_default_str();
  b->add_option("--cases", opts->cases, "cases per generator (the campaign's, by seed and index)")->capture_default_str();
  b->add_option("--seed", opts->seed, "case and ray seed")->capture_default_str();
  b->add_option("--min-time", opts->min_time, "minimum seconds per repetition of each benchmark")->capture_default_str();
  b->add_option("--repetitions", opts->repetitions, "repetitions of each benchmark (medians are reported)")
      ->capture_default_str();
  b->add_option("--rays", opts->rays, "rays per sphere, traced once per iteration")->capture_default_str();
  b->add_option("--spheres", opts->spheres, "small (the 40K spheres) or all (the 4M spheres too)")->capture_default_str();
  b->add_option("--out", opts->out, "output folder (bench.json, cost.md)")->capture_default_str();
  b->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
