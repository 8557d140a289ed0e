// The patch screen in lanes (oracle/patch_lanes.h) against the scalar screen it stands
// for: each vertex's point, each group of four triangles' signs, and whole patches'
// results and stats. Skipped on a CPU without AVX2, where only the scalar build runs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "generators/generator.h"
#include "judge/patch_topology.h"
#include "oracle/frame.h"
#include "oracle/oracle.h"
#include "oracle/patch_lanes.h"
#include "oracle_test_pairs.h"

namespace wtcheck {
namespace {

namespace pl = oracle::patch_lanes;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// A triangle's corners as the lanes see them: vertex 0 again in lane 3, as the patch pads
// its last group.
struct CornerLanes {
  const Vec3f* q[4];
  explicit CornerLanes(const Triangle& tri) : q{&tri[0], &tri[1], &tri[2], &tri[0]} {}
};

// The lanes' points of a triangle's corners against screen_vertex of each corner's frame,
// bit for bit (a -0 and a +0 differ here): x and y, and the summary where the vertex is
// plain, a NaN `mu` where it is not; and the scale ranges' verdict against ScaleRange's.
// Counts the plain vertices of lanes 0-2 into `plain`. "" where they agree.
[[gnu::target("avx2")]] std::string screen_points_differ(const Ray& ray, const Triangle& tri, std::uint64_t& plain) {
  const oracle::RayFrame f = oracle::make_ray_frame(ray);
  const pl::RayConstants c = pl::ray_constants(ray, f);
  const int axis[3] = {f.ax.kx, f.ax.ky, f.ax.kz};
  const CornerLanes corners(tri);
  pl::ScreenPoint out[4];
  pl::ScaleLanes lanes_range;
  pl::screen_points(c, axis, corners.q, out, lanes_range);
  oracle::ScaleRange range;
  for (int l = 0; l < 4; ++l) {
    const oracle::VertexFrame v = oracle::make_vertex_frame(ray, f, *corners.q[l]);
    const oracle::ScreenVertex sv = oracle::screen_vertex(v);
    range.add(v);
    const std::string lane = " of lane " + std::to_string(l);
    if (!same_bits(out[l].v[0], v.band.x.m)) return "x" + lane;
    if (!same_bits(out[l].v[1], v.band.y.m)) return "y" + lane;
    if (!sv.plain) {
      if (!std::isnan(out[l].v[2])) return "mu of a vertex that is not plain" + lane;
      continue;
    }
    plain += l < 3;
    if (!same_bits(out[l].v[2], sv.summary.mu)) return "mu" + lane;
    if (!same_bits(out[l].v[3], sv.summary.rho2)) return "rho2" + lane;
  }
  if (pl::edges_exact(lanes_range) != range.edges_exact()) return "the scale ranges";
  return "";
}

TEST(PatchLanes, ScreenPointsAreTheScalarScreenVertices) {
  if (!oracle::oracle_lanes_available()) GTEST_SKIP() << "this CPU has no AVX2: the patch runs its scalar build only";
  std::uint64_t vertices = 0, plain = 0;
  for_each_generator_pair(31, [&](const Ray& ray, const Triangle& tri, const std::string& where) {
    vertices += 3;
    ASSERT_EQ(screen_points_differ(ray, tri, plain), "") << where;
  });
  EXPECT_GT(plain, vertices * 9 / 10);  // most of the generators' vertices are plain
  const std::uint64_t generator_plain = plain;
  for_each_special_pair(80000, [&](const Ray& ray, const Triangle& tri, int n) {
    ASSERT_EQ(screen_points_differ(ray, tri, plain), "") << "special pair " << n;
  });
  // Both kinds among the special vertices.
  EXPECT_GT(plain - generator_plain, 20000u);
  EXPECT_LT(plain - generator_plain, 220000u);
}

// Four triangles of one ray through the lanes' triangle screen against the scalar screen
// of each (screen_edge, fixed_opposite_signs), lane l from `tris[l]`: the same verdict,
// and where every vertex is plain the same signs. Counts the first `lanes` triangles it
// decided into `decided`, those with a vertex that is not plain into `not_plain`. "" where
// they agree.
[[gnu::target("avx2")]] std::string screened_triangles_differ(const Ray& ray, const Triangle* const tris[4],
                                                             int lanes, std::uint64_t& decided,
                                                             std::uint64_t& not_plain) {
  const oracle::RayFrame f = oracle::make_ray_frame(ray);
  const pl::RayConstants c = pl::ray_constants(ray, f);
  const int axis[3] = {f.ax.kx, f.ax.ky, f.ax.kz};
  pl::ScreenPoint points[4][4];
  pl::ScaleLanes range;
  const pl::ScreenPoint* v[3][4];
  for (int l = 0; l < 4; ++l) {
    const CornerLanes corners(*tris[l]);
    pl::screen_points(c, axis, corners.q, points[l], range);
    for (int i = 0; i < 3; ++i) v[i][l] = &points[l][i];
  }
  const pl::Decision d = pl::screen_triangles(v);
  for (int l = 0; l < 4; ++l) {
    const Triangle& tri = *tris[l];
    const oracle::VertexFrame vf[3] = {oracle::make_vertex_frame(ray, f, tri[0]),
                                       oracle::make_vertex_frame(ray, f, tri[1]),
                                       oracle::make_vertex_frame(ray, f, tri[2])};
    const oracle::ScreenVertex sv[3] = {oracle::screen_vertex(vf[0]), oracle::screen_vertex(vf[1]),
                                        oracle::screen_vertex(vf[2])};
    const oracle::Enc e[3] = {oracle::screen_edge(vf[2].band, sv[2].summary, vf[1].band, sv[1].summary),
                              oracle::screen_edge(vf[0].band, sv[0].summary, vf[2].band, sv[2].summary),
                              oracle::screen_edge(vf[1].band, sv[1].summary, vf[0].band, sv[0].summary)};
    const bool plain = sv[0].plain & sv[1].plain & sv[2].plain;
    std::int8_t s[3], det;
    const bool applies = oracle::fixed_opposite_signs(e, plain, s, det);
    const std::string lane = " of lane " + std::to_string(l);
    if (((d.applies >> l) & 1u) != unsigned(applies)) return "the verdict" + lane;
    decided += applies & (l < lanes);
    if (!plain) {
      not_plain += l < lanes;
      continue;
    }
    // The result's index: bit k where edge k is positive, bit 3 where the determinant is.
    const unsigned pattern = d.sign_pattern(unsigned(l));
    for (int k = 0; k < 3; ++k)
      if (((pattern >> k) & 1u) != unsigned(s[k] > 0)) return "edge " + std::to_string(k) + lane;
    if (((pattern >> 3) & 1u) != unsigned(det > 0)) return "the determinant" + lane;
    if (pattern > 15u) return "the index" + lane;
  }
  return "";
}

TEST(PatchLanes, ScreenedTrianglesAreTheScalarScreen) {
  if (!oracle::oracle_lanes_available()) GTEST_SKIP() << "this CPU has no AVX2: the patch runs its scalar build only";
  std::uint64_t mesh_pairs = 0, mesh_decided = 0, decided = 0, not_plain = 0;
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(37, i);
      const std::size_t n = c.triangles.size();
      const bool mesh = std::string(g.name) == "closed_small";
      for (std::size_t t0 = 0; t0 < n; t0 += 4) {
        const Triangle* tris[4];
        for (std::size_t l = 0; l < 4; ++l) tris[l] = &c.triangles[std::min(t0 + l, n - 1)];
        const int lanes = int(std::min<std::size_t>(4, n - t0));
        std::uint64_t& into = mesh ? mesh_decided : decided;
        ASSERT_EQ(screened_triangles_differ(c.ray, tris, lanes, into, not_plain), "")
            << g.name << " case " << i << " triangle " << t0;
        mesh_pairs += mesh ? std::uint64_t(lanes) : 0u;
      }
    }
  EXPECT_GT(mesh_decided, mesh_pairs * 9 / 10);  // the screen decides most of a mesh's pairs
  EXPECT_GT(decided, 0u);
  const std::uint64_t generator_not_plain = not_plain;
  for_each_special_pair(40000, [&](const Ray& ray, const Triangle& tri, int n) {
    const Triangle* tris[4] = {&tri, &tri, &tri, &tri};
    ASSERT_EQ(screened_triangles_differ(ray, tris, 1, decided, not_plain), "") << "special pair " << n;
  });
  EXPECT_GT(not_plain - generator_not_plain, 5000u);  // many special pairs have a vertex that is not plain
}

// A patch of nine triangles around the pair's vertex 0 (a fan), its rim from the pair's
// other two vertices: enough triangles for the screen, with the pair's magnitudes. Empty
// where a rim vertex is not finite (the oracle takes finite vertices only).
std::vector<Triangle> fan_around(const Triangle& tri) {
  std::vector<Vec3f> rim;
  for (int i = 0; i < 10; ++i) {
    const float a = 0.35f * float(i), ca = std::cos(a), sa = std::sin(a);
    Vec3f p;
    for (int k = 0; k < 3; ++k) {
      p[k] = tri[0][k] + ca * (tri[1][k] - tri[0][k]) + sa * (tri[2][k] - tri[0][k]);
      if (!std::isfinite(p[k])) return {};
    }
    rim.push_back(p);
  }
  std::vector<Triangle> fan;
  for (std::size_t i = 0; i + 1 < rim.size(); ++i) fan.push_back(Triangle{{tri[0], rim[i], rim[i + 1]}});
  return fan;
}

// Whole patches through both builds of classify_each: the same results, the same stats.
void expect_same_patch(const Ray& ray, const std::vector<Triangle>& tris, const std::string& where) {
  PatchTopology topo;
  analyze_patch(tris, {}, topo);
  const oracle::PatchIds ids{topo.vertex_id, int(topo.vertex_use.size())};
  std::vector<oracle::PairResult> scalar(tris.size()), lanes(tris.size());
  oracle::Stats s1, s2;
  oracle::classify_each(ray, tris, ids, oracle::OracleBuild::scalar, scalar, s1);
  oracle::classify_each(ray, tris, ids, oracle::OracleBuild::lanes, lanes, s2);
  for (std::size_t t = 0; t < tris.size(); ++t) expect_same(lanes[t], scalar[t], where + " triangle " + std::to_string(t));
  EXPECT_EQ(s1.pairs, tris.size()) << where;
  EXPECT_EQ(s2.pairs, s1.pairs) << where;
  EXPECT_EQ(s2.exact_path, s1.exact_path) << where;
  EXPECT_EQ(s2.exact_t, s1.exact_t) << where;
}

TEST(PatchLanes, PatchesDecideAsTheScalarPatch) {
  if (!oracle::oracle_lanes_available()) GTEST_SKIP() << "this CPU has no AVX2: the patch runs its scalar build only";
  const std::uint64_t lanes_before = oracle::lane_patches_screened();
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(41, i);
      expect_same_patch(c.ray, c.triangles, std::string(g.name) + " case " + std::to_string(i));
    }
  // Every closed_small case and most fans are screened in lanes, not on the scalar path.
  EXPECT_GT(oracle::lane_patches_screened() - lanes_before, 500u);
  // A ray whose range is not moderate (tnear 2^-140): the screen decides none of its pairs
  // (plain_pair), and the paper's premise fails on some.
  const GeneratorInfo* mesh = find_generator("closed_small");
  ASSERT_NE(mesh, nullptr);
  for (std::uint64_t i = 0; i < 20; ++i) {
    Case c = mesh->make(43, i);
    c.ray.tnear = 0x1p-140f;
    expect_same_patch(c.ray, c.triangles, "closed_small case " + std::to_string(i) + " with tnear 2^-140");
  }
  // Fans of nine triangles and eleven vertices: a last group of one triangle, and of three
  // vertices and a spare lane.
  std::uint64_t fans = 0;
  const std::uint64_t fans_before = oracle::lane_patches_screened();
  for_each_special_pair(20000, [&](const Ray& ray, const Triangle& tri, int n) {
    const std::vector<Triangle> fan = fan_around(tri);
    if (fan.empty()) return;
    ++fans;
    expect_same_patch(ray, fan, "fan around special pair " + std::to_string(n));
  });
  EXPECT_GT(fans, 10000u);
  EXPECT_GT(oracle::lane_patches_screened() - fans_before, fans / 8);  // a fair share of them in lanes
}

}  // namespace
}  // namespace wtcheck
