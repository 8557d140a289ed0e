// run_secondary_effect: the secondary_visibility effect over threads and chunks of primary
// rays, one row per tracer, direction and policy.
#include <algorithm>
#include <stdexcept>

#include "scene/chunked_run.h"
#include "scene/effects.h"
#include "scene/ray_oracle.h"
#include "scene/scene_cases.h"

namespace wtcheck {
namespace {

constexpr std::uint64_t kChunk = 256;

struct Tally {
  SceneRow row;
  std::vector<std::pair<std::uint64_t, std::string>> failures;
};

void count(SceneRow& row, const SecondarySample& s) {
  ++row.secondary_rays;
  if (!s.spawned) {
    ++row.unspawned;
    return;
  }
  ++row.rays;
  row.seconds += s.seconds;
  row.invalid_hits += s.invalid_hit;
  row.origins_inside += s.origin_inside;
  row.self_hits += s.finding == SecondaryFinding::self_hit;
  row.skipped_hits += s.finding == SecondaryFinding::skipped_hit;
  row.missed_hits += s.finding == SecondaryFinding::missed_hit;
  row.false_hits += s.finding == SecondaryFinding::false_hit;
}

}  // namespace

EffectResult run_secondary_effect(const EffectConfig& cfg) {
  if (!cfg.bvh || cfg.bvh->triangles.empty()) throw std::invalid_argument("run_secondary_effect: needs the scene's BVH");
  const std::vector<SpawnPolicy> policies = cfg.policies.empty() ? default_policies() : cfg.policies;
  const std::vector<SecondaryDirection> directions = cfg.directions.empty() ? default_directions() : cfg.directions;
  const Bvh& bvh = *cfg.bvh;
  const std::vector<std::uint32_t> bvh_index = leaf_order_index(bvh);
  // Tracers that cull report front faces only: the line's first hit need not be theirs.
  std::vector<std::size_t> judged;
  for (std::size_t c = 0; c < cfg.tracers.size(); ++c)
    if (!cfg.tracers[c]->culls_backfaces()) judged.push_back(c);
  const std::size_t nd = directions.size(), np = policies.size();
  const std::size_t nrows = judged.size() * nd * np;
  const unsigned threads = std::max(1u, cfg.threads);
  std::vector<std::vector<Tally>> tallies(threads, std::vector<Tally>(nrows));
  const std::uint64_t ray_end = std::min(cfg.ray_end, cfg.rays);
  const std::exception_ptr error = run_chunks(threads, cfg.ray_begin, ray_end, kChunk, [&](unsigned tid, std::uint64_t first, std::uint64_t n) {
        for (std::uint64_t i = first; i < first + n; ++i) {
          const Ray primary = secondary_primary_ray(bvh, cfg.seed, i);
          for (std::size_t j = 0; j < judged.size(); ++j) {
            const SceneTracer& tracer = *cfg.tracers[judged[j]];
            KernelStats ks;
            TraversalStats ts;
            const std::optional<TraceResult> hit = tracer.trace(primary, ts, ks);
            for (std::size_t d = 0; d < nd; ++d) {
              const SecondaryLine line = secondary_line(bvh, bvh_index, tracer, primary, hit, directions[d], cfg.seed, i);
              if (!line.judged) continue;
              for (std::size_t p = 0; p < np; ++p) {
                Tally& t = tallies[tid][(j * nd + d) * np + p];
                const SecondarySample s = judge_spawn(bvh, bvh_index, tracer, line, policies[p]);
                count(t.row, s);
                const std::string v = s.verdict();
                if (!v.empty() && t.failures.size() < cfg.max_saved) t.failures.emplace_back(i, v);
              }
            }
          }
        }
      });
  if (error && !cfg.keep_partial) std::rethrow_exception(error);

  EffectResult res;
  res.error = error;
  res.rows.resize(nrows);
  res.saved.resize(nrows);
  for (std::size_t j = 0; j < judged.size(); ++j)
    for (std::size_t d = 0; d < nd; ++d)
      for (std::size_t p = 0; p < np; ++p) {
        const std::size_t k = (j * nd + d) * np + p;
        const SceneTracer& tracer = *cfg.tracers[judged[j]];
        SceneRow& r = res.rows[k];
        r.kernel = tracer.kernel();
        r.traversal = tracer.traversal();
        r.library = tracer.library();
        r.effect = std::string(to_string(cfg.kind));
        r.counted = false;
        r.judged_secondary = true;
        r.policy = policies[p].text;
        r.direction = directions[d].text;
        std::vector<std::pair<std::uint64_t, std::string>> failures;
        for (const auto& per_thread : tallies) {
          r.add_counts(per_thread[k].row);
          failures.insert(failures.end(), per_thread[k].failures.begin(), per_thread[k].failures.end());
        }
        std::sort(failures.begin(), failures.end());
        if (failures.size() > cfg.max_saved) failures.resize(cfg.max_saved);
        if (error) failures.clear();
        for (const auto& [index, finding] : failures) {
          // Re-shot: the primary, its line and the spawned ray, exactly as counted.
          const Ray primary = secondary_primary_ray(bvh, cfg.seed, index);
          KernelStats ks;
          TraversalStats ts;
          const auto hit = tracer.trace(primary, ts, ks);
          const SecondaryLine line = secondary_line(bvh, bvh_index, tracer, primary, hit, directions[d], cfg.seed, index);
          const SecondarySample s = judge_spawn(bvh, bvh_index, tracer, line, policies[p]);
          RayAnalysis a;
          oracle::Stats again;
          analyze_ray(bvh, s.secondary, again, a);
          SceneRecord rec;
          rec.scene = cfg.scene;
          rec.effect = r.effect;
          rec.kernel = r.kernel;
          rec.traversal = r.traversal;
          rec.finding = s.verdict();
          rec.ray_index = index;
          rec.geometry = cfg.geometry;
          rec.mesh_hash = cfg.mesh_hash;
          rec.primary = primary;
          rec.policy = r.policy;
          rec.direction = r.direction;
          const bool valid = s.hit && !s.invalid_hit;
          res.saved[k].push_back(scene_case(bvh, s.secondary, a, valid ? std::optional(bvh_index[s.hit->triangle]) : std::nullopt, rec));
          res.saved[k].back().seed = cfg.seed;
          r.saved.push_back({index, finding, ""});
        }
        r.max_saved = cfg.max_saved;
        r.saved_cases = res.saved[k].size();
      }
  return res;
}

}  // namespace wtcheck
