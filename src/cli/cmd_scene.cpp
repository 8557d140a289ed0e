// `wtcheck scene FILE.json` (a wtcheck-scene/1 file) or the shorthand
// `wtcheck scene --mesh sphere:N|icosphere:N|PATH ...` for one interior_visibility effect.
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
#include "io/case_io.h"
#include "io/input_error.h"
#include "reports/report_files.h"
#include "reports/scene_report.h"
#include "generators/rng.h"
#include "geometry/fingerprint.h"
#include "adapters/adapters.h"
#include "scene/abi_tracer.h"
#include "scene/effects.h"
#include "scene/ray_oracle.h"
#include "scene/scene_file.h"

namespace wtcheck::cli {
namespace {

struct SceneOptions {
  std::string file, mesh, shift, radius, interior, rays, kernels, traversals, threads, out = "wtcheck-scene-out",
                                                                                      gate, seed, max_saved;
  std::string shard = "0/1";
};

double parse_number(const std::string& flag, const std::string& part) {
  char* stop = nullptr;
  const double x = std::strtod(part.c_str(), &stop);
  if (part.empty() || *stop != '\0' || !std::isfinite(x)) throw InputError(flag, "", quote_input(part) + " is not a finite number");
  return x;
}

Vec3d parse_vec3(const std::string& flag, const std::string& text) {
  const auto parts = split_list(text);
  if (parts.size() != 3) throw InputError(flag, "", "expected three numbers X,Y,Z, got '" + text + "'");
  return Vec3d(parse_number(flag, parts[0]), parse_number(flag, parts[1]), parse_number(flag, parts[2]));
}

// The shorthand as a scene: one interior_visibility effect.
SceneSpec shorthand_scene(const SceneOptions& o) {
  SceneSpec s;
  EffectSpec e;
  GeometrySpec& g = s.geometry;
  const auto colon = o.mesh.find(':');
  const std::string kind = colon == std::string::npos ? "" : o.mesh.substr(0, colon);
  if (kind == "sphere" || kind == "uv_sphere" || kind == "icosphere") {
    g.mesh = kind == "icosphere" ? "icosphere" : "uv_sphere";
    g.triangles = parse_count("--mesh", o.mesh.substr(colon + 1), kMaxSceneTriangles);
    if (!o.radius.empty()) g.radius = parse_number("--radius", o.radius);
    if (!(g.radius > 0)) throw InputError("--radius", "", "must be positive");
  } else {
    if (!o.radius.empty()) throw InputError("--radius", "", "applies to procedural spheres only");
    if (o.interior.empty()) throw InputError("--interior", "", "required for a mesh file (a point inside it)");
    g.mesh = "file";
    g.path = o.mesh;
  }
  if (!o.shift.empty()) g.shift = parse_vec3("--shift", o.shift);
  if (!o.interior.empty()) {
    e.origin.kind = OriginSpec::Kind::point;
    e.origin.point = parse_vec3("--interior", o.interior);
  }
  s.effects.push_back(e);
  return s;
}

// An interior origin, checked to be strictly inside by exact parity.
Vec3f checked_origin(const Bvh& bvh, const Vec3d& p, std::uint64_t seed, const std::string& source,
                     const std::string& field) {
  const Vec3f o{float(p[0]), float(p[1]), float(p[2])};
  if (!all_finite(o))
    throw InputError(source, field, fmt::format("({}, {}, {}) after scale and shift is outside the float range", p[0], p[1], p[2]));
  oracle::Stats stats;
  for (std::uint64_t attempt = 0; attempt < 32; ++attempt) {
    Rng r = case_rng(seed, "origin_parity", attempt);
    const Vec3f dir(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1)));
    if (dir == Vec3f()) continue;
    const auto inside = inside_by_parity(bvh, o, dir, stats);
    if (!inside) continue;
    if (!*inside) throw InputError(source, field, fmt::format("({}, {}, {}) is not inside the closed mesh", o[0], o[1], o[2]));
    return o;
  }
  throw InputError(source, field, "cannot decide whether the point is inside (on the surface?)");
}

