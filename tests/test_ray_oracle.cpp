// The exact scene oracle: candidate_leaves never prunes an exact hit, the acceptable
// closest hit, must_miss over every triangle, inside_by_parity.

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

using scene_test::f;
using scene_test::rays_over_the_pole;
using scene_test::observe;
using scene_test::d;
using scene_test::norm;

struct Scene {
  Mesh mesh;
  Bvh bvh;
  Vec3d center;
  double radius;
};

Scene make_scene(Mesh m, const Vec3d& center, double radius) {
  Scene s{std::move(m), {}, center, radius};
  s.bvh = build_bvh(s.mesh.triangles());
  return s;
}


// Rays of every kind the scene oracle must handle: interior rays of the effects, grazing
// rays of the effect, rays through mesh vertices exactly (from the center, where the
// float difference vertex - center is exact), rays through near-edge points, rays from
// outside, and rays with a finite (tnear, tfar).
std::vector<Ray> oracle_rays(const Scene& s, std::uint64_t per_kind) {
  std::vector<Ray> rays;
  const Vec3f c = f(s.center);
  EffectConfig interior;
  interior.kind = EffectKind::interior_visibility;
  interior.bvh = &s.bvh;
  interior.origins = {c, f(s.center + Vec3d(0.3 * s.radius, -0.2 * s.radius, 0.1 * s.radius))};
  interior.seed = 7;
  for (std::uint64_t i = 0; i < per_kind; ++i) rays.push_back(effect_ray(interior, i));
  EffectConfig grazing = interior;
  grazing.kind = EffectKind::grazing_visibility;
  for (std::uint64_t i = 0; i < 2 * per_kind; ++i) rays.push_back(effect_ray(grazing, i));
  Rng r(11);
  for (std::uint64_t i = 0; i < per_kind; ++i) {
    const Vec3f& v = s.mesh.vertices[std::size_t(r.integer(0, std::int64_t(s.mesh.vertices.size()) - 1))];
    const Vec3f dir = v - c;
    // The exact difference: the ray passes through the vertex at t = 1 exactly.
    EXPECT_EQ(d(c) + d(dir), d(v));
    rays.push_back(Ray{c, dir, 0.0f, INFINITY});
    // Nearly the same line from outside, through the center (origin 2 r beyond it).
    rays.push_back(Ray{c - (dir + dir), dir, 0.0f, INFINITY});
  }
  for (std::uint64_t i = 0; i < per_kind; ++i) {
    const auto& fc = s.mesh.faces[std::size_t(r.integer(0, std::int64_t(s.mesh.faces.size()) - 1))];
    const Vec3d a = d(s.mesh.vertices[fc[0]]), b = d(s.mesh.vertices[fc[1]]);
    const Vec3d m = 0.5 * (a + b);
    rays.push_back(Ray{c, f(m - s.center), 0.0f, INFINITY});
  }
  // Axis-parallel rays through vertices exactly (two direction components zero: the
  // origin lies on the slab planes of the vertex's boxes), from outside.
  for (std::uint64_t i = 0; i < per_kind / 2; ++i) {
    const Vec3f& v = s.mesh.vertices[std::size_t(r.integer(0, std::int64_t(s.mesh.vertices.size()) - 1))];
    const int axis = int(i % 3);
    Vec3f o = v, dir(0, 0, 0);
    o[axis] = float(s.center[axis] - 3 * s.radius);
    dir[axis] = 1.0f;
    rays.push_back(Ray{o, dir, 0.0f, INFINITY});
  }
  // Directions with tiny (subnormal) components.
  for (std::uint64_t i = 0; i < per_kind / 4; ++i) {
    const Vec3f& v = s.mesh.vertices[std::size_t(r.integer(0, std::int64_t(s.mesh.vertices.size()) - 1))];
    const Vec3f dir = v - c;
    Vec3f tiny = dir;
    tiny[int(i % 3)] = (i % 2 ? -1.0f : 1.0f) * 0x1p-140f;
    rays.push_back(Ray{c, tiny, 0.0f, INFINITY});
  }
  // Finite ranges: tfar just past, at and before the exact vertex (t = 1).
  for (std::uint64_t i = 0; i < per_kind / 4; ++i) {
    const Vec3f& v = s.mesh.vertices[std::size_t(r.integer(0, std::int64_t(s.mesh.vertices.size()) - 1))];
    const Vec3f dir = v - c;
    for (float tfar : {std::nextafter(1.0f, 2.0f), 1.0f, 0.999f}) rays.push_back(Ray{c, dir, 0.0f, tfar});
    rays.push_back(Ray{c, dir, 0.5f, 1.5f});
  }
  return rays;
}

