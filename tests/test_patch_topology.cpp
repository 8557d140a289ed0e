// The patch topology against a plain reference (ordered maps over coordinate bits and
// vertex-id pairs), on random patches with shared, degenerate and non-manifold edges,
// signed zeros and excluded triangles, small and large, analysed in turn on one thread so
// that the reused scratch space of one call cannot leak into the next; and on patches
// that repeat the pattern of the one before, nearly or wholly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "judge/patch_topology.h"

namespace wtcheck {
namespace {

using Bits = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;

Bits bits_of(const Vec3f& v) {
  return {std::bit_cast<std::uint32_t>(v[0]), std::bit_cast<std::uint32_t>(v[1]), std::bit_cast<std::uint32_t>(v[2])};
}

// The topology by definition: ids in order of first use (each id's first corner kept),
// pairs of uses of proper edges by different triangles.
PatchTopology reference(const std::vector<Triangle>& tris, const std::vector<char>& include) {
  PatchTopology p;
  const std::size_t n = tris.size();
  auto included = [&](std::size_t t) { return include.empty() || include[t]; };
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  std::map<Bits, int> vertex;
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int c = 0; c < 3; ++c) {
      const auto [it, added] = vertex.try_emplace(bits_of(tris[t][c]), int(vertex.size()));
      if (added) {
        p.vertex_use.push_back(0);
        p.vertex_corner.push_back(int(3 * t) + c);
      }
      p.vertex_id[t][std::size_t(c)] = it->second;
      ++p.vertex_use[std::size_t(it->second)];
    }
  }
  std::map<std::pair<int, int>, int> edge;
  std::vector<std::vector<int>> uses;
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = p.vertex_id[t][std::size_t((k + 1) % 3)], b = p.vertex_id[t][std::size_t((k + 2) % 3)];
      const auto [it, added] = edge.try_emplace({std::min(a, b), std::max(a, b)}, int(edge.size()));
      if (added) uses.emplace_back();
      p.edge_id[t][std::size_t(k)] = it->second;
      uses[std::size_t(it->second)].push_back(int(3 * t) + k);
    }
  }
  for (const std::vector<int>& u : uses) {
    p.edge_use.push_back(int(u.size()));
    p.edge_slots.push_back({u[0], u.size() > 1 ? u[1] : -1});
    if (!p.proper(u[0])) continue;
    for (std::size_t i = 0; i < u.size(); ++i)
      for (std::size_t j = i + 1; j < u.size(); ++j)
        if (u[i] / 3 != u[j] / 3) p.shared_pairs.push_back({u[i], u[j]});
  }
  return p;
}

// A patch of `n` triangles over `vertices` corners drawn from a few coordinates (signed
// zeros among them): many shared edges, some used three or more times, some degenerate
// triangles.
std::vector<Triangle> random_patch(std::mt19937& rng, std::size_t n, std::size_t vertices) {
  const float coords[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 3.0f, 1e-40f, 7.25f};
  std::uniform_int_distribution<int> coord(0, 7);
  std::vector<Vec3f> pool(vertices);
  for (Vec3f& v : pool) v = Vec3f{coords[coord(rng)], coords[coord(rng)], coords[coord(rng)]};
  // Mostly neighbours in the pool (shared edges), now and then any vertex.
  std::uniform_int_distribution<std::size_t> any(0, vertices - 1), near(0, 2);
  std::vector<Triangle> tris(n);
  for (Triangle& t : tris) {
    const std::size_t base = any(rng);
    for (int c = 0; c < 3; ++c) t[c] = pool[(base + near(rng)) % vertices];
    if (near(rng) == 0) t[2] = pool[any(rng)];
  }
  return tris;
}

void expect_same(const PatchTopology& got, const PatchTopology& want) {
  EXPECT_EQ(got.vertex_id, want.vertex_id);
  EXPECT_EQ(got.edge_id, want.edge_id);
  EXPECT_EQ(got.edge_use, want.edge_use);
  EXPECT_EQ(got.vertex_use, want.vertex_use);
  EXPECT_EQ(got.vertex_corner, want.vertex_corner);
  EXPECT_EQ(got.edge_slots, want.edge_slots);
  auto sorted = [](std::vector<std::array<int, 2>> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(got.shared_pairs), sorted(want.shared_pairs));
}

