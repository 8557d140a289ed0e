#include "bench/bench_setup.h"

#include "adapters/adapters.h"
#include "oracle/cgal_baseline.h"
#include "oracle/oracle.h"
#include "scene/abi_tracer.h"
#include "scene/effects.h"
#include "scene/meshes.h"

namespace wtcheck::bench {
namespace {

constexpr SphereSpec kSpheres[] = {{"Sphere40k", 40000, 0.0},
                                   {"Shifted40k", 40000, 1000.0},
                                   {"Sphere4M", 4000000, 0.0},
                                   {"Shifted4M", 4000000, 1000.0}};

}  // namespace

GeneratorCases make_cases(const GeneratorInfo& g, std::uint64_t seed, std::uint64_t count) {
  GeneratorCases out;
  out.generator = &g;
  out.cases.resize(count);
  out.columns.resize(count);
  oracle::Stats stats;
  for (std::uint64_t i = 0; i < count; ++i) {
    Case& c = out.cases[i];
    g.fill(seed, i, c);
    out.columns[i].assign(c.triangles);
    out.pairs += c.triangles.size();
    for (const Triangle& t : c.triangles)
      out.cgal_disagreements += oracle::is_hit(oracle::classify(c.ray, t, stats).category) != cgal_do_intersect(c.ray, t);
  }
  return out;
}

std::span<const SphereSpec> sphere_specs(bool all) {
  return std::span<const SphereSpec>(kSpheres, all ? 4 : 2);
}

std::unique_ptr<SphereScene> make_sphere(const SphereSpec& spec, std::span<const KernelInfo* const> kernels,
                                         std::uint64_t rays, std::uint64_t seed) {
  auto s = std::make_unique<SphereScene>();
  s->spec = spec;
  s->mesh = uv_sphere(spec.triangles, 1.0, Vec3d(spec.shift, 0, 0));
  const std::vector<Triangle> soup = s->mesh.triangles();
  s->triangles = soup.size();
  s->bvh = build_bvh(soup);
  for (const KernelInfo* k : kernels)
    for (TraversalKind t : kTraversals) s->tracers.push_back(make_bvh_tracer(s->bvh, *k, t));
  for (const char* name : kSceneKernels) s->tracers.push_back(make_scene_kernel(name, soup));
  for (const AdapterInfo& a : adapters()) s->tracers.push_back(a.make(s->mesh));
  for (const TracerPlugin* p : tracer_plugins()) s->tracers.push_back(make_user_tracer(*p, s->mesh));
  EffectConfig e;
  e.kind = EffectKind::interior_visibility;
  e.origins = {Vec3f(float(spec.shift), 0.0f, 0.0f)};
  e.seed = seed;
  s->rays.reserve(rays);
  for (std::uint64_t i = 0; i < rays; ++i) s->rays.push_back(effect_ray(e, i));
  return s;
}

std::string tracer_name(const SceneTracer& t) {
  std::string s = t.kernel();
  s.append("+").append(t.traversal());
  return s;
}

}  // namespace wtcheck::bench
