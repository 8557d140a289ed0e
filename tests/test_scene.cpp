// Scene campaigns: the icosphere, the exact scene oracle (candidate_leaves, analyze_ray,
// inside_by_parity), the effects (determinism, closest-hit and grazing judgements), the
// scene block of case files with the traversal replay over saved leaves, and the
// `wtcheck scene FILE.json` command line with its input validation.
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

namespace wtcheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_file;
using testing::RunResult;

// Numbers the tests observe, printed so a run documents them.
void observe(const std::string& what) { std::cout << "[ observed ] " << what << "\n"; }

Vec3d d(const Vec3f& v) { return Vec3d(v); }
double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

// ---------------------------------------------------------------------------
// 1. icosphere

// The subdivision level nearest in ratio to `n`, found by scanning every level.
unsigned nearest_level(double n) {
  unsigned best = 0;
  double best_err = INFINITY;
  for (unsigned l = 0; l <= 12; ++l) {
    const double err = std::fabs(std::log(n / (20.0 * std::pow(4.0, double(l)))));
    if (err < best_err) best_err = err, best = l;
  }
  return best;
}

TEST(Icosphere, TriangleCountIsTwentyTimesFourToTheNearestLevel) {
  // Independent expectations, by hand: 20 -> L0, 39 -> L0 (40 is the tie between 20
  // and 80), 41 -> L1, 80 -> L1, 100 -> L1 (80 is 1.25x off, 320 is 3.2x off),
  // 40000 -> L5 (20480 is 1.95x off, 81920 2.05x), 4000000 -> L9 (5242880 is 1.31x off).
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> expected = {
      {1, 20}, {20, 20}, {39, 20}, {41, 80}, {80, 80}, {100, 80}, {1000, 1280}, {40000, 20480}, {4000000, 5242880}};
  for (const auto& [request, tris] : expected) {
    EXPECT_EQ(std::uint64_t(20) << (2 * nearest_level(double(request))), tris) << "the hand table is wrong for " << request;
    const Mesh m = icosphere(request, 1.0, Vec3d(0, 0, 0));
    EXPECT_EQ(m.faces.size(), tris) << "request " << request;
    // Euler: V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(m.vertices.size(), tris / 2 + 2) << "request " << request;
  }
}

// Every undirected edge used by exactly two faces, once in each direction; no two
// vertices share a position; Euler characteristic 2.
void expect_closed_oriented_manifold(const Mesh& m, const std::string& what) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(f[k], m.vertices.size()) << what;
      ASSERT_NE(f[k], f[(k + 1) % 3]) << what;
      ++directed[{f[k], f[(k + 1) % 3]}];
    }
  }
  std::size_t bad = 0, undirected = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    if (n != 1 || it == directed.end() || it->second != 1) ++bad;
    if (e.first < e.second) ++undirected;
  }
  EXPECT_EQ(bad, 0u) << what << ": directed edges used other than once each way";
  EXPECT_EQ(directed.size(), 3 * m.faces.size()) << what;
  EXPECT_EQ(std::int64_t(m.vertices.size()) - std::int64_t(undirected) + std::int64_t(m.faces.size()), 2) << what;
  std::set<std::tuple<float, float, float>> positions;
  for (const Vec3f& v : m.vertices) positions.insert({v[0], v[1], v[2]});
  EXPECT_EQ(positions.size(), m.vertices.size()) << what << ": distinct vertex indices at the same position";
}