TEST(PatchTopology, AgreesWithTheReferenceOnSmallAndLargePatchesInTurn) {
  std::mt19937 rng(7);
  // Sizes on both sides of the linear scan's limit and of the table's growth, large after
  // small and small after large.
  const std::size_t sizes[] = {1, 5, 8, 9, 40, 3000, 2, 700, 12, 5000, 300, 6};
  PatchTopology got;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t n : sizes) {
      for (std::size_t vertices : {std::size_t(3), n / 2 + 3, 3 * n}) {
        const std::vector<Triangle> tris = random_patch(rng, n, vertices);
        std::vector<char> include;
        if (round == 1) {
          include.resize(n);
          for (char& c : include) c = char(rng() % 3 != 0);
        }
        analyze_patch(tris, include, got);
        SCOPED_TRACE(testing::Message() << "n=" << n << " vertices=" << vertices << " round=" << round);
        expect_same(got, reference(tris, include));
      }
    }
  }
}

// A grid of n x n unit squares at height `z`, two triangles each, wound alike.
std::vector<Triangle> grid(int n, float z) {
  std::vector<Triangle> tris;
  const auto at = [z](int i, int j) { return Vec3f{float(i), float(j), z}; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      tris.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
      tris.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
    }
  return tris;
}

// Every corner at `from` moved to `to`.
void move_vertex(std::vector<Triangle>& tris, const Vec3f& from, const Vec3f& to) {
  for (Triangle& t : tris)
    for (int c = 0; c < 3; ++c)
      if (bits_of(t[c]) == bits_of(from)) t[c] = to;
}

// Patches of one size in turn, each like the one before in its corners' pattern or nearly:
// the analysis of each is its own, whatever the one before was. Each near miss follows a
// clean grid, so it is checked against the grid's analysis; the grid moved, which has the
// same ids, takes it.
TEST(PatchTopology, APatchLikeTheOneBeforeIsAnalysedAsItself) {
  std::vector<std::vector<Triangle>> near_misses;
  // Two vertices made one (every use of the first moved onto the second).
  near_misses.push_back(grid(6, 2.5f));
  move_vertex(near_misses.back(), {1, 1, 2.5f}, {4, 4, 2.5f});
  // One use of a shared vertex moved apart.
  near_misses.push_back(grid(6, 2.5f));
  near_misses.back()[14][0][1] += 0.25f;
  // One use of a vertex at 0 with -0 instead: a different vertex.
  near_misses.push_back(grid(6, 0.0f));
  near_misses.back()[20][1][2] = -0.0f;
  // The triangles in the opposite order.
  near_misses.push_back(grid(6, 0.0f));
  std::reverse(near_misses.back().begin(), near_misses.back().end());
  // Each triangle's corners rotated.
  near_misses.push_back(grid(6, 0.0f));
  for (Triangle& t : near_misses.back()) t = Triangle{{t[1], t[2], t[0]}};
  PatchTopology got;
  const auto analyse = [&got](const std::vector<Triangle>& tris) {
    const std::uint64_t before = patch_analyses_reused();
    analyze_patch(tris, {}, got);
    expect_same(got, reference(tris, {}));
    return patch_analyses_reused() - before;
  };
  for (std::size_t i = 0; i < near_misses.size(); ++i) {
    SCOPED_TRACE(testing::Message() << "near miss " << i);
    analyse(grid(6, 0.0f));
    // The same mesh placed anew takes the grid's analysis.
    EXPECT_EQ(analyse(grid(6, 2.5f)), 1u);
    EXPECT_EQ(analyse(near_misses[i]), 0u);
  }
}

TEST(PatchTopology, SignedZerosAreDifferentVertices) {
  const std::vector<Triangle> tris = {
      {{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}},
      {{{-0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}},
  };
  PatchTopology p;
  analyze_patch(tris, {}, p);
  EXPECT_EQ(p.vertex_use.size(), 4u);
  // The edge from (1,0,0) to (0,1,0) is shared, the others are not.
  ASSERT_EQ(p.shared_pairs.size(), 1u);
  EXPECT_EQ(p.shared_pairs[0], (std::array<int, 2>{0, 3}));
  EXPECT_TRUE(p.opposite(0, 3));
}

}  // namespace
}  // namespace wtcheck