void expect_oracle_sound(const Scene& s, std::uint64_t per_kind, const std::string& what) {
  const std::vector<Ray> rays = oracle_rays(s, per_kind);
  oracle::Stats stats;
  std::size_t brute_hits = 0, missed = 0, wrong_t = 0, with_hit = 0, vertex_hits = 0, edge_hits = 0;
  std::size_t candidates = 0;
  RayAnalysis a;
  for (std::size_t ri = 0; ri < rays.size(); ++ri) {
    const Ray& ray = rays[ri];
    analyze_ray(s.bvh, ray, stats, a);
    // The analysis lists exactly the triangles of its leaves, with the oracle's results.
    std::vector<std::uint32_t> from_leaves;
    for (std::uint32_t n : a.leaves) {
      ASSERT_LT(n, s.bvh.nodes.size());
      ASSERT_GT(s.bvh.nodes[n].count, 0u) << "candidate_leaves returned an inner node";
      for (std::uint32_t i = s.bvh.nodes[n].index; i < s.bvh.nodes[n].index + s.bvh.nodes[n].count; ++i)
        from_leaves.push_back(i);
    }
    std::vector<std::uint32_t> sorted_tris = a.triangles;
    std::sort(sorted_tris.begin(), sorted_tris.end());
    std::sort(from_leaves.begin(), from_leaves.end());
    ASSERT_EQ(sorted_tris, from_leaves);
    ASSERT_EQ(a.results.size(), a.triangles.size());
    std::vector<std::uint32_t> direct;
    candidate_leaves(s.bvh, ray, direct);
    ASSERT_EQ(direct, a.leaves);
    candidates += a.triangles.size();
    std::vector<bool> is_candidate(s.bvh.triangles.size(), false);
    for (std::uint32_t i : a.triangles) is_candidate[i] = true;
    std::optional<float> closest;
    for (std::uint32_t i = 0; i < s.bvh.triangles.size(); ++i) {
      const oracle::PairResult r = oracle::classify(ray, s.bvh.triangles[i], stats);
      if (!oracle::is_hit(r.category)) continue;
      ++brute_hits;
      vertex_hits += r.category == oracle::Category::vertex;
      edge_hits += r.category == oracle::Category::edge;
      if (!closest || r.t < *closest) closest = r.t;
      if (!is_candidate[i] && ++missed <= 10) {
        ADD_FAILURE() << what << ": ray " << ri << " exactly meets Bvh triangle " << i << " ("
                      << oracle::to_string(r.category) << ") but candidate_leaves pruned it; org " << hex_float(ray.org[0])
                      << "," << hex_float(ray.org[1]) << "," << hex_float(ray.org[2]) << " dir " << hex_float(ray.dir[0])
                      << "," << hex_float(ray.dir[1]) << "," << hex_float(ray.dir[2]);
      }
    }
    with_hit += closest.has_value();
    if (closest != a.closest_t && ++wrong_t <= 10) {
      ADD_FAILURE() << what << ": ray " << ri << " closest_t " << (a.closest_t ? hex_float(*a.closest_t) : "none")
                    << " but brute force " << (closest ? hex_float(*closest) : "none");
    }
  }
  EXPECT_EQ(missed, 0u);
  EXPECT_EQ(wrong_t, 0u);
  // The ray set does exercise the hard cases.
  EXPECT_GT(vertex_hits, per_kind / 2) << what;
  EXPECT_GT(edge_hits, 0u) << what;
  EXPECT_GT(with_hit, rays.size() / 2) << what;
  observe(what + ": " + std::to_string(rays.size()) + " rays, " + std::to_string(brute_hits) + " exact hits (" +
          std::to_string(vertex_hits) + " vertex, " + std::to_string(edge_hits) + " edge), " +
          std::to_string(double(candidates) / double(rays.size())) + " candidates per ray");
}

TEST(RayOracle, CandidateLeavesNeverPruneAnExactHitShiftedUvSphere) {
  const Vec3d c(1000, 0, 0);
  const Scene s = make_scene(uv_sphere(2000, 1.0, c), c, 1.0);
  expect_oracle_sound(s, 150, "uv_sphere 2000 shifted 1000");
}

