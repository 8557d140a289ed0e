// `wtcheck peers [--rays N] [--out DIR]`: every available ray caster (our watertight kernel
// through the conservative traversal, Embree, the adapters, every --tracer and
// --tracer-cmd) on the same rays of the same scenes, with the effects interior_visibility,
// exact_closest_hit and grazing_visibility: peers.json, peers.md, report.html and the failing rays.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "adapters/adapters.h"
#include "bvh/bvh.h"
#include "campaign/campaign.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "io/input_error.h"
#include "reports/peers_parse.h"
#include "reports/peers_report.h"
#include "reports/report_html.h"
#include "reports/report_inputs.h"
#include "scene/abi_tracer.h"
#include "scene/effects.h"
#include "geometry/fingerprint.h"
#include "scene/meshes.h"
#include "scene/scene_file.h"

namespace wtcheck::cli {
namespace {

struct PeersOptions {
  std::string rays = "200000", threads, seed = "1", out = "wtcheck-peers", max_saved = "4";
};

struct PeerScene {
  const char* name;
  const char* description;
  GeometrySpec geometry;
};
GeometrySpec sphere(const char* mesh, std::uint64_t triangles, double radius, const Vec3d& center) {
  GeometrySpec g;
  g.mesh = mesh;
  g.triangles = triangles;
  g.radius = radius;
  g.center = center;
  return g;
}
// The paper's two 40K spheres, the icosphere far from the origin of scenes/, and a
// vertex-rich sphere of needles with two 2,857-triangle fans.
const PeerScene kScenes[] = {
    {"Sphere40k", "UV sphere, 40,000 triangles, radius 1 at the origin", sphere("uv_sphere", 40000, 1.0, Vec3d(0, 0, 0))},
    {"Shifted40k", "UV sphere, 40,000 triangles, radius 1 at (1000, 0, 0)",
     sphere("uv_sphere", 40000, 1.0, Vec3d(1000, 0, 0))},
    {"IcosphereFar", "icosphere, 81,920 triangles, radius 0.5 at (16384, -4096, 3000)",
     sphere("icosphere", 80000, 0.5, Vec3d(16384, -4096, 3000))},
    {"Needles40k", "sphere of needles (8 rings, 2,857 slices: fans of 2,857 at the poles), radius 1 at (3, -2, 1)",
     sphere("needle_sphere", 40000, 1.0, Vec3d(3, -2, 1))},
};

int run(const PeersOptions& o) {
  PeersResult res;
  res.rays = parse_count("--rays", o.rays, 100'000'000);
  res.seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  res.threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                  : unsigned(parse_count("--threads", o.threads, 256));
  const std::size_t max_saved = std::size_t(parse_count("--max-saved", o.max_saved, 10000, true));
  const std::filesystem::path out = check_out_folder("--out", o.out);
  res.build = this_build();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, Case>> cases;
  for (const PeerScene& sc : kScenes) {
    res.scenes.push_back(std::string(sc.name) + ": " + sc.description);
    std::string described;
    const Mesh mesh = load_geometry(sc.geometry, sc.name, described);
    const std::string geometry = geometry_to_json(sc.geometry).dump(), fingerprint = mesh_fingerprint(mesh);
    const std::vector<Triangle> soup = mesh.triangles();
    const Bvh bvh = build_bvh(soup);
    std::vector<std::unique_ptr<SceneTracer>> tracers;
    tracers.push_back(make_bvh_tracer(bvh, *find_kernel("watertight"), TraversalKind::conservative));
    // The kernel that reports a shared edge once, and one that is not watertight.
    tracers.push_back(make_bvh_tracer(bvh, *find_kernel("watertight_single"), TraversalKind::conservative));
    tracers.push_back(make_bvh_tracer(bvh, *find_kernel("moller_trumbore"), TraversalKind::standard));
    for (const char* k : kSceneKernels) tracers.push_back(make_scene_kernel(k, soup));
    for (const AdapterInfo& a : adapters()) tracers.push_back(a.make(mesh));
    for (const TracerPlugin* p : tracer_plugins()) tracers.push_back(make_user_tracer(*p, mesh));
    Vec3d c(0, 0, 0);
    for (const Vec3f& v : mesh.vertices) c = c + Vec3d(v[0], v[1], v[2]);
    const double n = double(mesh.vertices.size());
    const Vec3f centre(float(c[0] / n), float(c[1] / n), float(c[2] / n));
    for (EffectKind kind : kEffects) {
      EffectConfig cfg;
      cfg.kind = kind;
      cfg.bvh = &bvh;
      cfg.origins = {centre};
      // A secondary sample costs a primary ray, then directions x policies spawned rays and the
      // exact side's rationals: a hundredth as many primaries.
      cfg.rays = kind == EffectKind::interior_visibility    ? res.rays
                 : kind == EffectKind::secondary_visibility ? std::max<std::uint64_t>(1, res.rays / 100)
                                                            : std::max<std::uint64_t>(1, res.rays / 2);
      cfg.seed = res.seed;
      cfg.threads = res.threads;
      cfg.max_saved = max_saved;
      cfg.scene = sc.name;
      cfg.geometry = geometry;
      cfg.mesh_hash = fingerprint;
      cfg.keep_partial = true;
      for (const auto& t : tracers) cfg.tracers.push_back(t.get());
      EffectResult er = run_effect(cfg);
      for (std::size_t i = 0; i < er.rows.size(); ++i) {
        SceneRow& row = er.rows[i];
        row.scene = sc.name;
        for (std::size_t s = 0; s < er.saved[i].size(); ++s) {
          Case& k = er.saved[i][s];
          std::string path = fmt::format("cases/{}/{}+{}/{}-{}-{}.json", sc.name, k.scene->kernel, k.scene->traversal,
                                         k.scene->effect, k.scene->finding, case_content_hash(k));
          row.saved[s].file = path;
          cases.emplace_back(std::move(path), std::move(k));
        }
        std::cout << fmt::format("{:<14} {:<20} {:<34} {:>9} rays {:>7} leaks", sc.name, std::string(to_string(kind)),
                                 tracer_name(row), row.rays, row.leaks)
                  << (row.judged_closest ? fmt::format(" {:>6} wrong closest", row.wrong_closest) : "")
                  << (row.judged_grazing ? fmt::format(" {:>6} false hits", row.false_hits) : "")
                  << (row.judged_parity ? fmt::format(" {:>6} parity errors ({} extra, {} missing)", row.parity_errors,
                                                      row.extra_hits, row.missing_hits)
                                        : "")
                  << (kind == EffectKind::hit_parity && !row.judged_parity ? " (cannot list every hit: not judged)" : "")
                  << (row.judged_secondary
                          ? fmt::format(" [{} {}] {} self, {} skipped, {} missed, {} inside", row.policy, row.direction,
                                        row.self_hits, row.skipped_hits, row.missed_hits, row.origins_inside)
                          : "")
                  << (row.invalid_hits ? fmt::format(" {} invalid hits", row.invalid_hits) : "") << "\n";
        res.rows.push_back(std::move(row));
      }
      if (er.error) {
        try {
          std::rethrow_exception(er.error);
        } catch (const InputError& e) {  // a tracer's failure; anything else is ours and propagates
          res.interrupted = fmt::format("{} {} stopped: {}", sc.name, to_string(kind), e.what());
        }
        break;
      }
    }
    if (!res.interrupted.empty()) break;
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& [path, c] : cases) write_file_atomic(out / path, case_to_json(c).dump(2) + "\n");
  // report.html comes from the JSON, as `wtcheck report` renders it.
  const nlohmann::json peers = peers_to_json(res);
  ReportInputs inputs;
  inputs.peers.push_back({(out / "peers.json").string(), peers_from_json(peers, (out / "peers.json").string())});
  const std::string html = report_html(inputs);
  write_file_atomic(out / "peers.json", peers.dump(2) + "\n");
  write_file_atomic(out / "peers.md", peers_markdown(res));
  write_file_atomic(out / "report.html", html);
  std::cout << "peers: " << (out / "peers.json").string() << ", " << (out / "peers.md").string() << ", "
            << (out / "report.html").string() << "\n";
  if (!res.interrupted.empty()) {
    std::cerr << "wtcheck: " << res.interrupted << "\nwtcheck: the tables in " << out.string()
              << " hold what was judged before (marked interrupted)\n";
    return 2;
  }
  return 0;
}

}  // namespace

void add_peers_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PeersOptions>();
  auto* c = app.add_subcommand("peers", "every available ray caster on the same rays of the same scenes");
  c->add_option("--rays", opts->rays, "interior rays per scene (half as many closest-hit and grazing rays)")
      ->capture_default_str();
  c->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  c->add_option("--seed", opts->seed, "ray seed")->capture_default_str();
  c->add_option("--max-saved", opts->max_saved, "failing rays saved per scene, effect and tracer")->capture_default_str();
  c->add_option("--out", opts->out, "output folder")->capture_default_str();
  c->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
