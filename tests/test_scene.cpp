// Scene effects (determinism whatever the thread count, closest-hit and grazing
// judgements), the traversal replay over saved leaves, and the scene block of case files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "cli_fixture.h"
#include "generators/rng.h"
#include "io/case_io.h"
#include "io/input_error.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"
#include "scene/effects.h"
#include "scene/meshes.h"
#include "scene/ray_oracle.h"
#include "scene/scene_cases.h"
#include "scene/tracer.h"
#include "scene_test_helpers.h"

namespace wtcheck {
namespace {

using nlohmann::json;
using scene_test::f;
using scene_test::rays_over_the_pole;
using scene_test::tracers;
using scene_test::Tracers;
using scene_test::observe;

TEST(Effects, SameRowsAndSavedCasesWhateverTheThreadCount) {
  const Vec3d c(1000, 0, 0);
  const Mesh m = uv_sphere(20000, 1.0, c);
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight", TraversalKind::standard}, {"plucker", TraversalKind::standard}});
  for (EffectKind kind : kEffects) {
    // secondary_visibility has a row per tracer, direction and policy: tests/test_secondary.cpp.
    if (kind == EffectKind::secondary_visibility) continue;
    EffectConfig cfg;
    cfg.kind = kind;
    cfg.bvh = &bvh;
    cfg.origins = {f(c), f(c + Vec3d(0.5, 0.25, -0.25))};
    // More than three chunks of 4096, so that three threads each take some.
    cfg.rays = kind == EffectKind::grazing_visibility ? 13000 : 20000;
    cfg.seed = 3;
    cfg.tracers = t.list;
    cfg.max_saved = 5;
    cfg.scene = "determinism";
    cfg.threads = 1;
    const EffectResult one = run_effect(cfg);
    cfg.threads = 3;
    const EffectResult three = run_effect(cfg);
    ASSERT_EQ(one.rows.size(), 2u);
    ASSERT_EQ(three.rows.size(), 2u);
    std::uint64_t failures = 0;
    for (std::size_t i = 0; i < 2; ++i) {
      const SceneRow &a = one.rows[i], &b = three.rows[i];
      const std::string what = std::string(to_string(kind)) + " " + a.kernel;
      EXPECT_EQ(a.kernel, b.kernel);
      EXPECT_EQ(a.traversal, b.traversal);
      EXPECT_EQ(a.effect, std::string(to_string(kind)));
      EXPECT_EQ(a.rays, cfg.rays) << what;
      EXPECT_EQ(b.rays, cfg.rays) << what;
      EXPECT_EQ(a.leaks, b.leaks) << what;
      EXPECT_EQ(a.wrong_closest, b.wrong_closest) << what;
      EXPECT_EQ(a.must_hit, b.must_hit) << what;
      EXPECT_EQ(a.must_miss, b.must_miss) << what;
      EXPECT_EQ(a.false_hits, b.false_hits) << what;
      EXPECT_EQ(a.parity_judged, b.parity_judged) << what;
      EXPECT_EQ(a.parity_errors, b.parity_errors) << what;
      EXPECT_EQ(a.extra_hits, b.extra_hits) << what;
      EXPECT_EQ(a.missing_hits, b.missing_hits) << what;
      EXPECT_EQ(a.t_error_max_ulps, b.t_error_max_ulps) << what;
      EXPECT_EQ(a.t_error_count, b.t_error_count) << what;
      EXPECT_EQ(a.t_error_sum_ulps, b.t_error_sum_ulps) << what;
      EXPECT_EQ(a.triangle_tests, b.triangle_tests) << what;
      EXPECT_EQ(a.box_tests, b.box_tests) << what;
      EXPECT_EQ(a.saved_cases, b.saved_cases) << what;
      ASSERT_EQ(one.saved[i].size(), three.saved[i].size()) << what;
      const std::uint64_t found = a.leaks + a.wrong_closest + a.false_hits + a.parity_errors;
      EXPECT_EQ(one.saved[i].size(), std::min<std::uint64_t>(5, found)) << what;
      for (std::size_t k = 0; k < one.saved[i].size(); ++k) {
        EXPECT_EQ(case_content_hash(one.saved[i][k]), case_content_hash(three.saved[i][k])) << what << " case " << k;
        EXPECT_EQ(case_to_json(one.saved[i][k]), case_to_json(three.saved[i][k])) << what << " case " << k;
        if (k > 0) {
          EXPECT_LT(one.saved[i][k - 1].scene->ray_index, one.saved[i][k].scene->ray_index) << "lowest indices first";
        }
        // A saved case is the ray effect_ray shoots at its index.
        EXPECT_EQ(one.saved[i][k].ray, effect_ray(cfg, one.saved[i][k].scene->ray_index)) << what;
      }
      failures += found;
      observe(what + " threads 1|3: leaks " + std::to_string(a.leaks) + "|" + std::to_string(b.leaks) + ", wrong_closest " +
              std::to_string(a.wrong_closest) + ", must_hit " + std::to_string(a.must_hit) + ", must_miss " +
              std::to_string(a.must_miss) + ", false_hits " + std::to_string(a.false_hits) + ", t_err_max " +
              std::to_string(a.t_error_max_ulps) + ", parity_errors " + std::to_string(a.parity_errors) + ", saved " +
              std::to_string(a.saved_cases));
    }
    EXPECT_EQ(one.oracle.pairs, three.oracle.pairs) << to_string(kind);
    // Plucker fails on this shifted sphere in every effect, so saved cases are compared.
    EXPECT_GT(failures, 0u) << to_string(kind);
  }
}

// ---------------------------------------------------------------------------
// 5. Saved cases replay, the scene block of the case format


TEST(TraceLeaves, HonoursSavedBoxesTraversalKindAndTfar) {
  const Ray ray{Vec3f(-0.5f, 0, 0), Vec3f(1, 0, 0), 0.0f, INFINITY};
  const std::vector<Triangle> tris = {
      Triangle{{Vec3f(0.5f, -1, -1), Vec3f(0.5f, 3, -1), Vec3f(0.5f, -1, 3)}},  // hit at t = 1
      Triangle{{Vec3f(2.5f, -1, -1), Vec3f(2.5f, 3, -1), Vec3f(2.5f, -1, 3)}},  // hit at t = 3
  };
  Aabb scene;
  scene.lo = Vec3f(-1, -1, -1);
  scene.hi = Vec3f(3, 3, 3);
  const Kernel& wt = *find_kernel("watertight")->impl;
  auto run = [&](const std::vector<CaseLeaf>& leaves, TraversalKind kind, TraversalStats& ts) {
    KernelStats ks;
    return trace_leaves(leaves, tris, scene, ray, wt, kind, ks, ts);
  };
  const CaseLeaf near_leaf{Vec3f(0.5f, -1, -1), Vec3f(0.5f, 3, 3), 0, 1};
  const CaseLeaf far_leaf{Vec3f(2.5f, -1, -1), Vec3f(2.5f, 3, 3), 1, 1};
  // Far leaf first: both tested, the near hit wins.
  for (TraversalKind kind : kTraversals) {
    TraversalStats ts;
    const auto h = run({far_leaf, near_leaf}, kind, ts);
    ASSERT_TRUE(h.has_value()) << to_string(kind);
    EXPECT_EQ(h->triangle, 0u) << to_string(kind);
    EXPECT_EQ(h->hit.t, 1.0f) << to_string(kind);
    EXPECT_EQ(ts.triangle_tests, 2u) << to_string(kind);
    // Near leaf first: the far leaf's box lies beyond the hit and is not opened.
    TraversalStats ts2;
    const auto h2 = run({near_leaf, far_leaf}, kind, ts2);
    ASSERT_TRUE(h2.has_value()) << to_string(kind);
    EXPECT_EQ(h2->triangle, 0u) << to_string(kind);
    EXPECT_EQ(ts2.triangle_tests, 1u) << to_string(kind);
    EXPECT_EQ(ts2.box_tests, 2u) << to_string(kind);
  }
  // A saved box that the ray misses: its triangle is not tested, whatever it holds.
  const CaseLeaf off_leaf{Vec3f(0.5f, 0.25f, -1), Vec3f(0.5f, 3, 3), 0, 1};
  for (TraversalKind kind : kTraversals) {
    TraversalStats ts;
    EXPECT_FALSE(run({off_leaf}, kind, ts).has_value()) << to_string(kind);
    EXPECT_EQ(ts.triangle_tests, 0u) << to_string(kind);
  }
  // A box 2^-23 off the ray: standard and ize reject it, conservative (whose origin
  // moves by the scene's error bound, about 5 * 2^-24 * 4.5 here) accepts it.
  const CaseLeaf hair_leaf{Vec3f(0.5f, 0x1p-23f, -1), Vec3f(0.5f, 3, 3), 0, 1};
  TraversalStats ts;
  EXPECT_FALSE(run({hair_leaf}, TraversalKind::standard, ts).has_value());
  EXPECT_FALSE(run({hair_leaf}, TraversalKind::ize, ts).has_value());
  EXPECT_TRUE(run({hair_leaf}, TraversalKind::conservative, ts).has_value());
}

// A saved case holds "the leaf of the reported hit" (scene_cases.h), so that it replays,
// even when that leaf is not among the exact side's candidates: plucker+conservative
// hits on rays just above the pole, where candidate_leaves keeps no leaf.
TEST(SceneCases, TheCutHoldsTheReportedHitAndLoads) {
  const Mesh m = uv_sphere(2000, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  const KernelInfo& plucker = *find_kernel("plucker");
  oracle::Stats stats;
  int cut = 0;
  for (const Ray& ray : rays_over_the_pole(400)) {
    KernelStats ks;
    TraversalStats ts;
    const auto h = trace(bvh, ray, *plucker.impl, TraversalKind::conservative, ks, ts);
    if (!h) continue;
    RayAnalysis a;
    analyze_ray(bvh, ray, stats, a);
    SceneRecord rec;
    rec.scene = "pole";
    rec.effect = "grazing_visibility";
    rec.kernel = "plucker";
    rec.traversal = "conservative";
    rec.finding = "false_hit";
    const Case c = scene_case(bvh, ray, a, h->triangle, rec);
    const bool held = std::find(c.triangles.begin(), c.triangles.end(), bvh.triangles[h->triangle]) != c.triangles.end();
    EXPECT_TRUE(held) << "the reported triangle is not in the cut of " << c.triangles.size() << " triangles ("
                      << a.leaves.size() << " candidate leaves)";
    EXPECT_NO_THROW(case_from_json(json::parse(case_to_json(c).dump()), "cut.json"));
    if (++cut == 3) break;
  }
  EXPECT_GT(cut, 0) << "plucker+conservative hit none of the rays above the pole";
}

Case small_scene_case() {
  Case c;
  c.ray = Ray{Vec3f(0.25f, 0.25f, -1), Vec3f(0, 0, 1), 0.0f, INFINITY};
  c.triangles = {Triangle{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}},
                 Triangle{{Vec3f(0, 0, 1), Vec3f(0, 1, 1), Vec3f(1, 0, 1)}},
                 Triangle{{Vec3f(0, 0, 2), Vec3f(1, 0, 2), Vec3f(0, 1, 2)}}};
  c.topology = Topology::mesh_patch;
  c.generator = "scene:exact_closest_hit";
  c.seed = 42;
  c.index = 17;
  SceneRecord s;
  s.scene = "hand-made: \"quotes\" and unicode \u00e9";
  s.effect = "exact_closest_hit";
  s.kernel = "plucker";
  s.traversal = "conservative";
  s.finding = "wrong_closest";
  s.ray_index = 17;
  s.bounds_lo = Vec3f(0, 0, 0);
  s.bounds_hi = Vec3f(1, 1, 2);
  s.leaves = {CaseLeaf{Vec3f(0, 0, 0), Vec3f(1, 1, 1), 0, 2}, CaseLeaf{Vec3f(0, 0, 2), Vec3f(1, 0x1.000002p+0f, 2), 2, 1}};
  c.scene = s;
  return c;
}

TEST(CaseIoScene, SceneBlockRoundTripsAndBadLeafRangesAreRejected) {
  const Case c = small_scene_case();
  const json j = case_to_json(c);
  ASSERT_TRUE(j.contains("scene"));
  const Case back = case_from_json(json::parse(j.dump()), "mem.json");
  EXPECT_EQ(case_to_json(back), j);
  ASSERT_TRUE(back.scene.has_value());
  EXPECT_EQ(back.scene->leaves.size(), 2u);
  EXPECT_EQ(back.scene->leaves[1].hi, c.scene->leaves[1].hi);
  EXPECT_EQ(back.scene->leaves[1].first, 2u);
  EXPECT_EQ(back.scene->ray_index, 17u);
  EXPECT_EQ(back.scene->scene, c.scene->scene);
  // No scene block: none after the round trip either.
  Case plain = c;
  plain.scene.reset();
  EXPECT_FALSE(case_to_json(plain).contains("scene"));
  EXPECT_FALSE(case_from_json(case_to_json(plain), "mem.json").scene.has_value());

  auto expect_rejected = [&](json bad, const std::string& field, const std::string& what) {
    try {
      // Through text, as from a file (a JSON file's 4 is an unsigned number).
      case_from_json(json::parse(bad.dump()), "bad.json");
      ADD_FAILURE() << what << ": accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.json"), std::string::npos) << what << ": " << msg;
      EXPECT_NE(msg.find("'" + field + "'"), std::string::npos) << what << ": " << msg;
    }
  };
  json bad = j;
  bad["scene"]["leaves"][0]["count"] = 4;  // [0, 4) of 3 triangles
  expect_rejected(bad, "scene.leaves[0]", "range past the end");
  bad = j;
  bad["scene"]["leaves"][0]["count"] = 0;
  expect_rejected(bad, "scene.leaves[0]", "empty range");
  bad = j;
  bad["scene"]["leaves"][1]["first"] = 3;
  expect_rejected(bad, "scene.leaves[1]", "first at the end");
  bad = j;
  bad["scene"]["leaves"][1]["first"] = 4294967295u;  // first + count overflows 32 bits
  expect_rejected(bad, "scene.leaves[1]", "first near 2^32");
  bad = j;
  bad["scene"]["leaves"][1]["first"] = -1;
  expect_rejected(bad, "scene.leaves[1].first", "negative first");
  bad = j;
  bad["scene"]["leaves"][0].erase("hi");
  expect_rejected(bad, "scene.leaves[0].hi", "missing hi");
  bad = j;
  bad["scene"]["leaves"][0]["lo"][2] = "nan";
  expect_rejected(bad, "scene.leaves[0].lo[2]", "NaN lo");
  bad = j;
  bad["scene"].erase("traversal");
  expect_rejected(bad, "scene.traversal", "missing traversal");
  bad = j;
  bad["scene"]["ray_index"] = "seventeen";
  expect_rejected(bad, "scene.ray_index", "ray_index a string");
  bad = j;
  bad["scene"]["bounds"].erase("lo");
  expect_rejected(bad, "scene.bounds.lo", "missing bounds.lo");
  bad = j;
  bad["scene"] = json::array();
  expect_rejected(bad, "scene", "scene an array");
}

