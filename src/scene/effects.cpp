#include "scene/effects.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "generators/rng.h"
#include "geometry/float_bits.h"
#include "scene/chunked_run.h"
#include "scene/parity_effect.h"
#include "scene/ray_oracle.h"
#include "scene/sampling.h"
#include "scene/scene_cases.h"

namespace wtcheck {
namespace {

constexpr std::uint64_t kChunk = 4096;

Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return Vec3d(v[0] / l, v[1] / l, v[2] / l);
}

// A ray nearly tangent to the surface at a point of a random face: the point is inside
// the face, on one of its edges or at one of its vertices (a third each); the direction
// lies in the face's plane, tilted towards the inside (against the outward normal) or the
// outside by 0 (a quarter of the rays) or a log-uniform angle in [1e-9, 1e-2]; the origin
// is half the scene diagonal back along the direction.
Ray grazing_ray(const Bvh& bvh, std::uint64_t seed, std::uint64_t i) {
  Rng r = case_rng(seed, "grazing_visibility", i);
  const Triangle& tri = bvh.triangles[std::size_t(r.integer(0, std::int64_t(bvh.triangles.size()) - 1))];
  const Vec3d a = to_double(tri[0]), b = to_double(tri[1]), c = to_double(tri[2]);
  double w[3];
  switch (r.integer(0, 2)) {
    case 0: {  // inside: uniform barycentrics
      const double s = std::sqrt(r.unit()), t = r.unit();
      w[0] = 1 - s, w[1] = s * (1 - t), w[2] = s * t;
      break;
    }
    case 1: {  // on an edge
      const int e = int(r.integer(0, 2));
      const double t = r.unit();
      w[e] = 0, w[(e + 1) % 3] = t, w[(e + 2) % 3] = 1 - t;
      break;
    }
    default: {  // at a vertex
      const int v = int(r.integer(0, 2));
      w[0] = w[1] = w[2] = 0;
      w[v] = 1;
    }
  }
  const Vec3d p(w[0] * a[0] + w[1] * b[0] + w[2] * c[0], w[0] * a[1] + w[1] * b[1] + w[2] * c[1],
                w[0] * a[2] + w[1] * b[2] + w[2] * c[2]);
  const Vec3d n = unit(cross(b - a, c - a));
  Vec3d t0 = random_direction(r);
  const Vec3d tangent = unit(t0 - dot(t0, n) * n);
  double tilt = 0.0;
  if (r.integer(0, 3) != 0) tilt = (r.coin() ? 1.0 : -1.0) * std::pow(10.0, r.uniform(-9, -2));
  const Vec3d dir = std::cos(tilt) * tangent - std::sin(tilt) * n;
  const Vec3d diag = to_double(bvh.bounds().hi) - to_double(bvh.bounds().lo);
  const double back = 0.5 * std::sqrt(dot(diag, diag));
  return Ray{to_float(p - back * dir), to_float(dir), 0.0f, INFINITY};
}

// A hit_parity ray: from a uniform point of the scene's box grown by a tenth of its size
// on every side, in a uniformly random direction, over (0, inf).
Ray parity_ray(const Bvh& bvh, std::uint64_t seed, std::uint64_t i) {
  Rng r = case_rng(seed, "hit_parity", i);
  return ray_from_grown_box(bvh, r);
}

// Whether a tracer takes part in hit_parity: it lists every hit and does not cull (a
// culling tracer's front-face hits have no parity to keep).
bool judges_parity(const SceneTracer& t, const Ray& probe) {
  std::vector<TraceResult> out;
  return !t.culls_backfaces() && t.all_hits(probe, out);
}

// interior_visibility needs the oracle only for tracers that cull back faces: from inside
// a closed outward-facing mesh every face is seen from the back, so such a tracer must hit
// only where a robust front-face hit exists.
bool needs_oracle(const EffectConfig& cfg) {
  if (cfg.kind != EffectKind::interior_visibility) return true;
  for (const SceneTracer* t : cfg.tracers)
    if (t->culls_backfaces()) return true;
  return false;
}

// A reported hit that cannot be one: an index out of range, a NaN t or a t outside the
// ray's open range.
bool invalid_hit(const TraceResult& h, const Ray& ray, std::size_t triangles) {
  return h.triangle >= triangles || !(h.t > ray.tnear && h.t < ray.tfar);
}

// Per thread and tracer: counts, and the first failing ray indices (a thread takes chunks
// in increasing order, so its first `max_saved` failures are its lowest).
struct Tally {
  SceneRow row;
  std::vector<std::pair<std::uint64_t, std::string>> failures;
};

}  // namespace