TEST(Icosphere, ClosedOutwardAndOnTheSphere) {
  struct Setup {
    std::uint64_t request;
    double radius;
    Vec3d center;
  };
  for (const Setup& s : {Setup{20, 1.0, {0, 0, 0}}, Setup{320, 2.5, {0, 0, 0}}, Setup{20000, 1.0, {0, 0, 0}},
                         Setup{5000, 1.0, {1000, 0, 0}}, Setup{5000, 3.0, {-7, 2, 0.5}}}) {
    const Mesh m = icosphere(s.request, s.radius, s.center);
    const std::string what = "icosphere(" + std::to_string(s.request) + ", r " + std::to_string(s.radius) + ", c.x " +
                             std::to_string(s.center[0]) + ")";
    expect_closed_oriented_manifold(m, what);
    // Signed volume relative to the center, in double: positive, and below the ball's.
    double volume = 0;
    std::size_t inward = 0;
    for (const auto& f : m.faces) {
      const Vec3d a = d(m.vertices[f[0]]) - s.center, b = d(m.vertices[f[1]]) - s.center,
                  c = d(m.vertices[f[2]]) - s.center;
      volume += dot(a, cross(b, c)) / 6.0;
      inward += dot(cross(b - a, c - a), a + b + c) <= 0.0;
    }
    const double ball = 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    EXPECT_GT(volume, 0.0) << what;
    EXPECT_LT(volume, ball) << what;
    EXPECT_GT(volume, (m.faces.size() >= 1280 ? 0.99 : 0.6) * ball) << what;
    EXPECT_EQ(inward, 0u) << what << ": faces whose normal points towards the center";
    // Each coordinate is rounded to float once: within half an ulp of the largest
    // coordinate magnitude per axis, so the distance is within a few such ulps.
    const float extent = float(std::max({std::fabs(s.center[0]), std::fabs(s.center[1]), std::fabs(s.center[2])}) +
                               s.radius);
    const double ulp = double(std::nextafter(extent, INFINITY) - extent);
    double worst = 0;
    for (const Vec3f& v : m.vertices) worst = std::max(worst, std::fabs(norm(d(v) - s.center) - s.radius));
    EXPECT_LE(worst, 2.0 * ulp) << what;
    observe(what + ": signed volume / ball " + std::to_string(volume / ball) + ", max |dist - r| = " +
            std::to_string(worst / ulp) + " ulp(" + std::to_string(extent) + ")");
  }
}

// ---------------------------------------------------------------------------
// 2. candidate_leaves and analyze_ray against brute force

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

Vec3f f(const Vec3d& v) { return Vec3f(float(v[0]), float(v[1]), float(v[2])); }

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

// Rays one to four float ulps above the north pole of a UV sphere at the origin, nearly
// horizontal: above every box (so candidate_leaves, which only has to keep the
// triangles the ray meets, keeps nothing), yet inside the band of the pole's fan.
std::vector<Ray> rays_over_the_pole(int n) {
  Rng r(3);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f + float(r.integer(1, 4)) * 0x1p-23f;
    const double ang = r.uniform(0, 2 * M_PI);
    const Vec3f dir(float(std::cos(ang)), float(std::sin(ang)), float(r.uniform(-1e-7, 1e-7)));
    rays.push_back(Ray{Vec3f(-dir[0], -dir[1], z), dir, 0.0f, INFINITY});
  }
  return rays;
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

struct Tracers {
  std::vector<std::unique_ptr<SceneTracer>> owned;
  std::vector<const SceneTracer*> list;
};

Tracers tracers(const Bvh& bvh, const std::vector<std::pair<const char*, TraversalKind>>& which) {
  Tracers t;
  for (const auto& [k, kind] : which) {
    const KernelInfo* info = find_kernel(k);
    EXPECT_NE(info, nullptr) << k;
    t.owned.push_back(make_bvh_tracer(bvh, *info, kind));
    t.list.push_back(t.owned.back().get());
  }
  return t;
}

TEST(Effects, SameRowsAndSavedCasesWhateverTheThreadCount) {
  const Vec3d c(1000, 0, 0);
  const Mesh m = uv_sphere(20000, 1.0, c);
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight", TraversalKind::standard}, {"plucker", TraversalKind::standard}});
  for (EffectKind kind : kEffects) {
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
      EXPECT_EQ(a.t_error_max_ulps, b.t_error_max_ulps) << what;
      EXPECT_EQ(a.t_error_count, b.t_error_count) << what;
      EXPECT_EQ(a.t_error_sum_ulps, b.t_error_sum_ulps) << what;
      EXPECT_EQ(a.triangle_tests, b.triangle_tests) << what;
      EXPECT_EQ(a.box_tests, b.box_tests) << what;
      EXPECT_EQ(a.saved_cases, b.saved_cases) << what;
      ASSERT_EQ(one.saved[i].size(), three.saved[i].size()) << what;
      EXPECT_EQ(one.saved[i].size(), std::min<std::uint64_t>(5, a.leaks + a.wrong_closest + a.false_hits)) << what;
      for (std::size_t k = 0; k < one.saved[i].size(); ++k) {
        EXPECT_EQ(case_content_hash(one.saved[i][k]), case_content_hash(three.saved[i][k])) << what << " case " << k;
        EXPECT_EQ(case_to_json(one.saved[i][k]), case_to_json(three.saved[i][k])) << what << " case " << k;
        if (k > 0) {
          EXPECT_LT(one.saved[i][k - 1].scene->ray_index, one.saved[i][k].scene->ray_index) << "lowest indices first";
        }
        // A saved case is the ray effect_ray shoots at its index.
        EXPECT_EQ(one.saved[i][k].ray, effect_ray(cfg, one.saved[i][k].scene->ray_index)) << what;
      }
      failures += a.leaks + a.wrong_closest + a.false_hits;
      observe(what + " threads 1|3: leaks " + std::to_string(a.leaks) + "|" + std::to_string(b.leaks) + ", wrong_closest " +
              std::to_string(a.wrong_closest) + ", must_hit " + std::to_string(a.must_hit) + ", must_miss " +
              std::to_string(a.must_miss) + ", false_hits " + std::to_string(a.false_hits) + ", t_err_max " +
              std::to_string(a.t_error_max_ulps) + ", saved " + std::to_string(a.saved_cases));
    }
    EXPECT_EQ(one.oracle.pairs, three.oracle.pairs) << to_string(kind);
    // Plucker fails on this shifted sphere in every effect, so saved cases are compared.
    EXPECT_GT(failures, 0u) << to_string(kind);
  }
}