TEST(RayOracle, CandidateLeavesNeverPruneAnExactHitIcosphere) {
  const Vec3d c(0, 0, 0);
  const Scene s = make_scene(icosphere(1280, 1.0, c), c, 1.0);
  expect_oracle_sound(s, 150, "icosphere 1280 at the origin");
  const Vec3d c2(-300, 40, 1000);
  const Scene s2 = make_scene(icosphere(1280, 2.0, c2), c2, 2.0);
  expect_oracle_sound(s2, 150, "icosphere 1280 radius 2 at (-300, 40, 1000)");
}

// The closest-hit judgement: from outside, the entry triangle is acceptable and the exit
// triangle (a robust hit behind it) is not; a triangle outside the candidates never is.
TEST(RayOracle, AcceptableClosestTakesTheEntryNotTheExit) {
  const Vec3d c(1000, 0, 0);
  const Scene s = make_scene(icosphere(1280, 1.0, c), c, 1.0);
  oracle::Stats stats;
  Rng r(13);
  int judged = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3d dir = Vec3d(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
    if (norm(dir) < 0.1) continue;
    const Ray ray{f(c - (3.0 / norm(dir)) * dir), f(dir), 0.0f, INFINITY};
    RayAnalysis a;
    analyze_ray(s.bvh, ray, stats, a);
    // The robust hits, by exact t.
    std::vector<std::pair<float, std::uint32_t>> robust;
    for (std::size_t k = 0; k < a.results.size(); ++k)
      if (robust_hit(a.results[k], false)) robust.push_back({a.results[k].t, a.triangles[k]});
    if (robust.size() != 2) continue;  // near an edge: skip
    std::sort(robust.begin(), robust.end());
    ++judged;
    const std::uint32_t entry = robust[0].second, exit = robust[1].second;
    ASSERT_TRUE(a.closest_t.has_value());
    EXPECT_EQ(*a.closest_t, robust[0].first);
    EXPECT_TRUE(acceptable_closest(a, entry, false)) << i;
    EXPECT_FALSE(acceptable_closest(a, exit, false)) << i;
    // Culling: the entry is a front face (outward winding), the exit a back face.
    EXPECT_TRUE(acceptable_closest(a, entry, true)) << i;
    EXPECT_FALSE(acceptable_closest(a, exit, true)) << i;
    EXPECT_TRUE(obligation(a, false).must_hit);
    EXPECT_FALSE(obligation(a, false).must_miss);
    EXPECT_TRUE(obligation(a, true).must_hit);
    // A triangle that is not a candidate: one far from both hits.
    std::uint32_t other = 0;
    while (std::find(a.triangles.begin(), a.triangles.end(), other) != a.triangles.end()) ++other;
    EXPECT_FALSE(acceptable_closest(a, other, false));
  }
  EXPECT_GT(judged, 150);
}

// obligation().must_miss says a kernel must miss: that holds only if every triangle of
// the scene, not only every candidate, is a robust miss (a hit inside the band of a
// pruned triangle is no failure, docs/verdicts.md). Brute force over the scene.
void expect_must_miss_sound(const Bvh& bvh, const std::vector<Ray>& rays, const std::string& what) {
  oracle::Stats stats;
  RayAnalysis a;
  std::size_t must_miss = 0, unsound = 0, pruned_in_band = 0;
  for (std::size_t ri = 0; ri < rays.size(); ++ri) {
    analyze_ray(bvh, rays[ri], stats, a);
    std::vector<bool> is_candidate(bvh.triangles.size(), false);
    for (std::uint32_t i : a.triangles) is_candidate[i] = true;
    std::size_t not_robust_miss = 0;
    for (std::uint32_t i = 0; i < bvh.triangles.size(); ++i) {
      if (is_candidate[i]) continue;
      const oracle::PairResult r = oracle::classify(rays[ri], bvh.triangles[i], stats);
      if (!robust_miss(r, false)) ++not_robust_miss;
    }
    pruned_in_band += not_robust_miss > 0;
    if (!obligation(a, false).must_miss) continue;
    ++must_miss;
    if (not_robust_miss > 0 && ++unsound <= 5)
      ADD_FAILURE() << what << ": ray " << ri << " is must_miss with " << a.triangles.size() << " candidates, but "
                    << not_robust_miss << " pruned triangles are not robust misses; org " << hex_float(rays[ri].org[0])
                    << "," << hex_float(rays[ri].org[1]) << "," << hex_float(rays[ri].org[2]) << " dir "
                    << hex_float(rays[ri].dir[0]) << "," << hex_float(rays[ri].dir[1]) << ","
                    << hex_float(rays[ri].dir[2]);
  }
  EXPECT_EQ(unsound, 0u) << what;
  observe(what + ": " + std::to_string(rays.size()) + " rays, " + std::to_string(must_miss) + " must_miss, " +
          std::to_string(unsound) + " of them with pruned triangles in the band; rays with any pruned in-band triangle: " +
          std::to_string(pruned_in_band));
}

