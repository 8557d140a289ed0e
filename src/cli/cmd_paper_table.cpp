// `wtcheck paper-table [--rays N]`: the paper's Table 2 configurations (a unit sphere of
// about 40K or 4M triangles, at the origin or shifted 1000 units), rays from the centre,
// our counts beside the published ones.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include "bvh/bvh.h"
#include "campaign/campaign.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "io/atomic_file.h"
#include "reports/paper_table.h"
#include "scene/effects.h"
#include "scene/meshes.h"

namespace wtcheck::cli {
namespace {

struct Cell {
  const char* name;
  std::uint64_t triangles;
  double shift;
};
constexpr Cell kCells[] = {{"Sphere40k", 40000, 0.0}, {"Shifted40k", 40000, 1000.0},
                           {"Sphere4M", 4000000, 0.0}, {"Shifted4M", 4000000, 1000.0}};

struct Config {
  const char* kernel;
  const char* traversal;  // ours, or the scene kernel's own
  const char* paper_row;  // the published row it corresponds to, or ""
  const char* paper[4];   // the published false negatives per 100M rays
};
// Table 2 of Woop et al. 2013 (their Moller-Trumbore and Kin-Choi rows used a
// conservative box test; "M" is millions).
constexpr Config kConfigs[] = {
    {"moller_trumbore", "standard", "[Moller and Trumbore 1997]", {"41", "21", "327", "339"}},
    {"plucker", "standard", "[Kin and Choi 1995]", {"0", "77 M", "127", "85 M"}},
    {"watertight", "standard", "Watertight Intersection", {"0", "0", "0", "2"}},
    {"watertight", "conservative", "+ Conservative Traversal", {"0", "0", "0", "0"}},
    {"watertight", "ize", "", {"", "", "", ""}},
    {"embree", "embree", "", {"", "", "", ""}},
    {"embree_robust", "embree_robust", "", {"", "", "", ""}},
};

struct Options {
  std::string rays = "1000000", threads, out = "wtcheck-paper-table", seed = "1";
};

int run(const Options& o) {
  VisibilityConfig vc;
  vc.rays = parse_count("--rays", o.rays, 10'000'000'000ull);
  vc.seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  vc.threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                 : unsigned(parse_count("--threads", o.threads, 256));
  const std::filesystem::path out = check_out_folder("--out", o.out);
  const std::size_t nconf = std::size(kConfigs);
  std::vector<std::array<SceneRow, 4>> rows(nconf);
  PaperTable table;
  table.rays_per_cell = vc.rays;
  table.seed = vc.seed;
  table.build = this_build();
  for (int c = 0; c < 4; ++c) {
    const Cell& cell = kCells[c];
    const auto soup = uv_sphere(cell.triangles, 1.0, Vec3d(cell.shift, 0, 0)).triangles();
    const Bvh bvh = build_bvh(soup);
    std::vector<std::unique_ptr<SceneTracer>> tracers;
    for (const Config& cf : kConfigs) {
      if (is_scene_kernel(cf.kernel))
        tracers.push_back(make_scene_kernel(cf.kernel, soup));
      else
        tracers.push_back(make_bvh_tracer(bvh, *find_kernel(cf.kernel), *traversal_from_string(cf.traversal)));
    }
    vc.tracers.clear();
    for (const auto& t : tracers) vc.tracers.push_back(t.get());
    vc.origin = Vec3f(float(cell.shift), 0.0f, 0.0f);
    vc.triangles = soup.size();
    const auto result = run_interior_visibility(vc);
    PaperTableCell& pc = table.cells.emplace_back(PaperTableCell{cell.name, soup.size(), cell.shift, {}});
    for (std::size_t i = 0; i < nconf; ++i) {
      rows[i][c] = result[i];
      pc.rows.push_back({result[i].kernel, result[i].traversal, result[i].rays, result[i].leaks,
                         result[i].rays_per_second(), kConfigs[i].paper[c]});
    }
    std::cerr << fmt::format("{}: {} triangles done\n", cell.name, soup.size());
  }
  std::string md = fmt::format(
      "# Table 2, reproduced\n\nLeaks (rays from the centre that hit nothing) per {} rays per cell; the paper "
      "shot 100M rays per cell, its counts are in brackets. Spheres are UV spheres of about 40K and 4M "
      "triangles, radius 1, at the origin or shifted 1000 units along x. Build: {} `{}`.\n\n",
      vc.rays, this_build().compiler, this_build().flags);
  md += "| kernel + traversal |";
  for (const Cell& cell : kCells) md += fmt::format(" {} |", cell.name);
  md += "\n|---|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < nconf; ++i) {
    const Config& cf = kConfigs[i];
    md += fmt::format("| {}+{} |", cf.kernel, cf.traversal);
    for (int c = 0; c < 4; ++c)
      md += *cf.paper[c] ? fmt::format(" {} ({}) |", rows[i][c].leaks, cf.paper[c]) : fmt::format(" {} |", rows[i][c].leaks);
    md += "\n";
  }
  md += "\nThe paper's rows: [Moller and Trumbore 1997], [Kin and Choi 1995] (with a conservative box test), "
        "Watertight Intersection (standard traversal), + Conservative Traversal.\n";
  std::cout << md;
  write_file_atomic(out / "paper-table.md", md);
  write_file_atomic(out / "paper-table.json", paper_table_to_json(table).dump(2) + "\n");
  return 0;
}

}  // namespace

void add_paper_table_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<Options>();
  auto* s = app.add_subcommand("paper-table", "reproduce the paper's Table 2 on UV spheres");
  s->add_option("--rays", opts->rays, "rays per cell and configuration")->capture_default_str();
  s->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  s->add_option("--seed", opts->seed, "ray seed")->capture_default_str();
  s->add_option("--out", opts->out, "output folder")->capture_default_str();
  s->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