// ---------------------------------------------------------------------------
// 5. Saved cases replay, the scene block of the case format

class SceneCli : public testing::CliFixture {};

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  std::string s = "wtcheck";
  for (const std::string& a : args) s += " " + a;
  return s + "\nexit " + std::to_string(r.code) + "\n--- stdout:\n" + r.out + "--- stderr:\n" + r.err;
}

Aabb bounds_of(const SceneRecord& s) {
  Aabb b;
  b.lo = s.bounds_lo;
  b.hi = s.bounds_hi;
  return b;
}

TEST_F(SceneCli, PluckerLeaksReplayThroughTheSavedLeaves) {
  const Vec3d c(1000, 0, 0);
  const Mesh m = uv_sphere(40000, 1.0, c);
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"plucker", TraversalKind::standard}, {"watertight", TraversalKind::standard}});
  EffectConfig cfg;
  cfg.kind = EffectKind::interior_visibility;
  cfg.bvh = &bvh;
  cfg.origins = {f(c)};
  cfg.rays = 20000;
  cfg.seed = 1;
  cfg.threads = 2;
  cfg.tracers = t.list;
  cfg.max_saved = 4;
  cfg.scene = "uv_sphere 40000 shifted 1000";
  const EffectResult res = run_effect(cfg);
  observe("plucker+standard interior leaks on uv_sphere 40000 shifted 1000: " + std::to_string(res.rows[0].leaks) +
          " of " + std::to_string(cfg.rays) + "; watertight+standard " + std::to_string(res.rows[1].leaks));
  EXPECT_EQ(res.rows[1].leaks, 0u);
  ASSERT_EQ(res.saved[0].size(), 4u) << "plucker leaked " << res.rows[0].leaks;
  EXPECT_TRUE(res.saved[1].empty());
  const KernelInfo& plucker = *find_kernel("plucker");
  const KernelInfo& watertight = *find_kernel("watertight");
  for (std::size_t k = 0; k < res.saved[0].size(); ++k) {
    const Case& saved = res.saved[0][k];
    ASSERT_TRUE(saved.scene.has_value());
    EXPECT_EQ(saved.scene->kernel, "plucker");
    EXPECT_EQ(saved.scene->traversal, "standard");
    EXPECT_EQ(saved.scene->effect, "interior_visibility");
    EXPECT_EQ(saved.scene->finding, "leak");
    EXPECT_EQ(saved.scene->scene, cfg.scene);
    EXPECT_EQ(saved.scene->bounds_lo, bvh.bounds().lo);
    EXPECT_EQ(saved.scene->bounds_hi, bvh.bounds().hi);
    EXPECT_FALSE(saved.scene->leaves.empty());
    EXPECT_EQ(saved.topology, Topology::mesh_patch);
    // Written, read back, and the scene block identical.
    const fs::path file = dir() / ("case" + std::to_string(k) + ".json");
    const json j = case_to_json(saved);
    write_file(file, j.dump(2) + "\n");
    const Case c = load_case(file);
    EXPECT_EQ(case_to_json(c), j);
    EXPECT_EQ(case_content_hash(c), case_content_hash(saved));
    ASSERT_TRUE(c.scene.has_value());
    const auto kind = traversal_from_string(c.scene->traversal);
    ASSERT_TRUE(kind.has_value());
    KernelStats ks;
    TraversalStats ts;
    const auto p = trace_leaves(c.scene->leaves, c.triangles, bounds_of(*c.scene), c.ray, *plucker.impl, *kind, ks, ts);
    EXPECT_FALSE(p.has_value()) << "case " << k << ": plucker hits through the saved leaves";
    const auto w = trace_leaves(c.scene->leaves, c.triangles, bounds_of(*c.scene), c.ray, *watertight.impl, *kind, ks, ts);
    ASSERT_TRUE(w.has_value()) << "case " << k << ": watertight misses through the saved leaves";
    // And watertight finds, over the saved leaves, the t it finds over the whole BVH.
    const auto full = trace(bvh, c.ray, *watertight.impl, *kind, ks, ts);
    ASSERT_TRUE(full.has_value());
    EXPECT_EQ(w->hit.t, full->hit.t) << "case " << k;
    // The command line agrees.
    const std::vector<std::string> args = {"replay", file.string(), "--json"};
    const RunResult r = run(args);
    ASSERT_EQ(r.code, 0) << describe(args, r);
    const json out = json::parse(r.out);
    ASSERT_TRUE(out.contains("scene_trace")) << r.out;
    const json& st = out.at("scene_trace");
    EXPECT_EQ(st.at("traversal"), "standard");
    EXPECT_EQ(st.at("finding"), "leak");
    EXPECT_EQ(st.at("leaves"), c.scene->leaves.size());
    EXPECT_EQ(st.at("kernels").at("plucker").at("fails_as_recorded"), true) << st.dump(2);
    EXPECT_EQ(st.at("kernels").at("plucker").at("hit"), false) << st.dump(2);
    EXPECT_EQ(st.at("kernels").at("watertight").at("fails_as_recorded"), false) << st.dump(2);
    EXPECT_EQ(st.at("kernels").at("watertight").at("hit"), true) << st.dump(2);
    EXPECT_EQ(st.at("kernels").at("watertight").at("t"), hex_float(w->hit.t));
  }
}

