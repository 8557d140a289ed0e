// Scene meshes: the icosphere (triangle counts, closed, outward, on the sphere) and the
// UV sphere of a tiny request.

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

using scene_test::observe;
using scene_test::d;
using scene_test::norm;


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


}  // namespace
}  // namespace wtcheck
