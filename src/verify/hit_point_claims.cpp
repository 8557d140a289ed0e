#include "verify/hit_point_claims.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "bvh/bvh.h"
#include "generators/generator.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "oracle/secondary.h"
#include "scene/meshes.h"
#include "scene/secondary_effect.h"
#include "scene/tracer.h"

namespace wtcheck {
namespace {

// The box without its term for t's error: only the rounding of o + t d (the control).
Vec3d rounding_only(const Ray& ray, float t) {
  const Vec3f p = ray_hit_point(ray, t);
  Vec3d d;
  for (int k = 0; k < 3; ++k) {
    const float m = t * ray.dir[k];
    d[k] = 0x1p-23 * (std::fabs(double(m)) + std::fabs(double(p[k]))) + 0x1p-149;
  }
  return d;
}

struct Tally {
  std::uint64_t hits = 0, unbounded = 0, violations = 0, control_violations = 0, half_box_violations = 0;
  double max_ratio = 0.0;
  std::optional<Case> first;  // the first violation (source order)
  void add(const Tally& o) {
    hits += o.hits;
    unbounded += o.unbounded;
    violations += o.violations;
    control_violations += o.control_violations;
    half_box_violations += o.half_box_violations;
    max_ratio = std::max(max_ratio, o.max_ratio);
    if (!first && o.first) first = o.first;
  }
};

// One reported hit on `tri`: the claimed box and the control, checked exactly.
void check(const KernelInfo& k, const Ray& ray, const Triangle& tri, float t, Tally& out, const Case& source) {
  const std::optional<oracle::HitPointCheck> control = oracle::check_hit_point(ray, tri, ray_hit_point(ray, t), rounding_only(ray, t));
  if (!control) return;  // parallel or degenerate exactly: no plane point to hold
  ++out.hits;
  out.control_violations += !control->inside;
  const std::optional<Vec3d> box = k.hit_point_bound(ray, tri, t);
  if (!box) {
    ++out.unbounded;
    return;
  }
  const oracle::HitPointCheck c = *oracle::check_hit_point(ray, tri, ray_hit_point(ray, t), *box);
  out.max_ratio = std::max(out.max_ratio, c.ratio);
  out.half_box_violations += c.ratio > 0.5;  // the claimed box halved would miss p*
  if (!c.inside) {
    ++out.violations;
    if (!out.first) {
      Case one = source;
      one.ray = ray;
      one.triangles = {tri};
      out.first = one;
    }
  }
}

// Every generator's cases, `cases` each, in parallel by generator; merged in generator order.
Tally campaign_tally(const KernelInfo& k, std::uint64_t cases, std::uint64_t seed, unsigned threads) {
  const auto gens = all_generators();
  std::vector<Tally> per(gens.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    KernelStats ks;
    std::vector<std::optional<KernelHit>> hits;
    for (std::size_t g; (g = next.fetch_add(1)) < gens.size();)
      for (std::uint64_t i = 0; i < cases; ++i) {
        const Case c = gens[g].make(seed, i);
        hits.assign(c.triangles.size(), std::nullopt);
        k.impl->intersect(c.ray, c.triangles, hits, ks);
        for (std::size_t t = 0; t < hits.size(); ++t)
          if (hits[t]) check(k, c.ray, c.triangles[t], hits[t]->t, per[g], c);
      }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  Tally all;
  for (const Tally& t : per) all.add(t);
  return all;
}

// The primary rays of secondary_visibility on `mesh`, through our BVH (conservative traversal).
Tally scene_tally(const KernelInfo& k, const IndexedMesh& mesh, const std::string& name, std::uint64_t rays,
                  std::uint64_t seed) {
  const std::vector<Triangle> soup = mesh.triangles();
  const Bvh bvh = build_bvh(soup);
  const auto tracer = make_bvh_tracer(bvh, k, TraversalKind::conservative);
  Tally out;
  for (std::uint64_t i = 0; i < rays; ++i) {
    const Ray ray = secondary_primary_ray(bvh, seed, i);
    KernelStats ks;
    TraversalStats ts;
    const auto h = tracer->trace(ray, ts, ks);
    if (!h) continue;
    Case c;
    c.generator = "scene:" + name;
    c.seed = seed;
    c.index = i;
    check(k, ray, soup[h->triangle], h->t, out, c);
  }
  return out;
}

}  // namespace

std::vector<Claim> check_hit_point_claims(std::uint64_t cases, std::uint64_t rays, std::uint64_t seed, unsigned threads,
                                          const std::filesystem::path& stage) {
  const IndexedMesh far = uv_sphere(10000, 1.0, Vec3d(20000, -5000, 3000));
  const IndexedMesh ico = icosphere(5000, 1.0, Vec3d(0, 0, 0));
  std::vector<Claim> out;
  for (const KernelInfo& k : all_kernels()) {
    if (!k.hit_point_bound) continue;
    Tally t = campaign_tally(k, cases, seed, threads);
    t.add(scene_tally(k, far, "far_sphere", rays, seed));
    t.add(scene_tally(k, ico, "icosphere", rays, seed));
    Claim c;
    c.id = "hit_point_bound/" + std::string(k.name);
    c.section = "(beyond the paper)";
    c.claim = fmt::format("for every hit {} reports, the exact point p* where the exact ray meets the triangle's plane "
                          "lies in the box of docs/hit_point.md around the computed o + t d",
                          k.name);
    c.method = fmt::format(
        "every hit on {} cases of every generator (seed {}) and on {} primary rays of a sphere far from the origin and "
        "of an icosphere at the origin; p* and the box compared in exact rationals; two negative controls, the same "
        "box without its term for t's error and the box halved, at least one of which must miss p* somewhere",
        cases, seed, rays);
    const bool control_fails = t.control_violations > 0 || t.half_box_violations > 0;
    c.status = t.violations > 0 ? ClaimStatus::refuted : control_fails ? ClaimStatus::holds : ClaimStatus::measured;
    c.result = fmt::format("{} hits: {} outside the box, {} with no claimed box (det not bounded away from 0), largest "
                           "error / half-width {:.3g}; the controls miss p* on {} hits (the box without t's error) and "
                           "{} (the box halved)",
                           t.hits, t.violations, t.unbounded, t.max_ratio, t.control_violations, t.half_box_violations);
    c.data = {{"hits", t.hits},
              {"violations", t.violations},
              {"unbounded", t.unbounded},
              {"max_ratio", t.max_ratio},
              {"control_violations", t.control_violations},
              {"half_box_violations", t.half_box_violations}};
    if (t.first) {
      const std::string rel = fmt::format("hit_point_bound/{}.json", k.name);
      write_file_atomic(stage / rel, case_to_json(*t.first).dump(2) + "\n");
      c.counterexample = rel;
      c.evidence.push_back(rel);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace wtcheck