// trace_leaves replays a traversal over saved leaves: it tests a leaf's triangles only
// when the leaf's saved box passes the traversal's slab test (conservative accepts a box
// a hair off the ray that standard rejects), and culls leaves beyond the closest hit.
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

const char* kSmallScene = R"({
  "format": "wtcheck-scene/1",
  "name": "Small",
  "geometry": {"mesh": "uv_sphere", "triangles": 2000, "radius": 1, "shift": [1000, 0, 0]},
  "kernels": ["watertight", "plucker"],
  "traversals": ["standard", "conservative"],
  "seed": 1,
  "effects": [
    {"effect": "interior_visibility", "rays": 3000},
    {"effect": "exact_closest_hit", "rays": 2000, "origin": {"random": 4}},
    {"effect": "grazing_visibility", "rays": 1000}
  ],
  "gate": ["watertight+conservative"]
})";

TEST_F(SceneCli, SceneFileRunsAndReportsEveryEffect) {
  const fs::path scene = dir() / "small.json";
  write_file(scene, kSmallScene);
  const fs::path out = dir() / "out";
  const std::vector<std::string> args = {"scene", scene.string(), "--threads", "2", "--out", out.string()};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  ASSERT_TRUE(fs::exists(out / "report.md"));
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report.at("format"), "wtcheck-scene-report/1");
  EXPECT_EQ(report.at("scene_file"), scene.string());
  EXPECT_EQ(report.at("triangles"), uv_sphere(2000, 1.0, Vec3d(1000, 0, 0)).faces.size());
  EXPECT_EQ(report.at("gate").at("passed"), true);
  std::map<std::string, int> per_effect;
  const std::map<std::string, std::uint64_t> rays = {
      {"interior_visibility", 3000}, {"exact_closest_hit", 2000}, {"grazing_visibility", 1000}};
  for (const json& row : report.at("results")) {
    for (const char* key : {"kernel", "traversal", "scene", "effect", "rays", "leaks", "wrong_closest",
                            "t_error_max_ulps", "t_error_mean_ulps", "must_hit", "must_miss", "false_hits",
                            "saved_cases", "rays_per_second", "box_tests_per_ray", "triangle_tests_per_ray"})
      EXPECT_TRUE(row.contains(key)) << key << " in " << row.dump();
    const std::string effect = row.at("effect");
    ++per_effect[effect];
    ASSERT_TRUE(rays.count(effect)) << effect;
    EXPECT_EQ(row.at("rays"), rays.at(effect)) << row.dump();
    EXPECT_TRUE(row.at("leaks").is_number_unsigned()) << row.dump();
    const bool closest = effect == "exact_closest_hit", grazing = effect == "grazing_visibility";
    EXPECT_EQ(row.at("wrong_closest").is_number_unsigned(), closest) << row.dump();
    EXPECT_EQ(row.at("wrong_closest").is_null(), !closest) << row.dump();
    EXPECT_EQ(row.at("t_error_max_ulps").is_null(), !closest) << row.dump();
    EXPECT_EQ(row.at("must_hit").is_null(), !grazing) << row.dump();
    EXPECT_EQ(row.at("false_hits").is_null(), !grazing) << row.dump();
    if (row.at("kernel") == "watertight" && row.at("traversal") == "conservative") {
      EXPECT_EQ(row.at("leaks"), 0) << row.dump();
      if (closest) {
        EXPECT_EQ(row.at("wrong_closest"), 0) << row.dump();
      }
      if (grazing) {
        EXPECT_EQ(row.at("false_hits"), 0) << row.dump();
      }
    }
  }
  EXPECT_EQ(per_effect, (std::map<std::string, int>{{"interior_visibility", 4}, {"exact_closest_hit", 4},
                                                    {"grazing_visibility", 4}}));
  // Every saved case sits under cases/<kernel>+<traversal>/ and replays.
  std::size_t saved = 0;
  for (const json& row : report.at("results")) saved += row.at("saved_cases").get<std::size_t>();
  std::size_t files = 0;
  if (fs::exists(out / "cases")) {
    for (const auto& e : fs::recursive_directory_iterator(out / "cases")) {
      if (!e.is_regular_file()) continue;
      ++files;
      const Case c = load_case(e.path());
      ASSERT_TRUE(c.scene.has_value()) << e.path();
      EXPECT_EQ(e.path().parent_path().filename().string(), c.scene->kernel + "+" + c.scene->traversal);
      EXPECT_EQ(e.path().filename().string(),
                c.scene->effect + "-" + c.scene->finding + "-" + case_content_hash(c) + ".json");
    }
  }
  EXPECT_EQ(files, saved);
  observe("small scene file: " + std::to_string(saved) + " saved cases");
}

