#include "cli/scene_rebuild.h"

#include <fmt/format.h>

#include "adapters/adapters.h"
#include "bvh/bvh.h"
#include "geometry/fingerprint.h"
#include "io/case_io.h"
#include "io/input_error.h"
#include "kernels/registry.h"
#include "scene/abi_tracer.h"
#include "scene/effects.h"
#include "scene/parity_effect.h"
#include "scene/ray_oracle.h"
#include "scene/scene_file.h"
#include "scene/secondary_effect.h"

namespace wtcheck::cli {
namespace {

// The tracer a scene row names, built over the rebuilt scene; null with `why` when this
// run cannot build it.
std::unique_ptr<SceneTracer> named_tracer(const SceneRecord& rec, const IndexedMesh& mesh,
                                          const std::vector<Triangle>& soup, const Bvh& bvh, std::string& why) {
  if (const auto kind = traversal_from_string(rec.traversal)) {
    const KernelInfo* k = find_kernel(rec.kernel);
    if (k) return make_bvh_tracer(bvh, *k, *kind);
    why = fmt::format("kernel {} is not registered in this run (a plugin: or cmd: kernel needs its flag again)", rec.kernel);
    return nullptr;
  }
  if (is_scene_kernel(rec.kernel)) return make_scene_kernel(rec.kernel, soup);
  if (const AdapterInfo* a = find_adapter(rec.kernel)) return a->make(mesh);
  if (rec.kernel.rfind(kTracerPrefix, 0) == 0) {
    if (const TracerPlugin* p = find_tracer_plugin(rec.kernel)) return make_user_tracer(*p, mesh);
    why = fmt::format("{} is not loaded: pass --tracer PATH.so or --tracer-cmd {}=COMMAND", rec.kernel,
                      rec.kernel.substr(std::string(kTracerPrefix).size()));
    return nullptr;
  }
  why = fmt::format("{} is not a ray caster this build has (an adapter compiled without its package?)", rec.kernel);
  return nullptr;
}

}  // namespace

RebuiltTrace replay_on_whole_scene(const Case& c, const std::string& source) {
  RebuiltTrace r;
  const SceneRecord& rec = *c.scene;
  r.kernel = rec.kernel;
  r.traversal = rec.traversal;
  if (rec.geometry.empty()) {
    r.why = "the case records no geometry (saved by an older wtcheck)";
    return r;
  }
  const auto effect = effect_from_string(rec.effect);
  if (!effect) throw InputError(source, "scene.effect", "unknown effect " + quote_input(rec.effect));
  const GeometrySpec g = geometry_from_json(nlohmann::json::parse(rec.geometry), source, "scene.geometry", {});
  std::string described;
  const IndexedMesh mesh = load_geometry(g, source, described);
  if (mesh_fingerprint(mesh) != rec.mesh_hash)
    throw InputError(source, "scene.mesh_hash",
                     fmt::format("the rebuilt mesh ({}) has fingerprint {}, the case recorded {}: the mesh changed",
                                 described, mesh_fingerprint(mesh), rec.mesh_hash));
  const std::vector<Triangle> soup = mesh.triangles();
  const Bvh bvh = build_bvh(soup);
  const auto tracer = named_tracer(rec, mesh, soup, bvh, r.why);
  if (!tracer) return r;
  r.rebuilt = true;
  r.library = tracer->library();
  oracle::Stats stats;
  RayAnalysis a;
  analyze_ray(bvh, c.ray, stats, a);
  if (*effect == EffectKind::secondary_visibility) {
    // The primary ray, its hit, the recorded secondary direction, the policy's spawn and
    // the secondary trace, judged as the effect judged them.
    if (!rec.primary) throw InputError(source, "scene.secondary", "a secondary_visibility case needs its primary ray");
    const SpawnPolicy policy = parse_spawn_policy(rec.policy, source, "scene.secondary.policy");
    const SecondaryDirection dir = parse_secondary_direction(rec.direction, source, "scene.secondary.direction");
    const std::vector<std::uint32_t> bvh_index = leaf_order_index(bvh);
    KernelStats ks;
    TraversalStats ts;
    const auto primary_hit = tracer->trace(*rec.primary, ts, ks);
    const SecondaryLine line = secondary_line(bvh, bvh_index, *tracer, *rec.primary, primary_hit, dir, c.seed,
                                              rec.ray_index, c.ray.dir);
    if (!line.judged) {
      r.finding = "";
      r.fails_as_recorded = false;
      r.why = "the primary ray's hit is not judged on this rebuild";
      return r;
    }
    const SecondarySample s = judge_spawn(bvh, bvh_index, *tracer, line, policy);
    r.hit = s.hit && !s.invalid_hit;
    r.invalid = s.invalid_hit;
    if (s.hit) {
      r.triangle = s.hit->triangle;
      r.t = s.hit->t;
    }
    r.finding = s.verdict();
    // The same spawned ray, bit for bit, and the same verdict.
    const bool same_ray = s.spawned && s.secondary.org == c.ray.org && s.secondary.dir == c.ray.dir &&
                          s.secondary.tnear == c.ray.tnear;
    r.fails_as_recorded = same_ray && r.finding == rec.finding;
    return r;
  }
  if (*effect == EffectKind::hit_parity) {
    // Every hit, judged as the effect judged it.
    std::vector<TraceResult> listed;
    if (!tracer->all_hits(c.ray, listed)) {
      r.rebuilt = false;
      r.why = "the tracer cannot list every hit";
      return r;
    }
    std::vector<std::uint32_t> at;
    for (const TraceResult& h : listed) {
      if (h.triangle >= soup.size() || !(h.t > c.ray.tnear && h.t < c.ray.tfar)) {
        r.invalid = true;
        continue;
      }
      for (std::uint32_t i = 0; i < bvh.order.size(); ++i)
        if (bvh.order[i] == h.triangle) at.push_back(i);
    }
    r.hit = !at.empty();
    r.hits = at.size();
    const ParityVerdict v = judge_parity(bvh, c.ray, a, at, stats);
    r.finding = v.parity_error ? "parity_error" : "";
    r.fails_as_recorded = r.finding == rec.finding;
    return r;
  }
  KernelStats ks;
  TraversalStats ts;
  const auto h = tracer->trace(c.ray, ts, ks);
  std::optional<std::uint32_t> at;
  if (h) {
    r.hit = true;
    r.triangle = h->triangle;
    r.t = h->t;
    r.invalid = h->triangle >= soup.size() || !(h->t > c.ray.tnear && h->t < c.ray.tfar);
    if (!r.invalid)
      for (std::uint32_t i = 0; i < bvh.order.size(); ++i)
        if (bvh.order[i] == h->triangle) at = i;
  }
  const char* f = judge_ray(*effect, &a, at, tracer->culls_backfaces());
  r.finding = f ? f : (r.invalid ? "invalid_hit" : "");
  r.fails_as_recorded = r.finding == rec.finding;
  return r;
}

nlohmann::json to_json(const RebuiltTrace& r) {
  nlohmann::json j = {{"rebuilt", r.rebuilt}, {"kernel", r.kernel}, {"traversal", r.traversal}};
  if (!r.rebuilt) {
    j["why"] = r.why;
    return j;
  }
  j["library"] = r.library;
  j["hit"] = r.hit;
  j["triangle"] = r.hit ? nlohmann::json(r.triangle) : nlohmann::json(nullptr);
  j["t"] = r.hit ? nlohmann::json(hex_float(r.t)) : nlohmann::json(nullptr);
  j["invalid"] = r.invalid;
  if (r.hits) j["hits"] = *r.hits;
  j["finding"] = r.finding;
  j["fails_as_recorded"] = r.fails_as_recorded;
  return j;
}

}  // namespace wtcheck::cli
