// `wtcheck scene --mesh sphere:N [--shift X,Y,Z] ...`: one interior_visibility effect
// on a procedural sphere (scene files come later; see the README).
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
#include "io/input_error.h"
#include "oracle/mesh_files.h"
#include "reports/scene_report.h"
#include "scene/interior_visibility.h"
#include "scene/meshes.h"

namespace wtcheck::cli {
namespace {

struct SceneOptions {
  std::string mesh, shift = "0,0,0", radius = "1", interior, rays = "1000000", kernels = "all",
                    traversals = "all", threads, out = "wtcheck-scene-out", gate, seed = "1";
};

double parse_number(const std::string& flag, const std::string& part) {
  char* stop = nullptr;
  const double x = std::strtod(part.c_str(), &stop);
  if (part.empty() || *stop != '\0' || !std::isfinite(x)) throw InputError(flag, "", "'" + part + "' is not a finite number");
  return x;
}

Vec3d parse_vec3(const std::string& flag, const std::string& text) {
  const auto parts = split_list(text);
  if (parts.size() != 3) throw InputError(flag, "", "expected three numbers X,Y,Z, got '" + text + "'");
  return Vec3d(parse_number(flag, parts[0]), parse_number(flag, parts[1]), parse_number(flag, parts[2]));
}

// The mesh: a procedural sphere, or a file through CGAL's readers, then the premise check.
Mesh load_mesh(const SceneOptions& o, const Vec3d& shift, double radius, std::string& description) {
  if (o.mesh.rfind("sphere:", 0) == 0) {
    const std::uint64_t tris = parse_count("--mesh", o.mesh.substr(7), 64'000'000);
    Mesh m = uv_sphere(tris, radius, shift);
    description = fmt::format("sphere:{} radius {} shift {},{},{}", m.faces.size(), radius, shift[0], shift[1], shift[2]);
    return m;
  }
  MeshFileResult file = read_mesh_file(o.mesh);
  if (!file.mesh) throw InputError(o.mesh, "", file.error);
  Mesh m = std::move(*file.mesh);
  for (Vec3f& v : m.vertices)
    for (int k = 0; k < 3; ++k) v[k] = float(double(v[k]) + shift[k]);
  const PremiseReport premise = check_closed_mesh(m);
  if (!premise.ok) throw InputError(o.mesh, "", "fails the closed-mesh premise (a leak count would mean nothing): " + premise.problem);
  description = fmt::format("{} ({} triangles) shift {},{},{}", o.mesh, m.faces.size(), shift[0], shift[1], shift[2]);
  return m;
}

int run(const SceneOptions& o) {
  const bool sphere = o.mesh.rfind("sphere:", 0) == 0;
  if (!sphere && o.interior.empty()) throw InputError("--interior", "", "required for a mesh file");
  const Vec3d shift = parse_vec3("--shift", o.shift);
  const double radius = parse_number("--radius", o.radius);
  if (!(radius > 0)) throw InputError("--radius", "", "must be positive");
  // For a file the interior point is in the file's coordinates, shifted with the mesh.
  const Vec3d interior = o.interior.empty() ? shift
                         : sphere           ? parse_vec3("--interior", o.interior)
                                            : parse_vec3("--interior", o.interior) + shift;
  VisibilityConfig cfg;
  cfg.rays = parse_count("--rays", o.rays, 10'000'000'000ull);
  cfg.seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  cfg.threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                  : unsigned(parse_count("--threads", o.threads, 256));
  // Registered kernels go through our traversals; scene-level kernels bring their own.
  std::vector<const KernelInfo*> kernels;
  std::vector<std::string> scene_kernels;
  if (o.kernels == "all") {
    kernels = parse_kernels("--kernels", "all");
    scene_kernels.assign(std::begin(kSceneKernels), std::end(kSceneKernels));
  } else {
    for (const std::string& name : split_list(o.kernels)) {
      if (is_scene_kernel(name))
        scene_kernels.push_back(name);
      else
        kernels.push_back(parse_kernels("--kernels", name).front());
    }
  }
  std::vector<TraversalKind> travs;
  if (o.traversals == "all") {
    travs.assign(std::begin(kTraversals), std::end(kTraversals));
  } else {
    for (const std::string& name : split_list(o.traversals)) {
      const auto t = traversal_from_string(name);
      if (!t) throw InputError("--traversals", "", "unknown traversal '" + name + "'; valid: all, standard, conservative, ize");
      travs.push_back(*t);
    }
  }
  std::vector<std::string> names;  // kernel+traversal of every tracer, in order
  for (const KernelInfo* k : kernels)
    for (TraversalKind t : travs) names.push_back(std::string(k->name) + "+" + std::string(to_string(t)));
  for (const std::string& k : scene_kernels) names.push_back(k + "+" + k);
  std::vector<std::string> gate;
  if (!o.gate.empty()) {
    for (const std::string& name : split_list(o.gate)) {
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw InputError("--gate", "", "'" + name + "' is not a kernel+traversal of this run");
      gate.push_back(name);
    }
  }
  cfg.origin = Vec3f(float(interior[0]), float(interior[1]), float(interior[2]));

  const auto t0 = std::chrono::steady_clock::now();
  std::string description;
  const Mesh mesh = load_mesh(o, shift, radius, description);
  const auto soup = mesh.triangles();
  const Bvh bvh = build_bvh(soup);
  SceneResult res;
  res.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.scene = description;
  res.triangles = soup.size();
  res.seed = cfg.seed;
  res.threads = cfg.threads;
  res.build = this_build();
  std::vector<std::unique_ptr<SceneTracer>> tracers;
  for (const KernelInfo* k : kernels)
    for (TraversalKind t : travs) tracers.push_back(make_bvh_tracer(bvh, *k, t));
  for (const std::string& k : scene_kernels) tracers.push_back(make_scene_kernel(k, soup));
  for (const auto& t : tracers) cfg.tracers.push_back(t.get());
  res.rows = run_interior_visibility(cfg);
  for (SceneRow& r : res.rows) r.scene = res.scene;
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.gate = gate;
  for (const SceneRow& r : res.rows)
    for (const std::string& g : gate)
      if (g == r.kernel + "+" + r.traversal && r.leaks > 0) res.gate_failed.push_back(g);
  std::cout << scene_summary(res);
  const std::filesystem::path out(o.out);
  write_file_atomic(out / "report.json", scene_report_to_json(res).dump(2) + "\n");
  write_file_atomic(out / "report.md", "```\n" + scene_summary(res) + "```\n");
  if (!res.gate_failed.empty()) {
    std::cerr << "wtcheck: gate failed: leaks in " << fmt::format("{}", fmt::join(res.gate_failed, ", ")) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_scene_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SceneOptions>();
  auto* s = app.add_subcommand("scene", "leak test: rays from inside a closed mesh through a BVH");
  s->add_option("--mesh", opts->mesh, "sphere:N (a UV sphere of about N triangles) or an OBJ, PLY or OFF file")
      ->required();
  s->add_option("--radius", opts->radius, "sphere radius")->capture_default_str();
  s->add_option("--shift", opts->shift, "sphere center X,Y,Z")->capture_default_str();
  s->add_option("--interior", opts->interior, "ray origin X,Y,Z (default: the sphere's center; required for files)");
  s->add_option("--rays", opts->rays, "rays per kernel and traversal")->capture_default_str();
  s->add_option("--kernels", opts->kernels, "comma-separated kernel names (also embree, embree_robust), or all")
      ->capture_default_str();
  s->add_option("--traversals", opts->traversals, "standard, conservative, ize, or all")->capture_default_str();
  s->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  s->add_option("--seed", opts->seed, "ray seed")->capture_default_str();
  s->add_option("--out", opts->out, "output folder")->capture_default_str();
  s->add_option("--gate", opts->gate, "kernel+traversal pairs that must not leak; exit 1 otherwise");
  s->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
