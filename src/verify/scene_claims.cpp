#include "verify/scene_claims.h"

#include <atomic>
#include <thread>

#include <fmt/format.h>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "scene/effects.h"
#include "scene/meshes.h"

namespace wtcheck {
namespace {

struct TestScene {
  std::string name;
  IndexedMesh mesh;
};

// For every leaf, the nodes from the root down to it (a small BVH: paths are short).
std::vector<std::vector<std::uint32_t>> leaf_paths(const Bvh& bvh, std::vector<std::uint32_t>& leaf_of_slot) {
  std::vector<std::vector<std::uint32_t>> paths(bvh.nodes.size());
  leaf_of_slot.assign(bvh.triangles.size(), 0);
  std::vector<std::vector<std::uint32_t>> stack{{0}};
  while (!stack.empty()) {
    std::vector<std::uint32_t> path = std::move(stack.back());
    stack.pop_back();
    const BvhNode& n = bvh.nodes[path.back()];
    if (n.count > 0) {
      for (std::uint32_t i = n.index; i < n.index + n.count; ++i) leaf_of_slot[i] = path.back();
      paths[path.back()] = std::move(path);
      continue;
    }
    for (std::uint32_t child : {n.index, n.index + 1}) {
      auto p = path;
      p.push_back(child);
      stack.push_back(std::move(p));
    }
  }
  return paths;
}

struct CullCounts {
  std::uint64_t hits = 0;
  std::uint64_t culled[3] = {0, 0, 0};         // per traversal, tfar = the ray's tfar
  std::uint64_t culled_at_t[3] = {0, 0, 0};    // per traversal, tfar = just beyond the hit's t
  std::optional<std::uint64_t> first[3];       // lowest ray index with a culled hit
};

}  // namespace

std::vector<Claim> check_scene_claims(const SceneClaimsConfig& cfg) {
  std::vector<Claim> out;
  const KernelInfo& wt = *find_kernel("watertight");
  // Scenes: the paper's sphere shifted, a far shift where float spacing is coarse, and an
  // icosphere off every axis.
  std::vector<TestScene> scenes;
  scenes.push_back({"uv_sphere 10k shifted 1000", uv_sphere(10000, 1.0, Vec3d(1000, 0, 0))});
  scenes.push_back({"uv_sphere 10k shifted 1e5", uv_sphere(10000, 1.0, Vec3d(1e5, 0, 0))});
  scenes.push_back({"icosphere 5k at (3000,-2000,700)", icosphere(5000, 0.5, Vec3d(3000, -2000, 700))});
  nlohmann::json evidence = nlohmann::json::array();
  CullCounts total;
  std::string first_case;
  for (const TestScene& sc : scenes) {
    const auto soup = sc.mesh.triangles();
    const Bvh bvh = build_bvh(soup);
    std::vector<std::uint32_t> leaf_of_slot;
    const auto paths = leaf_paths(bvh, leaf_of_slot);
    for (EffectKind kind : {EffectKind::interior_visibility, EffectKind::grazing_visibility}) {
      EffectConfig ec;
      ec.kind = kind;
      ec.bvh = &bvh;
      ec.seed = cfg.seed;
      const Aabb& b = bvh.bounds();
      ec.origins = {Vec3f(0.5f * (b.lo[0] + b.hi[0]), 0.5f * (b.lo[1] + b.hi[1]), 0.5f * (b.lo[2] + b.hi[2]))};
      const unsigned nt = std::max(1u, cfg.threads);
      std::vector<CullCounts> per(nt);
      std::atomic<std::uint64_t> next{0};
      auto worker = [&](unsigned t) {
        std::vector<std::optional<KernelHit>> hits(bvh.triangles.size());
        for (std::uint64_t i; (i = next.fetch_add(1)) < cfg.rays;) {
          const Ray ray = effect_ray(ec, i);
          KernelStats ks;
          // Every triangle, not only those the BVH offers: the claim is about the boxes.
          wt.impl->intersect(ray, bvh.triangles, hits, ks);
          for (std::uint32_t s = 0; s < hits.size(); ++s) {
            if (!hits[s]) continue;
            ++per[t].hits;
            const float t_beyond = std::nextafter(hits[s]->t, INFINITY);
            for (int k = 0; k < 3; ++k) {
              bool culled = false, culled_t = false;
              for (std::uint32_t n : paths[leaf_of_slot[s]]) {
                culled = culled || !box_passes(kTraversals[k], ray, b, bvh.nodes[n].box, ray.tfar);
                culled_t = culled_t || !box_passes(kTraversals[k], ray, b, bvh.nodes[n].box, t_beyond);
              }
              per[t].culled[k] += culled;
              per[t].culled_at_t[k] += culled_t;
              if ((culled || culled_t) && (!per[t].first[k] || i < *per[t].first[k])) per[t].first[k] = i;
            }
          }
        }
      };
      std::vector<std::thread> pool;
      for (unsigned t = 1; t < nt; ++t) pool.emplace_back(worker, t);
      worker(0);
      for (auto& th : pool) th.join();
      CullCounts c;
      for (const CullCounts& p : per) {
        c.hits += p.hits;
        for (int k = 0; k < 3; ++k) {
          c.culled[k] += p.culled[k];
          c.culled_at_t[k] += p.culled_at_t[k];
          if (p.first[k] && (!c.first[k] || *p.first[k] < *c.first[k])) c.first[k] = p.first[k];
        }
      }
      total.hits += c.hits;
      for (int k = 0; k < 3; ++k) {
        total.culled[k] += c.culled[k];
        total.culled_at_t[k] += c.culled_at_t[k];
      }
      // A conservative-traversal counterexample, if any: the ray and its hit triangles.
      if (c.first[1] && first_case.empty()) {
        Case cs;
        cs.ray = effect_ray(ec, *c.first[1]);
        std::vector<std::optional<KernelHit>> hits(bvh.triangles.size());
        KernelStats ks;
        wt.impl->intersect(cs.ray, bvh.triangles, hits, ks);
        for (std::uint32_t s = 0; s < hits.size(); ++s)
          if (hits[s]) cs.triangles.push_back(bvh.triangles[s]);
        cs.topology = Topology::mesh_patch;
        cs.generator = "verify:" + sc.name;
        cs.index = *c.first[1];
        first_case = "counterexamples/conservative_traversal.json";
        write_file_atomic(cfg.out / first_case, case_to_json(cs).dump(2) + "\n");
      }
      nlohmann::json row = {{"scene", sc.name}, {"rays", std::string(to_string(kind))}, {"ray_count", cfg.rays},
                            {"kernel_hits", c.hits}};
      for (int k = 0; k < 3; ++k) {
        row[std::string(to_string(kTraversals[k]))] = {{"culled_hits", c.culled[k]}, {"culled_hits_at_t", c.culled_at_t[k]}};
      }
      evidence.push_back(row);
    }
  }
  write_file_atomic(cfg.out / "traversal_claims.json", evidence.dump(2) + "\n");
  Claim c;
  c.id = "conservative_traversal";
  c.section = "3.3 / Appendix B";
  c.claim = "The conservative ray-box test never culls a box on the path to a triangle the kernel hits with t in the "
            "ray's range.";
  c.method = fmt::format("exact count on {} rays per scene and ray kind (interior and grazing) in 3 scenes: every "
                         "watertight hit over all triangles (brute force), every box from the root to its leaf, tested "
                         "with tfar = the ray's tfar and with tfar just beyond the hit",
                         cfg.rays);
  c.status = total.culled[1] + total.culled_at_t[1] ? ClaimStatus::refuted : ClaimStatus::holds;
  c.result = fmt::format("{} kernel hits; culled_hits: standard {} ({} at t), conservative {} ({} at t), ize {} ({} at t)",
                         total.hits, total.culled[0], total.culled_at_t[0], total.culled[1], total.culled_at_t[1],
                         total.culled[2], total.culled_at_t[2]);
  c.evidence = {"traversal_claims.json"};
  c.counterexample = first_case;
  if (!first_case.empty()) c.evidence.push_back(first_case);
  c.data = {{"kernel_hits", total.hits},
            {"culled_hits", {{"standard", total.culled[0]}, {"conservative", total.culled[1]}, {"ize", total.culled[2]}}}};
  out.push_back(c);

  // Table 2 and the costs, on the paper's 40K spheres (the 4M ones are `wtcheck paper-table`).
  nlohmann::json table = nlohmann::json::array();
  std::uint64_t leaks = 0, rays = 0, tri_tests = 0, fallbacks = 0;
  double cost_max = 0, cost_min = 1e9;
  for (const auto& [name, shift] : {std::pair{"Sphere40k", 0.0}, std::pair{"Shifted40k", 1000.0}}) {
    const IndexedMesh m = uv_sphere(40000, 1.0, Vec3d(shift, 0, 0));
    const auto soup = m.triangles();
    const Bvh bvh = build_bvh(soup);
    auto standard = make_bvh_tracer(bvh, wt, TraversalKind::standard);
    auto conservative = make_bvh_tracer(bvh, wt, TraversalKind::conservative);
    VisibilityConfig vc;
    vc.origin = Vec3f(float(shift), 0, 0);
    vc.triangles = soup.size();
    vc.rays = cfg.leak_rays;
    vc.seed = cfg.seed;
    vc.threads = cfg.threads;
    vc.tracers = {standard.get(), conservative.get()};
    const auto r = run_interior_visibility(vc);
    leaks += r[1].leaks;
    rays += r[1].rays;
    tri_tests += r[1].triangle_tests;
    fallbacks += r[1].fallbacks;
    const double cost = r[0].rays_per_second() / r[1].rays_per_second();
    cost_max = std::max(cost_max, cost);
    cost_min = std::min(cost_min, cost);
    table.push_back({{"scene", name}, {"rays", r[1].rays}, {"leaks_conservative", r[1].leaks},
                     {"leaks_standard", r[0].leaks}, {"fallbacks", r[1].fallbacks},
                     {"triangle_tests", r[1].triangle_tests}, {"conservative_over_standard_time", cost}});
  }
  write_file_atomic(cfg.out / "scene_claims.json", table.dump(2) + "\n");
  Claim t2;
  t2.id = "table2_zero_leaks";
  t2.section = "4 (Table 2)";
  t2.claim = "Watertight intersection with conservative traversal has no false negatives from inside closed spheres, "
             "also far from the origin.";
  t2.method = fmt::format("interior_visibility on Sphere40k and Shifted40k, {} rays each (the 4M cells: wtcheck "
                          "paper-table)", cfg.leak_rays);
  t2.status = leaks ? ClaimStatus::refuted : ClaimStatus::holds;
  t2.result = fmt::format("{} leaks in {} rays", leaks, rays);
  t2.evidence = {"scene_claims.json"};
  out.push_back(t2);
  Claim fr;
  fr.id = "fallback_rate_scenes";
  fr.section = "3.2";
  fr.claim = "In ordinary scenes the double fallback runs about once per million ray/triangle intersections.";
  fr.method = "measured: fallbacks per triangle test of watertight + conservative on the 40K spheres";
  fr.status = ClaimStatus::measured;
  fr.result = fmt::format("{:.2f} fallbacks per million triangle tests ({} of {})",
                          tri_tests ? 1e6 * double(fallbacks) / double(tri_tests) : 0.0, fallbacks, tri_tests);
  fr.evidence = {"scene_claims.json"};
  out.push_back(fr);
  Claim cc;
  cc.id = "conservative_cost";
  cc.section = "4";
  cc.claim = "Conservative traversal costs about 12% over standard traversal.";
  cc.method = "measured side by side in one run: time per ray of watertight + conservative over watertight + standard, "
              "same rays, on the 40K spheres (timings on a shared machine are noisy: see wtcheck bench)";
  cc.status = ClaimStatus::measured;
  cc.result = fmt::format("conservative / standard time: {:.3f} to {:.3f}", cost_min, cost_max);
  cc.evidence = {"scene_claims.json"};
  out.push_back(cc);
  return out;
}

}  // namespace wtcheck
