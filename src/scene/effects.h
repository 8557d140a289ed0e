// The effects a scene declares (docs/scenes.md). Only these are simulated: no shading,
// no image, just rays and what they must hit.
//  - interior_visibility: rays from interior points in uniform random directions; a
//    miss is a leak (the paper's Table 2 false negatives). For a tracer that culls back
//    faces, only a ray with a robust front-face hit must hit (the oracle decides).
//  - exact_closest_hit: the same rays, and each reported closest hit judged against the
//    exact oracle over every triangle the ray may meet: wrong_closest and the t error.
//  - grazing_visibility: rays nearly tangent to the surface at sampled points (interior,
//    edge or vertex of a face; tilted into or out of it by 0 to 1e-2 radians); a ray
//    with a robust hit must hit, a ray whose every candidate is a robust miss must miss.
//  - hit_parity: rays from uniform points of the scene's box (grown by a tenth on every
//    side) in random directions; each tracer that can list every hit and does not cull
//    is asked for all of them, and their count's parity must be the point's side
//    (scene/parity_effect.h): parity errors, extra and missing hits.
//  - secondary_visibility: from each primary hit (rays as hit_parity's, their own
//    stream), secondary rays in declared directions spawned with declared policies and
//    traced by the same tracer (scene/secondary_effect.h): self hits, skipped hits, origins
//    inside. One row per tracer, direction and policy; tracers that cull are not judged.
// Every effect counts invalid hits (an index out of range, a NaN t, a t outside the
// ray's range) and judges them as misses. Ray i comes from its own RNG, so counts do not
// depend on the thread count.
#pragma once

#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/case.h"
#include "oracle/oracle.h"
#include "scene/ray_oracle.h"
#include "scene/scene_results.h"
#include "scene/secondary_effect.h"
#include "scene/spawn.h"
#include "scene/tracer.h"

namespace wtcheck {

enum class EffectKind { interior_visibility, exact_closest_hit, grazing_visibility, hit_parity, secondary_visibility };
inline constexpr EffectKind kEffects[] = {EffectKind::interior_visibility, EffectKind::exact_closest_hit,
                                          EffectKind::grazing_visibility, EffectKind::hit_parity,
                                          EffectKind::secondary_visibility};
// Whether the effect's rays start at the scene's interior origins.
inline bool uses_origins(EffectKind e) {
  return e == EffectKind::interior_visibility || e == EffectKind::exact_closest_hit;
}
std::string_view to_string(EffectKind e);
std::optional<EffectKind> effect_from_string(std::string_view s);

struct EffectConfig {
  EffectKind kind = EffectKind::interior_visibility;
  // The scene as our BVH sees it: the exact side prunes with it and saved cases record
  // its leaves. Required for exact_closest_hit, grazing_visibility and saving cases.
  const Bvh* bvh = nullptr;
  std::size_t triangles = 0;   // input triangles, when there is no `bvh` (valid hit indices)
  std::vector<Vec3f> origins;  // interior effects: ray i starts at origins[i % size]
  std::uint64_t rays = 0;
  // Shoot only rays [ray_begin, min(ray_end, rays)) (a shard of the effect's rays).
  std::uint64_t ray_begin = 0, ray_end = UINT64_MAX;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::vector<const SceneTracer*> tracers;
  std::size_t max_saved = 0;  // failing rays saved per tracer, lowest ray indices first
  std::string scene;          // description, recorded in saved cases
  // The whole scene, recorded in saved cases so that a replay can rebuild it for a tracer
  // (SceneRecord::geometry and mesh_hash); empty when the mesh has no scene-file form.
  std::string geometry, mesh_hash;
  // A tracer that fails (a peer that dies, hangs or writes garbage) stops every worker.
  // false: run_effect rethrows its error. true: run_effect returns the rows of what was
  // judged before (each row counts the rays it judged) with `error` set, and saves nothing.
  bool keep_partial = false;
  // secondary_visibility: the spawn policies and directions (each at least one).
  std::vector<SpawnPolicy> policies;
  std::vector<SecondaryDirection> directions;
};

struct EffectResult {
  // In the order of `tracers` (secondary_visibility: tracer, then direction, then policy).
  std::vector<SceneRow> rows;
  std::vector<std::vector<Case>> saved;    // per row, by ray index
  oracle::Stats oracle;
  std::exception_ptr error;  // set only with EffectConfig::keep_partial
};

// The one judge of a scene ray: what a tracer's answer `hit` (a Bvh::triangles index, or
// none) is under `kind`, given the oracle's analysis of the ray. `a` may be null only for
// interior_visibility with a tracer that does not cull (any miss is a leak there).
// Returns "leak", "wrong_closest", "false_hit", or nullptr for a correct answer; `ob`
// receives the obligation when the analysis was consulted.
const char* judge_ray(EffectKind kind, const RayAnalysis* a, std::optional<std::uint32_t> hit, bool cull,
                      RayObligation* ob = nullptr);

// Ray i of an effect, exactly as run_effect shoots it.
Ray effect_ray(const EffectConfig& cfg, std::uint64_t i);

EffectResult run_effect(const EffectConfig& cfg);
// The secondary_visibility part of run_effect (scene/secondary_run.cpp).
EffectResult run_secondary_effect(const EffectConfig& cfg);

// The shorthand of the paper-table: one interior point, no oracle, nothing saved.
struct VisibilityConfig {
  Vec3f origin;
  std::uint64_t rays = 0;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::vector<const SceneTracer*> tracers;
  std::size_t triangles = 0;  // input triangles (valid hit indices)
};
std::vector<SceneRow> run_interior_visibility(const VisibilityConfig& cfg);

}  // namespace wtcheck