TEST(RayOracle, MustMissHoldsOverEveryTriangleOnGrazingRays) {
  const Vec3d c(1000, 0, 0);
  const Mesh m = uv_sphere(2000, 1.0, c);
  const Bvh bvh = build_bvh(m.triangles());
  EffectConfig cfg;
  cfg.kind = EffectKind::grazing_visibility;
  cfg.bvh = &bvh;
  cfg.seed = 1;
  std::vector<Ray> rays;
  for (std::uint64_t i = 0; i < 800; ++i) rays.push_back(effect_ray(cfg, i));
  expect_must_miss_sound(bvh, rays, "grazing rays on uv_sphere 2000 shifted 1000");
}

TEST(RayOracle, MustMissHoldsOverEveryTriangleJustAboveThePole) {
  const Mesh m = uv_sphere(2000, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  expect_must_miss_sound(bvh, rays_over_the_pole(50), "rays just above the pole of uv_sphere 2000");
}

// ---------------------------------------------------------------------------
// 3. inside_by_parity

TEST(RayOracle, InsideByParityDecidesCenterInsideAndFarPointsOutside) {
  struct Setup {
    Mesh mesh;
    Vec3d center;
    double radius;
    std::string what;
  };
  std::vector<Setup> setups;
  setups.push_back({uv_sphere(2000, 1.0, Vec3d(0, 0, 0)), Vec3d(0, 0, 0), 1.0, "uv_sphere 2000"});
  setups.push_back({uv_sphere(2000, 1.0, Vec3d(1000, 0, 0)), Vec3d(1000, 0, 0), 1.0, "uv_sphere 2000 shifted"});
  setups.push_back({icosphere(5000, 2.0, Vec3d(3, -1, 0)), Vec3d(3, -1, 0), 2.0, "icosphere 5120"});
  for (const Setup& s : setups) {
    const Bvh bvh = build_bvh(s.mesh.triangles());
    oracle::Stats stats;
    Rng r(5);
    int asked = 0, decided = 0, wrong = 0;
    std::vector<Vec3f> dirs = {Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1), Vec3f(-1, 0, 0), Vec3f(0, 0, -1)};
    for (int i = 0; i < 40; ++i)
      dirs.push_back(Vec3f(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1))));
    for (const Vec3f& dir : dirs) {
      // The center, a point near the surface inside, and points at 2 r outside in
      // several directions (also behind: the ray then crosses the sphere twice or not).
      const std::vector<std::pair<Vec3d, bool>> points = {
          {s.center, true},
          {s.center + Vec3d(0.9 * s.radius, 0, 0), true},
          {s.center + Vec3d(2 * s.radius, 0, 0), false},
          {s.center + Vec3d(0, -2 * s.radius, 0), false},
          {s.center + Vec3d(1.2 * s.radius, 1.2 * s.radius, -1.2 * s.radius), false}};
      for (const auto& [p, inside] : points) {
        ++asked;
        const auto got = inside_by_parity(bvh, f(p), dir, stats);
        if (!got) continue;
        ++decided;
        if (*got != inside) {
          ++wrong;
          ADD_FAILURE() << s.what << ": point (" << p[0] << ", " << p[1] << ", " << p[2] << ") dir (" << dir[0] << ", "
                        << dir[1] << ", " << dir[2] << ") said " << (*got ? "inside" : "outside");
        }
      }
    }
    EXPECT_EQ(wrong, 0) << s.what;
    EXPECT_GE(decided, asked * 9 / 10) << s.what << ": too many undecided";
    observe(s.what + ": inside_by_parity decided " + std::to_string(decided) + " of " + std::to_string(asked));
  }
}

// A point on the surface (a vertex) is never called strictly inside or outside.
TEST(RayOracle, InsideByParityIsUndecidedOnTheSurface) {
  const Mesh m = icosphere(320, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  oracle::Stats stats;
  Rng r(9);
  for (int i = 0; i < 20; ++i) {
    const Vec3f& v = m.vertices[std::size_t(r.integer(0, std::int64_t(m.vertices.size()) - 1))];
    const Vec3f dir(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1)));
    EXPECT_FALSE(inside_by_parity(bvh, v, dir, stats).has_value()) << "vertex " << i;
  }
}

// ---------------------------------------------------------------------------
// 4. run_effect is deterministic in the thread count


}  // namespace
}  // namespace wtcheck