std::string_view to_string(EffectKind e) {
  switch (e) {
    case EffectKind::interior_visibility: return "interior_visibility";
    case EffectKind::exact_closest_hit: return "exact_closest_hit";
    case EffectKind::grazing_visibility: return "grazing_visibility";
    case EffectKind::hit_parity: return "hit_parity";
    case EffectKind::secondary_visibility: return "secondary_visibility";
  }
  return "interior_visibility";
}

std::optional<EffectKind> effect_from_string(std::string_view s) {
  for (EffectKind e : kEffects)
    if (to_string(e) == s) return e;
  return std::nullopt;
}

const char* judge_ray(EffectKind kind, const RayAnalysis* a, std::optional<std::uint32_t> hit, bool cull,
                      RayObligation* ob) {
  RayObligation local;
  RayObligation& o = ob ? *ob : local;
  // Without culling, every ray from inside a closed mesh crosses it: a miss is a leak,
  // and any hit is visibility enough.
  if (kind == EffectKind::interior_visibility && !cull) return hit ? nullptr : "leak";
  if (kind == EffectKind::exact_closest_hit && !cull && !hit) return "leak";
  if (!a) throw std::invalid_argument("judge_ray: this judgement needs the oracle's analysis of the ray");
  o = obligation(*a, cull);
  switch (kind) {
    case EffectKind::interior_visibility:
      return !hit && o.must_hit ? "leak" : nullptr;
    case EffectKind::exact_closest_hit:
      if (!hit) return o.must_hit ? "leak" : nullptr;
      return acceptable_closest(*a, *hit, cull) ? nullptr : "wrong_closest";
    case EffectKind::grazing_visibility:
      if (o.must_hit && !hit) return "leak";
      if (o.must_miss && hit) return "false_hit";
      return nullptr;
    case EffectKind::hit_parity:
      throw std::invalid_argument("judge_ray: hit_parity judges every hit of a ray (judge_parity)");
    case EffectKind::secondary_visibility:
      throw std::invalid_argument("judge_ray: secondary_visibility judges spawned rays (judge_spawn)");
  }
  return nullptr;
}

Ray effect_ray(const EffectConfig& cfg, std::uint64_t i) {
  if (cfg.kind == EffectKind::grazing_visibility) return grazing_ray(*cfg.bvh, cfg.seed, i);
  if (cfg.kind == EffectKind::hit_parity) return parity_ray(*cfg.bvh, cfg.seed, i);
  if (cfg.kind == EffectKind::secondary_visibility) return secondary_primary_ray(*cfg.bvh, cfg.seed, i);
  // The interior effects share their ray stream, so exact_closest_hit judges the very
  // rays interior_visibility counts leaks on.
  Rng r = case_rng(cfg.seed, "interior_visibility", i);
  return Ray{cfg.origins[i % cfg.origins.size()], to_float(random_direction(r)), 0.0f, INFINITY};
}