// ---------------------------------------------------------------------------
// 6. `wtcheck scene FILE.json`


TEST(Effects, WatertightClosestHitsAreExactToAFewUlps) {
  for (const bool ico : {false, true}) {
  const Mesh m = ico ? icosphere(20000, 1.0, Vec3d(0, 0, 0)) : uv_sphere(20000, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight", TraversalKind::standard}, {"watertight", TraversalKind::conservative}});
  EffectConfig cfg;
  cfg.kind = EffectKind::exact_closest_hit;
  cfg.bvh = &bvh;
  cfg.origins = {Vec3f(0, 0, 0), Vec3f(0.5f, -0.25f, 0.125f), Vec3f(-0.75f, 0.0f, 0.5f), Vec3f(0.0f, 0.9f, 0.0f)};
  cfg.rays = 40000;
  cfg.seed = 2;
  cfg.threads = 2;
  cfg.tracers = t.list;
  const EffectResult res = run_effect(cfg);
  for (const SceneRow& row : res.rows) {
    const std::string what = row.kernel + "+" + row.traversal;
    EXPECT_TRUE(row.judged_closest);
    EXPECT_EQ(row.rays, cfg.rays) << what;
    EXPECT_EQ(row.leaks, 0u) << what;
    EXPECT_EQ(row.wrong_closest, 0u) << what;
    // Every ray from inside a closed mesh has an exact closest hit, so every accepted
    // hit has its t error measured.
    EXPECT_EQ(row.t_error_count, cfg.rays) << what;
    EXPECT_LE(row.t_error_max_ulps, 8u) << what;
    observe(what + " exact_closest_hit on " + (ico ? "icosphere " : "uv_sphere ") + std::to_string(m.faces.size()) +
            ": t_error_max " + std::to_string(row.t_error_max_ulps) + " ulps, mean " +
            std::to_string(row.t_error_sum_ulps / double(std::max<std::uint64_t>(1, row.t_error_count))));
  }
  // Ray by ray: watertight's t lies in the oracle's enclosure for the triangle it reports
  // (docs/band.md), and that triangle is the exact closest one or a near-tie at an edge.
  const KernelInfo& wt = *find_kernel("watertight");
  oracle::Stats stats;
  RayAnalysis a;
  std::size_t bounded = 0, outside = 0, other_triangle = 0;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    const Ray ray = effect_ray(cfg, i);
    analyze_ray(bvh, ray, stats, a);
    KernelStats ks;
    TraversalStats ts;
    const auto h = trace(bvh, ray, *wt.impl, TraversalKind::standard, ks, ts);
    ASSERT_TRUE(h.has_value());
    const auto it = std::find(a.triangles.begin(), a.triangles.end(), h->triangle);
    ASSERT_NE(it, a.triangles.end());
    const oracle::PairResult& r = a.results[std::size_t(it - a.triangles.begin())];
    ASSERT_TRUE(oracle::is_hit(r.category));
    other_triangle += r.t != *a.closest_t;
    if (!r.t_bounded) continue;
    ++bounded;
    if (!(r.t_lo <= double(h->hit.t) && double(h->hit.t) <= r.t_hi) && ++outside <= 10)
      ADD_FAILURE() << "ray " << i << ": t " << hex_float(h->hit.t) << " outside [" << r.t_lo << ", " << r.t_hi << "]";
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(bounded, 4000u);
  observe(std::string(ico ? "icosphere" : "uv_sphere") + ": " + std::to_string(bounded) +
          " of 5000 watertight hits with a t enclosure, " + std::to_string(other_triangle) +
          " on a triangle other than the exact closest");
  }
}

// uv_sphere of a tiny request: still a closed mesh around its center (the fewest rings
// that enclose a volume are three; two give coincident front and back faces).

TEST(Effects, WatertightConservativeGrazingHasNoLeaksOrFalseHits) {
  const Vec3d c(1000, 0, 0);
  const Mesh m = uv_sphere(20000, 1.0, c);
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight", TraversalKind::conservative}});
  EffectConfig cfg;
  cfg.kind = EffectKind::grazing_visibility;
  cfg.bvh = &bvh;
  cfg.rays = 20000;
  cfg.seed = 4;
  cfg.threads = 2;
  cfg.tracers = t.list;
  cfg.max_saved = 3;
  const EffectResult res = run_effect(cfg);
  const SceneRow& row = res.rows[0];
  EXPECT_TRUE(row.judged_grazing);
  EXPECT_EQ(row.rays, cfg.rays);
  EXPECT_EQ(row.leaks, 0u);
  EXPECT_EQ(row.false_hits, 0u);
  EXPECT_EQ(row.saved_cases, 0u);
  EXPECT_GT(row.must_hit, 0u);
  EXPECT_GT(row.must_miss, 0u);
  EXPECT_LE(row.must_hit + row.must_miss, row.rays);
  observe("watertight+conservative grazing on uv_sphere 20000 shifted 1000: must_hit " + std::to_string(row.must_hit) +
          ", must_miss " + std::to_string(row.must_miss) + " of " + std::to_string(row.rays));
}


}  // namespace
}  // namespace wtcheck