TEST_F(SceneCli, GateOnALeakingPairExitsOne) {
  const fs::path scene = dir() / "leaky.json";
  write_file(scene, R"({
    "format": "wtcheck-scene/1",
    "geometry": {"mesh": "uv_sphere", "triangles": 40000, "shift": [1000, 0, 0]},
    "kernels": ["watertight", "plucker"],
    "traversals": ["standard", "conservative"],
    "effects": [{"effect": "interior_visibility", "rays": 20000}],
    "gate": ["plucker+standard"]
  })");
  const std::vector<std::string> args = {"scene", scene.string(), "--threads", "2", "--out", (dir() / "o1").string()};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 1) << describe(args, r);
  EXPECT_NE(r.err.find("plucker+standard"), std::string::npos) << r.err;
  const json report = json::parse(read_file(dir() / "o1" / "report.json"));
  EXPECT_EQ(report.at("gate").at("passed"), false);
  EXPECT_EQ(report.at("gate").at("failed"), json::array({"plucker+standard"}));
  // The flag replaces the file's gate: watertight+conservative passes.
  const std::vector<std::string> ok = {"scene", scene.string(), "--threads", "2", "--gate", "watertight+conservative",
                                       "--out", (dir() / "o2").string()};
  const RunResult g = run(ok);
  EXPECT_EQ(g.code, 0) << describe(ok, g);
  const json report2 = json::parse(read_file(dir() / "o2" / "report.json"));
  EXPECT_EQ(report2.at("gate").at("passed"), true);
}

struct BadScene {
  const char* name;
  std::string text;              // the scene file; empty: kSmallScene
  std::vector<std::string> extra;  // more arguments
  std::string field;             // the field the message must name
};

// gtest prints parameters in test names and failure messages: the case's name.
void PrintTo(const BadScene& b, std::ostream* os) { *os << b.name; }

std::string small_with(const std::function<void(json&)>& edit) {
  json j = json::parse(kSmallScene);
  edit(j);
  return j.dump(2);
}