EffectResult run_effect(const EffectConfig& cfg) {
  if (cfg.kind == EffectKind::secondary_visibility) return run_secondary_effect(cfg);
  using Clock = std::chrono::steady_clock;
  const bool oracle_needed = needs_oracle(cfg);
  if ((oracle_needed || cfg.max_saved > 0) && (!cfg.bvh || cfg.bvh->triangles.empty()))
    throw std::invalid_argument("run_effect: this effect needs the scene's BVH");
  if (uses_origins(cfg.kind) && cfg.origins.empty())
    throw std::invalid_argument("run_effect: interior effects need at least one origin");
  const std::size_t nt = cfg.tracers.size();
  // Tracers report indices into the input triangles.
  const std::size_t triangles = cfg.bvh ? cfg.bvh->order.size() : cfg.triangles;
  const unsigned threads = std::max(1u, cfg.threads);
  // Bvh::triangles index of each input triangle (tracers report input indices).
  const std::vector<std::uint32_t> bvh_index = cfg.bvh ? leaf_order_index(*cfg.bvh) : std::vector<std::uint32_t>();
  std::vector<std::vector<Tally>> tallies(threads, std::vector<Tally>(nt));
  std::vector<oracle::Stats> ostats(threads);
  const std::uint64_t ray_end = std::min(cfg.ray_end, cfg.rays);
  std::vector<char> parity_tracer(nt, 0);
  if (cfg.kind == EffectKind::hit_parity)
    for (std::size_t c = 0; c < nt; ++c) parity_tracer[c] = judges_parity(*cfg.tracers[c], effect_ray(cfg, 0));
  // Per thread: the chunk's rays, analyses and answers, reused from chunk to chunk.
  struct Buffers {
    std::vector<Ray> rays;
    std::vector<RayAnalysis> analyses;
    std::vector<std::optional<TraceResult>> hits;
    std::vector<char> invalid;
    std::vector<TraceResult> listed;
    std::vector<std::uint32_t> listed_at;
  };
  std::vector<Buffers> buffers(threads);
  const std::exception_ptr error = run_chunks(threads, cfg.ray_begin, ray_end, kChunk, [&](unsigned tid, std::uint64_t first, std::uint64_t n) {
        auto& [rays, analyses, hits, invalid, listed, listed_at] = buffers[tid];
        rays.resize(n);
        for (std::uint64_t i = 0; i < n; ++i) rays[i] = effect_ray(cfg, first + i);
        if (oracle_needed) {
          analyses.resize(n);
          for (std::uint64_t i = 0; i < n; ++i) analyze_ray(*cfg.bvh, rays[i], ostats[tid], analyses[i]);
        }
        if (cfg.kind == EffectKind::hit_parity) {
          for (std::size_t step = 0; step < nt; ++step) {
            const std::size_t c = (step + first / kChunk) % nt;
            if (!parity_tracer[c]) continue;
            Tally& tally = tallies[tid][c];
            SceneRow& row = tally.row;
            for (std::uint64_t i = 0; i < n; ++i) {
              const auto t0 = Clock::now();
              cfg.tracers[c]->all_hits(rays[i], listed);
              row.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
              listed_at.clear();
              for (const TraceResult& h : listed)
                if (invalid_hit(h, rays[i], triangles)) ++row.invalid_hits;
                else listed_at.push_back(bvh_index[h.triangle]);
              ++row.rays;
              const ParityVerdict v = judge_parity(*cfg.bvh, rays[i], analyses[i], listed_at, ostats[tid]);
              if (!v.judged) continue;
              ++row.parity_judged;
              row.extra_hits += v.extra;
              row.missing_hits += v.missing;
              if (!v.parity_error) continue;
              ++row.parity_errors;
              if (tally.failures.size() < cfg.max_saved) tally.failures.emplace_back(first + i, "parity_error");
            }
          }
          return;
        }
        hits.resize(n);
        // Every tracer traces the same rays, one after the other, timed alone; the
        // order rotates from chunk to chunk so that no tracer always goes first.
        for (std::size_t step = 0; step < nt; ++step) {
          const std::size_t c = (step + first / kChunk) % nt;
          Tally& tally = tallies[tid][c];
          SceneRow& row = tally.row;
          const bool cull = cfg.tracers[c]->culls_backfaces();
          KernelStats ks;
          TraversalStats ts;
          const auto t0 = Clock::now();
          cfg.tracers[c]->trace_many(std::span(rays.data(), n), std::span(hits.data(), n), ts, ks);
          row.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
          invalid.assign(n, 0);
          for (std::uint64_t i = 0; i < n; ++i)
            if (hits[i] && invalid_hit(*hits[i], rays[i], triangles)) {
              ++row.invalid_hits;
              invalid[i] = 1;
              hits[i].reset();
            }
          row.rays += n;
          row.box_tests += ts.box_tests;
          row.triangle_tests += ts.triangle_tests;
          row.fallbacks += ks.fallbacks;
          for (std::uint64_t i = 0; i < n; ++i) {
            const auto& h = hits[i];
            const RayAnalysis* a = oracle_needed ? &analyses[i] : nullptr;
            const std::optional<std::uint32_t> at =
                h ? std::optional(cfg.bvh ? bvh_index[h->triangle] : h->triangle) : std::nullopt;
            RayObligation ob;
            const char* finding = judge_ray(cfg.kind, a, at, cull, &ob);
            if (cfg.kind == EffectKind::grazing_visibility) {
              row.must_hit += ob.must_hit;
              row.must_miss += ob.must_miss;
            }
            if (cfg.kind == EffectKind::exact_closest_hit && h && !finding && a->closest_t) {
              const std::uint64_t e = ulps_between(h->t, *a->closest_t);
              row.t_error_max_ulps = std::max(row.t_error_max_ulps, e);
              row.t_error_sum_ulps += double(e);
              ++row.t_error_count;
            }
            // An invalid answer that is not also a leak is saved as what it is.
            if (!finding && invalid[i]) finding = "invalid_hit";
            if (!finding) continue;
            const std::string f = finding;
            if (f == "leak") ++row.leaks;
            if (f == "wrong_closest") ++row.wrong_closest;
            if (f == "false_hit") ++row.false_hits;
            if (tally.failures.size() < cfg.max_saved) tally.failures.emplace_back(first + i, f);
          }
        }
      });
  if (error && !cfg.keep_partial) std::rethrow_exception(error);

  EffectResult res;
  res.error = error;
  res.rows.resize(nt);
  res.saved.resize(nt);
  for (const oracle::Stats& s : ostats) res.oracle += s;
  for (std::size_t c = 0; c < nt; ++c) {
    SceneRow& r = res.rows[c];
    r.kernel = cfg.tracers[c]->kernel();
    r.traversal = cfg.tracers[c]->traversal();
    r.counted = cfg.tracers[c]->counts_tests();
    r.library = cfg.tracers[c]->library();
    r.effect = std::string(to_string(cfg.kind));
    r.judged_closest = cfg.kind == EffectKind::exact_closest_hit;
    r.judged_grazing = cfg.kind == EffectKind::grazing_visibility;
    r.judged_parity = parity_tracer[c] != 0;
    std::vector<std::pair<std::uint64_t, std::string>> failures;
    for (const auto& per_thread : tallies) {
      const SceneRow& t = per_thread[c].row;
      r.add_counts(t);
      failures.insert(failures.end(), per_thread[c].failures.begin(), per_thread[c].failures.end());
    }
    // The lowest indices over all threads, then each failing ray re-shot and cut out.
    std::sort(failures.begin(), failures.end());
    if (failures.size() > cfg.max_saved) failures.resize(cfg.max_saved);
    // A stopped effect saves nothing: re-shooting could meet the failed tracer again.
    if (error) failures.clear();
    for (const auto& [index, finding] : failures) {
      const Ray ray = effect_ray(cfg, index);
      RayAnalysis a;
      oracle::Stats again;  // not counted: the ray was analysed once already
      analyze_ray(*cfg.bvh, ray, again, a);
      KernelStats ks;
      TraversalStats ts;
      auto h = cfg.tracers[c]->trace(ray, ts, ks);
      if (h && invalid_hit(*h, ray, triangles)) h.reset();
      SceneRecord rec;
      rec.scene = cfg.scene;
      rec.effect = r.effect;
      rec.kernel = r.kernel;
      rec.traversal = r.traversal;
      rec.finding = finding;
      rec.ray_index = index;
      rec.geometry = cfg.geometry;
      rec.mesh_hash = cfg.mesh_hash;
      res.saved[c].push_back(scene_case(*cfg.bvh, ray, a, h ? std::optional(bvh_index[h->triangle]) : std::nullopt, rec));
      res.saved[c].back().seed = cfg.seed;
      r.saved.push_back({index, finding, ""});
    }
    r.max_saved = cfg.max_saved;
    r.saved_cases = res.saved[c].size();
  }
  return res;
}

std::vector<SceneRow> run_interior_visibility(const VisibilityConfig& cfg) {
  if (cfg.triangles == 0) throw std::invalid_argument("run_interior_visibility: the scene's triangle count is needed");
  EffectConfig e;
  e.origins = {cfg.origin};
  e.rays = cfg.rays;
  e.seed = cfg.seed;
  e.threads = cfg.threads;
  e.tracers = cfg.tracers;
  e.triangles = cfg.triangles;
  return run_effect(e).rows;
}

}  // namespace wtcheck