// Random interior points: uniform in the bounding box, kept when exact parity says inside.
std::vector<Vec3f> random_origins(const Bvh& bvh, std::uint32_t count, std::uint64_t seed, const std::string& source,
                                  const std::string& field) {
  std::vector<Vec3f> out;
  oracle::Stats stats;
  const Aabb& b = bvh.bounds();
  for (std::uint64_t i = 0; out.size() < count; ++i) {
    if (i > 1000ull * count) throw InputError(source, field, "found too few interior points in the bounding box");
    Rng r = case_rng(seed, "random_origin", i);
    const Vec3f p(float(r.uniform(b.lo[0], b.hi[0])), float(r.uniform(b.lo[1], b.hi[1])), float(r.uniform(b.lo[2], b.hi[2])));
    const Vec3f dir(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1)));
    if (dir == Vec3f()) continue;
    const auto inside = inside_by_parity(bvh, p, dir, stats);
    if (inside && *inside) out.push_back(p);
  }
  return out;
}

int run(const SceneOptions& o) {
  if (o.file.empty() == o.mesh.empty())
    throw InputError(o.file.empty() ? "wtcheck scene" : o.file, "--mesh", "give either a scene file or --mesh, not both");
  if (!o.file.empty())
    for (const auto& [flag, value] : {std::pair{"--shift", o.shift}, {"--radius", o.radius}, {"--interior", o.interior}})
      if (!value.empty()) throw InputError(flag, "", "applies to the --mesh shorthand only; set it in the scene file");
  const std::string source = o.file.empty() ? "--mesh" : o.file;
  const std::filesystem::path out = check_out_folder("--out", o.out);
  SceneSpec spec = o.file.empty() ? shorthand_scene(o)
                                   : load_scene_file(o.file, [](const std::string& n) { return find_adapter(n) != nullptr; });
  // Flags override the file.
  if (!o.rays.empty()) {
    const std::uint64_t rays = parse_count("--rays", o.rays, 10'000'000'000ull);
    for (EffectSpec& e : spec.effects) e.rays = rays;
  }
  if (!o.max_saved.empty()) {
    const std::size_t n = std::size_t(parse_count("--max-saved", o.max_saved, 10000, true));
    for (EffectSpec& e : spec.effects) e.save = n;
  }
  if (!o.seed.empty()) spec.seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  if (!o.kernels.empty()) spec.kernels = split_list(o.kernels);
  if (!o.traversals.empty()) spec.traversals = split_list(o.traversals);
  if (!o.gate.empty()) spec.gate = split_list(o.gate);
  const Shard shard = parse_shard("--shard", o.shard);
  const unsigned threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                             : unsigned(parse_count("--threads", o.threads, 256));
  const std::string kflag = o.kernels.empty() ? source + ": kernels" : "--kernels";
  const std::string tflag = o.traversals.empty() ? source + ": traversals" : "--traversals";

  // Registered kernels go through our traversals; scene-level kernels bring their own.
  std::vector<const KernelInfo*> kernels;
  std::vector<std::string> scene_kernels;
  std::vector<const TracerPlugin*> abi_tracers;  // --tracer: users' ray casters
  std::vector<const AdapterInfo*> adapted;        // libraries people ship (src/adapters/)
  for (const std::string& name : spec.kernels) {
    if (name == "all") {
      for (const KernelInfo* k : parse_kernels(kflag, "all")) kernels.push_back(k);
      scene_kernels.assign(std::begin(kSceneKernels), std::end(kSceneKernels));
      abi_tracers = tracer_plugins();
      adapted.clear();
      for (const AdapterInfo& a : adapters()) adapted.push_back(&a);
    } else if (is_scene_kernel(name)) {
      scene_kernels.push_back(name);
    } else if (const AdapterInfo* a = find_adapter(name)) {
      adapted.push_back(a);
    } else if (name.rfind(kTracerPrefix, 0) == 0) {
      const TracerPlugin* p = find_tracer_plugin(name);
      if (!p) throw InputError(kflag, "", quote_input(name) + " is not a loaded tracer (load it with --tracer PATH.so)");
      abi_tracers.push_back(p);
    } else {
      kernels.push_back(parse_kernels(kflag, name).front());
    }
  }
  std::vector<TraversalKind> travs;
  for (const std::string& name : spec.traversals) {
    if (name == "all") {
      travs.assign(std::begin(kTraversals), std::end(kTraversals));
      continue;
    }
    const auto t = traversal_from_string(name);
    if (!t) throw InputError(tflag, "", "unknown traversal '" + name + "'; valid: all, standard, conservative, ize");
    travs.push_back(*t);
  }
  std::vector<std::string> names;  // kernel+traversal of every tracer, in order
  for (const KernelInfo* k : kernels)
    for (TraversalKind t : travs) names.push_back(std::string(k->name) + "+" + std::string(to_string(t)));
  for (const std::string& k : scene_kernels) names.push_back(k + "+" + k);
  for (const TracerPlugin* p : abi_tracers) names.push_back(p->name + "+" + kNativeTraversal);
  for (const AdapterInfo* a : adapted) names.push_back(std::string(a->name) + "+" + kNativeTraversal);
  for (const std::string& g : spec.gate)
    if (std::find(names.begin(), names.end(), g) == names.end())
      throw InputError(o.gate.empty() ? source : "--gate", o.gate.empty() ? "gate" : "",
                       quote_input(g) + " is not a kernel+traversal of this run");

  const auto t0 = std::chrono::steady_clock::now();
  SceneResult res;
  const IndexedMesh mesh = load_geometry(spec.geometry, source, res.scene);
  if (!spec.name.empty()) res.scene = spec.name + ": " + res.scene;
  const auto soup = mesh.triangles();
  const Bvh bvh = build_bvh(soup);
  res.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.scene_file = o.file;
  res.triangles = soup.size();
  res.bvh_node_bytes = bvh.nodes.size() * sizeof(BvhNode);
  res.bvh_index_bytes = bvh.order.size() * sizeof(std::uint32_t);
  res.bvh_triangle_bytes = bvh.triangles.size() * sizeof(Triangle);
  res.seed = spec.seed;
  res.threads = threads;
  res.shard_index = shard.index;
  res.shard_count = shard.count;
  res.build = this_build();
  std::vector<std::unique_ptr<SceneTracer>> tracers;
  for (const KernelInfo* k : kernels)
    for (TraversalKind t : travs) tracers.push_back(make_bvh_tracer(bvh, *k, t));
  for (const std::string& k : scene_kernels) tracers.push_back(make_scene_kernel(k, soup));
  for (const TracerPlugin* p : abi_tracers) tracers.push_back(make_user_tracer(*p, mesh));
  for (const AdapterInfo* a : adapted) tracers.push_back(a->make(mesh));

  std::vector<std::pair<std::string, Case>> cases;  // path under --out, case
  for (std::size_t ei = 0; ei < spec.effects.size(); ++ei) {
    const EffectSpec& es = spec.effects[ei];
    const std::string field = o.file.empty() ? "" : "effects[" + std::to_string(ei) + "].origin";
    const std::string osource = o.file.empty() ? "--interior" : source;
    EffectConfig cfg;
    cfg.kind = es.kind;
    cfg.bvh = &bvh;
    cfg.rays = es.rays;
    cfg.seed = spec.seed;
    cfg.threads = threads;
    cfg.max_saved = es.save;
    cfg.policies = es.policies;
    cfg.directions = es.directions;
    const CaseRange slice = shard_range(es.rays, shard.index, shard.count);
    cfg.ray_begin = slice.begin;
    cfg.ray_end = slice.end;
    cfg.scene = res.scene;
    cfg.geometry = geometry_to_json(spec.geometry).dump();
    cfg.mesh_hash = mesh_fingerprint(mesh);
    cfg.keep_partial = true;
    for (const auto& t : tracers) cfg.tracers.push_back(t.get());
    if (uses_origins(es.kind)) {
      if (es.origin.kind == OriginSpec::Kind::random)
        cfg.origins = random_origins(bvh, es.origin.count, spec.seed, osource, field);
      else
        cfg.origins = {checked_origin(bvh, place_point(spec.geometry, es.origin.kind == OriginSpec::Kind::point ? es.origin.point : spec.geometry.center),
                                      spec.seed, osource, field)};
    }
    EffectResult er = run_effect(cfg);
    res.oracle_pairs += er.oracle.pairs;
    res.oracle_exact_path += er.oracle.exact_path;
    for (std::size_t c = 0; c < er.rows.size(); ++c) {
      er.rows[c].scene = res.scene;
      for (std::size_t s = 0; s < er.saved[c].size(); ++s) {
        Case& k = er.saved[c][s];
        std::string path = fmt::format("cases/{}+{}/{}-{}-{}.json", k.scene->kernel, k.scene->traversal, k.scene->effect,
                                       k.scene->finding, case_content_hash(k));
        er.rows[c].saved[s].file = path;
        cases.emplace_back(std::move(path), std::move(k));
      }
      res.rows.push_back(std::move(er.rows[c]));
    }
    if (er.error) {
      try {
        std::rethrow_exception(er.error);
      } catch (const InputError& e) {  // a tracer's failure; anything else is ours and propagates
        res.interrupted = fmt::format("{} stopped: {}", to_string(es.kind), e.what());
      }
      break;
    }
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.gate = spec.gate;
  res.gate_failed = failed_scene_gates(res);
  std::cout << scene_summary(res);
  for (const auto& [path, c] : cases) write_file_atomic(out / path, case_to_json(c).dump(2) + "\n");
  // report.md, report.html and junit.xml come from the JSON report, as in `wtcheck report`.
  const nlohmann::json report = scene_report_to_json(res);
  ReportInputs inputs;
  add_report_json(inputs, report, (out / "report.json").string());
  const auto files = render_report_files(inputs);
  write_file_atomic(out / "report.json", report.dump(2) + "\n");
  write_report_files(out, files);
  if (!cases.empty()) std::cout << fmt::format("saved {} failing ray(s) under {}\n", cases.size(), (out / "cases").string());
  if (!res.interrupted.empty()) {
    std::cerr << "wtcheck: " << res.interrupted << "\nwtcheck: the report in " << out.string()
              << " holds what was judged before (marked interrupted)\n";
    return 2;
  }
  if (!res.gate_failed.empty()) {
    std::cerr << "wtcheck: gate failed: leaks in " << fmt::format("{}", fmt::join(res.gate_failed, ", ")) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_scene_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SceneOptions>();
  auto* s = app.add_subcommand("scene", "leak and closest-hit tests through a BVH: a scene file or --mesh");
  s->add_option("file", opts->file, "a wtcheck-scene/1 file (docs/scenes.md)");
  s->add_option("--mesh", opts->mesh,
                "shorthand: sphere:N or icosphere:N (about N triangles) or an OBJ, PLY or OFF file");
  s->add_option("--radius", opts->radius, "shorthand sphere radius (default 1)");
  s->add_option("--shift", opts->shift, "shorthand: move the mesh by X,Y,Z");
  s->add_option("--interior", opts->interior,
                "shorthand ray origin X,Y,Z before the shift (default: the sphere's center; required for files)");
  s->add_option("--rays", opts->rays, "rays per effect, kernel and traversal (default: the file's, or 1000000)");
  s->add_option("--kernels", opts->kernels,
                "comma-separated kernel names (also embree, embree_robust, cgal_aabb, tracer:NAME of a --tracer), or all");
  s->add_option("--traversals", opts->traversals, "standard, conservative, ize, or all");
  s->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  s->add_option("--seed", opts->seed, "ray seed (default: the file's, or 1)");
  s->add_option("--out", opts->out, "output folder")->capture_default_str();
  s->add_option("--shard", opts->shard, "run the I-th of N disjoint slices of every effect's rays (I/N, from 0)")
      ->capture_default_str();
  s->add_option("--gate", opts->gate, "kernel+traversal pairs that must not leak; exit 1 otherwise");
  s->add_option("--max-saved", opts->max_saved, "failing rays saved per effect, kernel and traversal (default 8)");
  s->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