std::vector<BadScene> bad_scenes() {
  return {
      {"WrongFormat", small_with([](json& j) { j["format"] = "wtcheck-scene/2"; }), {}, "format"},
      {"UnknownTopLevelKey", small_with([](json& j) { j["colour"] = "red"; }), {}, "colour"},
      {"UnknownEffect", small_with([](json& j) { j["effects"][0]["effect"] = "shadows"; }), {}, "effects[0].effect"},
      {"NegativeRays", small_with([](json& j) { j["effects"][1]["rays"] = -5; }), {}, "effects[1].rays"},
      {"ZeroRays", small_with([](json& j) { j["effects"][2]["rays"] = 0; }), {}, "effects[2].rays"},
      {"UnknownKernel", small_with([](json& j) { j["kernels"][1] = "pluecker"; }), {}, "kernels[1]"},
      {"MeshMissing", small_with([](json& j) { j["geometry"].erase("mesh"); }), {}, "geometry.mesh"},
      {"MeshFileMissing",
       small_with([](json& j) { j["geometry"] = {{"mesh", "file"}, {"path", "no_such_mesh.obj"}}; }),
       {},
       "geometry.path"},
      {"OriginOutside",
       small_with([](json& j) {
         j["geometry"].erase("shift");
         j["effects"][0]["origin"] = {5, 0, 0};
       }),
       {},
       "effects[0].origin"},
      {"OriginOnSecondEffectOutside",
       small_with([](json& j) {
         j["geometry"].erase("shift");
         j["effects"][1]["origin"] = {0, 0, 1.5};
       }),
       {},
       "effects[1].origin"},
      {"GateNotInRun", small_with([](json& j) { j["gate"] = {"moller_trumbore+standard"}; }), {}, "gate"},
      {"ZeroRaysFlag", "", {"--rays", "0"}, "--rays"},
      {"BadThreadsFlag", "", {"--threads", "two"}, "--threads"},
      {"BadSeedInFile", small_with([](json& j) { j["seed"] = 1.5; }), {}, "seed"},
  };
}

class SceneCliBad : public testing::CliFixture, public ::testing::WithParamInterface<BadScene> {};

TEST_P(SceneCliBad, ExitsTwoNamesFileAndFieldAndWritesNothing) {
  const BadScene& b = GetParam();
  const fs::path scene = dir() / "bad_scene.json";
  write_file(scene, b.text.empty() ? std::string(kSmallScene) : b.text);
  const fs::path out = dir() / "out";
  std::vector<std::string> args = {"scene", scene.string(), "--out", out.string()};
  args.insert(args.end(), b.extra.begin(), b.extra.end());
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  // A flag error names the flag; a file error names the file and the field.
  if (b.field.rfind("--", 0) != 0) {
    EXPECT_NE(r.err.find(scene.string()), std::string::npos) << describe(args, r);
    EXPECT_NE(r.err.find("'" + b.field + "'"), std::string::npos) << describe(args, r);
  } else {
    EXPECT_NE(r.err.find(b.field), std::string::npos) << describe(args, r);
  }
  EXPECT_FALSE(fs::exists(out)) << describe(args, r);
}

INSTANTIATE_TEST_SUITE_P(All, SceneCliBad, ::testing::ValuesIn(bad_scenes()),
                         [](const ::testing::TestParamInfo<BadScene>& i) { return std::string(i.param.name); });

TEST_F(SceneCli, FileAndMeshTogetherIsAnInputError) {
  const fs::path scene = dir() / "small.json";
  write_file(scene, kSmallScene);
  const fs::path out = dir() / "out";
  const std::vector<std::string> args = {"scene", scene.string(), "--mesh", "sphere:1000", "--out", out.string()};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("--mesh"), std::string::npos) << describe(args, r);
  EXPECT_NE(r.err.find(scene.string()), std::string::npos) << "the message does not name the file\n" << describe(args, r);
  EXPECT_FALSE(fs::exists(out)) << describe(args, r);
}

// ---------------------------------------------------------------------------
// 7. exact_closest_hit on an unshifted sphere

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
TEST(Meshes, UvSphereOfATinyRequestEnclosesItsCenter) {
  for (std::uint64_t n : {1, 4, 8, 9, 16}) {
    const Mesh m = uv_sphere(n, 1.0, Vec3d(0, 0, 0));
    expect_closed_oriented_manifold(m, "uv_sphere(" + std::to_string(n) + ")");
    double volume = 0;
    for (const auto& fc : m.faces)
      volume += dot(d(m.vertices[fc[0]]), cross(d(m.vertices[fc[1]]), d(m.vertices[fc[2]]))) / 6.0;
    EXPECT_GT(volume, 0.0) << "uv_sphere(" << n << "): " << m.faces.size() << " faces";
  }
}

// ---------------------------------------------------------------------------
// 8. grazing_visibility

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
