// The oracle's shared work: a pair decided from the ray's frame and its vertices' frames
// (shared between the triangles of a case) is decided as it is alone, and the premise's
// moderate-range shortcut never changes the premise.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include "generators/generator.h"
#include "oracle/band_lanes.h"
#include "oracle/frame.h"
#include "oracle/oracle.h"
#include "oracle/premise.h"
#include "judge/patch_topology.h"
#include "oracle_test_pairs.h"

namespace wtcheck {
namespace {

// A pair's three vertex frames, each made alone, and the band's edge enclosures on them
// (e[k] for the edge opposite vertex k). Not copied: `pv` points into it.
struct PairFrames {
  oracle::VertexFrame v[3];
  const oracle::VertexFrame* pv[3];
  oracle::Enc e[3];
  PairFrames(const Ray& ray, const oracle::RayFrame& f, const Triangle& tri)
      : v{oracle::make_vertex_frame(ray, f, tri[0]), oracle::make_vertex_frame(ray, f, tri[1]),
          oracle::make_vertex_frame(ray, f, tri[2])},
        pv{&v[0], &v[1], &v[2]},
        e{oracle::band_edge(v[2].band, v[1].band), oracle::band_edge(v[0].band, v[2].band),
          oracle::band_edge(v[1].band, v[0].band)} {}
  PairFrames(const PairFrames&) = delete;
};

// Premise by the staged replay with its shortcut, as `classify` computes it.
oracle::Premise staged_premise(const Ray& ray, const Triangle& tri) {
  const oracle::RayFrame f = oracle::make_ray_frame(ray);
  oracle::PremiseVertex v[3];
  for (int i = 0; i < 3; ++i) v[i] = oracle::make_vertex_frame(ray, f, tri[i]).premise;
  const oracle::PremiseVertex* const pv[3] = {&v[0], &v[1], &v[2]};
  return oracle::paper_premise(ray, f.premise, pv);
}

TEST(OracleFrames, SharedVertexFramesDecideEveryPairAsAlone) {
  std::uint64_t shared = 0;
  for (const GeneratorInfo& g : all_generators()) {
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(7, i);
      std::vector<oracle::PairResult> each(c.triangles.size());
      oracle::Stats s1, s2;
      oracle::classify_each(c.ray, c.triangles, each, s1);
      for (std::size_t t = 0; t < c.triangles.size(); ++t)
        expect_same(each[t], oracle::classify(c.ray, c.triangles[t], s2),
                    std::string(g.name) + " case " + std::to_string(i) + " triangle " + std::to_string(t));
      EXPECT_EQ(s1.pairs, s2.pairs);
      EXPECT_EQ(s1.exact_path, s2.exact_path);
      EXPECT_EQ(s1.exact_t, s2.exact_t);
      shared += c.triangles.size() > 1;
    }
  }
  EXPECT_GT(shared, 0u);  // some cases have vertices to share
}

// A patch whose float scales on one axis span more than kExactScaleGap: the patch-wide
// range (ScaleRange) cannot vouch for its edges, and each triangle's B - A and C - A are
// checked, here found inexact. A fan of nine triangles in the plane z = 0 around a hub
// whose x is 2^-40 (1 + 2^-23), the rim's about -4 with its last bit set: the hub's offsets
// from the origin are exact (the origin's x is 0), its edges to the rim are not. The ray
// misses every triangle by two opposite signs, so a patch path that took the edges for
// exact would take the shortcut and count no exact path where the lone pair counts one.
TEST(OracleFrames, PatchScaleRangeLeavesEachTriangleItsEdgeCheck) {
  const Ray ray{Vec3f(0.0f, 0.5f, -10.0f), Vec3f(0.25f, 0.0f, 1.0f), 0.0f, INFINITY};
  const Vec3f hub(0x1.000002p-40f, 0.5f, 0.0f);
  std::vector<Vec3f> rim;
  for (int i = 0; i < 10; ++i) {
    const float a = 0.3f * float(i);
    rim.emplace_back(-(4.0f + 0x1p-21f) - 0.25f * std::cos(a), 0.5f + 3.0f * std::sin(a) - 1.0f, 0.0f);
  }
  std::vector<Triangle> tris;
  for (int i = 0; i + 1 < 10; ++i) tris.push_back(Triangle{{hub, rim[std::size_t(i)], rim[std::size_t(i) + 1]}});
  PatchTopology topo;
  analyze_patch(tris, {}, topo);
  std::vector<oracle::PairResult> by_ids(tris.size());
  oracle::Stats patch, lone;
  oracle::classify_each(ray, tris, oracle::PatchIds{topo.vertex_id, int(topo.vertex_use.size())}, by_ids, patch);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const oracle::PairResult r = oracle::classify(ray, tris[t], lone);
    expect_same(by_ids[t], r, "fan triangle " + std::to_string(t));
    EXPECT_EQ(r.category, oracle::Category::outside);
  }
  EXPECT_EQ(patch.pairs, tris.size());
  EXPECT_EQ(patch.exact_path, lone.exact_path);
  EXPECT_EQ(lone.exact_path, tris.size());  // every triangle's edges are inexact in double
}

// The judge's path: vertex frames by the patch topology's ids, each pair through the
// shortcut for robust misses by opposite signs where it applies. Both must decide as the
// general path does, pair by pair, and the shortcut must have been taken.
TEST(OracleFrames, PatchIdsAndTheOppositeMissShortcutDecideAsTheGeneralPath) {
  std::uint64_t shortcut_shaped = 0, pairs = 0;
  for (const GeneratorInfo& g : all_generators()) {
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(5, i);
      PatchTopology topo;
      analyze_patch(c.triangles, {}, topo);
      std::vector<oracle::PairResult> by_ids(c.triangles.size()), by_corners(c.triangles.size());
      oracle::Stats s1, s2, s3;
      oracle::classify_each(c.ray, c.triangles, oracle::PatchIds{topo.vertex_id, int(topo.vertex_use.size())}, by_ids,
                            s1);
      // The judge's ids, each vertex found by its first corner.
      oracle::classify_each(c.ray, c.triangles,
                            oracle::PatchIds{topo.vertex_id, int(topo.vertex_use.size()), topo.vertex_corner},
                            by_corners, s3);
      EXPECT_EQ(s3.pairs, s1.pairs);
      EXPECT_EQ(s3.exact_path, s1.exact_path);
      EXPECT_EQ(s3.exact_t, s1.exact_t);
      const oracle::RayFrame f = oracle::make_ray_frame(c.ray);
      for (std::size_t t = 0; t < c.triangles.size(); ++t) {
        const Triangle& tri = c.triangles[t];
        const PairFrames pf(c.ray, f, tri);
        const auto& pv = pf.pv;
        const auto& e = pf.e;
        bool exact = true;
        for (int k = 0; k < 3; ++k) {
          double d;
          exact &= oracle::exact_difference(tri[1][k], tri[0][k], d);
          exact &= oracle::exact_difference(tri[2][k], tri[0][k], d);
        }
        const oracle::PairResult general = oracle::classify_general(c.ray, tri, f, pv, e, exact, s2);
        const std::string where = std::string(g.name) + " case " + std::to_string(i) + " triangle " + std::to_string(t);
        expect_same(by_ids[t], general, where);
        expect_same(by_corners[t], general, where + " (by corners)");
        expect_same(oracle::classify(c.ray, tri, f, pv, e, exact, s2), general, where);
        const auto& r = general;
        bool opposite = false, fixed = true;
        for (int a = 0; a < 3; ++a) {
          fixed &= r.edge_robust[a] != oracle::RobustSign::undecided;
          for (int b = 0; b < 3; ++b) opposite |= oracle::robustly(r.edge_robust[a], 1) && oracle::robustly(r.edge_robust[b], -1);
        }
        shortcut_shaped += opposite && fixed && r.facing_robust && r.premise.holds();
        ++pairs;
      }
      EXPECT_EQ(s1.pairs, c.triangles.size());
      EXPECT_EQ(s1.exact_path + s1.exact_t, (s2.exact_path + s2.exact_t) / 2);
    }
  }
  EXPECT_GT(shortcut_shaped, pairs / 2);  // most pairs are of the shortcut's shape
}

// Two floats whose scales differ by at most 28 have an exact difference in double (the
// rule the oracle skips TwoSum by); at 30 some do not.
TEST(OracleFrames, CloseFloatScalesMeanAnExactDifference) {
  std::mt19937_64 rng(29);
  int close = 0;
  for (int n = 0; n < 2000000; ++n) {
    // a: any finite float. c: a random float whose biased exponent is a's minus 0..31
    // (0 is the subnormals and zero), of either sign.
    const std::uint32_t abits = std::uint32_t(rng());
    const std::uint32_t ea = (abits >> 23) & 0xffu;
    if (ea == 0xffu) continue;
    const std::uint32_t drop = std::uint32_t(rng() % 32);
    const std::uint32_t ec = ea > drop ? ea - drop : 0;
    const std::uint32_t cbits = (std::uint32_t(rng()) & 0x807fffffu) | (ec << 23);
    const float a = std::bit_cast<float>(abits), c = std::bit_cast<float>(cbits);
    const int gap = std::abs(int(oracle::float_scale(a)) - int(oracle::float_scale(c)));
    double d;
    const bool exact = oracle::exact_difference(a, c, d);
    if (gap <= oracle::kExactScaleGap) {
      ++close;
      ASSERT_TRUE(exact) << a << " - " << c;
    }
  }
  EXPECT_GT(close, 500000);
  // (1 + 2^-23) - 2^-30 (1 + 2^-23) needs 54 bits.
  const float a = 0x1.000002p0f, c = 0x1.000002p-30f;
  double d;
  EXPECT_EQ(int(oracle::float_scale(a)) - int(oracle::float_scale(c)), 30);
  EXPECT_FALSE(oracle::exact_difference(a, c, d));
}

// A vertex frame's exact offset, taken from the scales where they are close and from
// TwoSum otherwise, is TwoSum's on every axis: scale gaps on both sides of the rule's,
// zeros, subnormals, the largest floats, infinities and NaNs.
TEST(OracleFrames, AVertexOffsetIsExactExactlyWhereTwoSumSaysSo) {
  std::mt19937_64 rng(31);
  const float special[] = {0.0f, -0.0f, 0x1p-149f, -0x1.8p-140f, 0x1.fffffep127f, -0x1p127f, INFINITY, -INFINITY, NAN};
  // Mostly 0..47 below the scale e (0 is the subnormals and zero); now and then a special value.
  const auto draw = [&](std::uint32_t e) {
    if (rng() % 16 == 0) return special[rng() % std::size(special)];
    const std::uint32_t drop = std::uint32_t(rng() % 48);
    const std::uint32_t ec = e > drop ? e - drop : 0;
    return std::bit_cast<float>((std::uint32_t(rng()) & 0x807fffffu) | (ec << 23));
  };
  int inexact = 0, beyond_rule = 0;
  for (int n = 0; n < 300000; ++n) {
    Ray ray;
    ray.dir = {0.25f, -0.5f, 1.0f};
    Vec3f p;
    for (int k = 0; k < 3; ++k) {
      // Both drawn below one scale, from the subnormals' to the largest floats'.
      const std::uint32_t e = 1 + std::uint32_t(rng() % 254);
      ray.org[k] = draw(e);
      p[k] = draw(e);
    }
    bool want = true;
    for (int k = 0; k < 3; ++k) {
      double d;
      want &= oracle::exact_difference(p[k], ray.org[k], d);
      beyond_rule += std::abs(int(oracle::float_scale(p[k])) - int(oracle::float_scale(ray.org[k]))) >
                     oracle::kExactScaleGap;
    }
    const oracle::RayFrame f = oracle::make_ray_frame(ray);
    ASSERT_EQ(oracle::make_vertex_frame(ray, f, p).offset_exact, want) << n;
    inexact += !want;
  }
  // Both answers occur, and many pairs are past the scale rule.
  EXPECT_GT(inexact, 10000);
  EXPECT_GT(beyond_rule, 100000);
}

TEST(OracleFrames, StagedPremiseEqualsTheFullReplayOnEveryGenerator) {
  std::uint64_t outside = 0;
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(3, i);
      for (const Triangle& t : c.triangles) {
        const oracle::Premise full = oracle::paper_premise(c.ray, t);
        EXPECT_EQ(staged_premise(c.ray, t), full) << g.name << " case " << i;
        outside += !full.holds();
      }
    }
  EXPECT_GT(outside, 0u);  // the subnormal generator leaves the premise
}

// Sheared coordinates and ray limits at the ends of the moderate range [2^-16, 2^16]: the
// shortcut applies and the full replay agrees that nothing leaves the normal range. Just
// below the range the triangle stage can underflow, and the shortcut must not apply.
TEST(OracleFrames, ModerateRangeShortcutHoldsAtItsEnds) {
  std::mt19937_64 rng(11);
  const float ends[] = {0x1p-16f, 0x1.000002p-16f, 0x1.fffffep15f, 0x1p16f, 0.0f};
  std::uniform_int_distribution<int> pick(0, 4), sign(0, 1);
  auto coord = [&] { return (sign(rng) ? -1.0f : 1.0f) * ends[pick(rng)]; };
  int applied = 0;
  for (int n = 0; n < 20000; ++n) {
    // Ray along +z from the origin: the sheared coordinates are the world ones.
    const float tnear = sign(rng) ? 0.0f : ends[pick(rng) % 4];
    const Ray ray{Vec3f(0, 0, 0), Vec3f(0, 0, 1), tnear, sign(rng) ? INFINITY : 0x1p16f};
    Triangle t;
    for (int v = 0; v < 3; ++v) t[v] = Vec3f(coord(), coord(), coord());
    const oracle::RayFrame f = oracle::make_ray_frame(ray);
    bool all_moderate = f.premise.moderate_range;
    for (int v = 0; v < 3; ++v) all_moderate &= oracle::make_vertex_frame(ray, f, t[v]).premise.moderate;
    ASSERT_TRUE(all_moderate);
    applied += all_moderate;
    EXPECT_TRUE(oracle::paper_premise(ray, t).holds()) << n;
    EXPECT_EQ(staged_premise(ray, t), oracle::paper_premise(ray, t)) << n;
  }
  EXPECT_EQ(applied, 20000);
  // Below the range: edge products near 2^-140 (24 significant bits, so inexact as
  // subnormals) underflow; the staged replay flags it too.
  const float s = 0x1.555556p-70f;
  const Triangle tiny{{Vec3f(s, 0, 1), Vec3f(0, s, 1), Vec3f(-s, -s, 1)}};
  const Ray ray{Vec3f(0, 0, 0), Vec3f(0, 0, 1), 0.0f, INFINITY};
  EXPECT_FALSE(oracle::make_vertex_frame(ray, oracle::make_ray_frame(ray), tiny[0]).premise.moderate);
  EXPECT_TRUE(oracle::paper_premise(ray, tiny).underflow);
  EXPECT_TRUE(staged_premise(ray, tiny).underflow);
}

// The memo computes an edge's exact sign once, gives the reversed edge its negation, and
// keeps the newest kCapacity edges: an older one is computed again (never a wrong sign).
TEST(OracleFrames, EdgeSignMemoComputesAnEdgeOnceAndNegatesItReversed) {
  constexpr int kCapacity = oracle::EdgeSignMemo::kCapacity, kOld = 8, kEdges = kCapacity + kOld;
  std::vector<oracle::VertexFrame> frames(kEdges + 1);
  oracle::EdgeSignMemo memo;
  int calls = 0;
  const auto sign_of_edge = [](int i) { return i % 3 - 1; };
  const auto edge = [&](int i, bool reversed, int computed) {
    const auto exact = [&] { return ++calls, computed; };
    const oracle::VertexFrame *a = &frames[std::size_t(i)], *b = &frames[std::size_t(i) + 1];
    return reversed ? memo.sign(b, a, exact) : memo.sign(a, b, exact);
  };
  for (int i = 0; i < kEdges; ++i) EXPECT_EQ(edge(i, false, sign_of_edge(i)), sign_of_edge(i));
  EXPECT_EQ(calls, kEdges);
  // The newest kCapacity, either way round: kept (a computation would give 7).
  for (int i = kOld; i < kEdges; ++i) {
    EXPECT_EQ(edge(i, true, 7), -sign_of_edge(i)) << i;
    EXPECT_EQ(edge(i, false, 7), sign_of_edge(i)) << i;
  }
  EXPECT_EQ(calls, kEdges);
  // The oldest were let go: computed again, each once, and kept again.
  for (int i = 0; i < kOld; ++i) EXPECT_EQ(edge(i, true, -sign_of_edge(i)), -sign_of_edge(i)) << i;
  EXPECT_EQ(calls, kEdges + kOld);
  for (int i = 0; i < kOld; ++i) EXPECT_EQ(edge(i, false, 7), sign_of_edge(i)) << i;
  EXPECT_EQ(calls, kEdges + kOld);
}

// Each stage is checked exactly on its own: a ray stage, a vertex stage or a triangle stage
// that alone underflows makes the pair leave the premise, its sheared vertices moderate or
// not. The direction's minor component 2^-130 is an exact quotient (no underflow at the ray
// stage); its product with a vertex's z of 24 significant bits is not.
TEST(OracleFrames, AStageThatAloneUnderflowsLeavesThePremise) {
  const Ray ray{Vec3f(0, 0, 0), Vec3f(0x1p-130f, 0, 1), 0.0f, INFINITY};
  const float z = 0x1.555556p-2f;
  const Triangle moderate{{Vec3f(0.5f, 0.25f, z), Vec3f(-0.5f, 0.25f, 1), Vec3f(0, -0.5f, 1)}};
  const oracle::RayFrame f = oracle::make_ray_frame(ray);
  EXPECT_TRUE(f.premise.tiny);
  EXPECT_FALSE(f.premise.underflow);
  const oracle::VertexFrame a = oracle::make_vertex_frame(ray, f, moderate[0]);
  const oracle::VertexFrame b = oracle::make_vertex_frame(ray, f, moderate[1]);
  EXPECT_TRUE(a.premise.moderate && b.premise.moderate);
  EXPECT_TRUE(a.premise.underflow);   // 2^-130 z rounds
  EXPECT_FALSE(b.premise.underflow);  // 2^-130 exactly: tiny, not an underflow
  EXPECT_TRUE(oracle::paper_premise(ray, moderate).underflow);
  EXPECT_EQ(staged_premise(ray, moderate), oracle::paper_premise(ray, moderate));
  oracle::Stats stats;
  EXPECT_TRUE(oracle::classify(ray, moderate, stats).premise.underflow);
  // The same triangle with that vertex's z a power of two: no stage underflows.
  const Triangle exact{{Vec3f(0.5f, 0.25f, 0.25f), moderate[1], moderate[2]}};
  EXPECT_TRUE(oracle::paper_premise(ray, exact).holds());
  EXPECT_EQ(staged_premise(ray, exact), oracle::paper_premise(ray, exact));
  // A ray stage that underflows: 2^-130 / 3 rounds.
  const Ray inexact{Vec3f(0, 0, 0), Vec3f(0x1p-130f, 0, 3), 0.0f, INFINITY};
  EXPECT_TRUE(oracle::make_ray_frame(inexact).premise.underflow);
  EXPECT_TRUE(oracle::paper_premise(inexact, exact).underflow);
  EXPECT_EQ(staged_premise(inexact, exact), oracle::paper_premise(inexact, exact));
}

// A pair an earlier stage has put outside the premise still has its triangle stage's
// overflow found: the stage is skipped only where all of its inputs are at most 2^16 in
// magnitude.
TEST(OracleFrames, AnUnderflowedPairStillHasItsOverflowFound) {
  const Ray ray{Vec3f(0, 0, 0), Vec3f(0x1p-130f, 0, 1), 0.0f, INFINITY};
  const float z = 0x1.555556p-2f;  // 2^-130 z rounds: this vertex's stage underflows
  const Triangle huge{{Vec3f(0.5f, 0.25f, z), Vec3f(0x1p100f, 0x1p100f, 1), Vec3f(-0x1p100f, 0x1p100f, 1)}};
  const oracle::RayFrame f = oracle::make_ray_frame(ray);
  EXPECT_TRUE(oracle::make_vertex_frame(ray, f, huge[0]).premise.underflow);
  EXPECT_GT(oracle::make_vertex_frame(ray, f, huge[1]).premise.x, 0x1p16f);
  const oracle::Premise full = oracle::paper_premise(ray, huge);
  EXPECT_TRUE(full.underflow);
  EXPECT_TRUE(full.overflow);  // the edge products are near 2^200
  EXPECT_EQ(staged_premise(ray, huge), full);
  oracle::Stats stats;
  EXPECT_TRUE(oracle::classify(ray, huge, stats).premise.overflow);
  // At the bound, 2^16, nothing can overflow, and the skipped stage reports none.
  const Triangle bounded{{huge[0], Vec3f(0x1p16f, 0x1p16f, 1), Vec3f(-0x1p16f, 0x1p16f, 1)}};
  EXPECT_EQ(oracle::make_vertex_frame(ray, f, bounded[1]).premise.x, 0x1p16f);
  const oracle::Premise at_bound = oracle::paper_premise(ray, bounded);
  EXPECT_TRUE(at_bound.underflow);
  EXPECT_FALSE(at_bound.overflow);
  EXPECT_EQ(staged_premise(ray, bounded), at_bound);
  // A ray range beyond the bound takes the triangle stage: tfar |det| overflows.
  const Ray far{ray.org, ray.dir, 0.0f, 0x1p120f};
  EXPECT_TRUE(oracle::paper_premise(far, bounded).overflow);
  EXPECT_EQ(staged_premise(far, bounded), oracle::paper_premise(far, bounded));
}

// The screen (oracle/band.h): on every generator's pairs, and on random boxes over the
// magnitudes the band produces, an edge's screened midpoint is band_edge's bit for bit
// and its radius no smaller, and so is the determinant's.
TEST(OracleFrames, TheScreenNeverNarrowsTheBand) {
  std::uint64_t edges = 0;
  auto check = [&](const oracle::BandVertex v[3], const std::string& where) {
    const oracle::BandSummary sm[3] = {oracle::band_summary(v[0]), oracle::band_summary(v[1]),
                                       oracle::band_summary(v[2])};
    oracle::Enc band[3], screen[3];
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 2) % 3, b = (k + 1) % 3;
      band[k] = oracle::band_edge(v[a], v[b]);
      screen[k] = oracle::screen_edge(v[a], sm[a], v[b], sm[b]);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(screen[k].m), std::bit_cast<std::uint64_t>(band[k].m)) << where;
      ASSERT_GE(screen[k].r, band[k].r) << where;
      ++edges;
    }
    ASSERT_GE(oracle::band_det(screen).r, oracle::band_det(band).r) << where;
  };
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(9, i);
      const oracle::RayFrame f = oracle::make_ray_frame(c.ray);
      for (const Triangle& t : c.triangles) {
        const PairFrames pf(c.ray, f, t);
        const oracle::BandVertex v[3] = {pf.v[0].band, pf.v[1].band, pf.v[2].band};
        check(v, std::string(g.name) + " case " + std::to_string(i));
      }
    }
  // Random boxes: midpoints of either sign with exponents from -160 to 130 (or zero), radii
  // a random fraction 2^-10 to 2^-60 of them plus the band's floor 2^-149, so that each
  // term of band_cross2's radius dominates somewhere.
  std::mt19937_64 rng(41);
  std::uniform_int_distribution<int> exponent(-160, 130), fraction(10, 60), coin(0, 7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  auto value = [&] { return coin(rng) == 0 ? 0.0 : (coin(rng) < 4 ? -1 : 1) * std::ldexp(mantissa(rng), exponent(rng)); };
  auto enc = [&] {
    const double m = value();
    return oracle::Enc{m, std::ldexp(std::fabs(m), -fraction(rng)) + 0x1p-149};
  };
  for (int n = 0; n < 200000; ++n) {
    oracle::BandVertex v[3];
    for (auto& x : v) x = {enc(), enc(), enc()};
    check(v, "random boxes " + std::to_string(n));
  }
  EXPECT_GT(edges, 600000u);
}

// On a closed mesh the screen decides most pairs, and each as the general decision does.
TEST(OracleFrames, TheScreenDecidesMostPairsOfAMeshAsTheGeneralPath) {
  const GeneratorInfo* g = find_generator("closed_small");
  ASSERT_NE(g, nullptr);
  std::uint64_t pairs = 0, screened = 0;
  for (std::uint64_t i = 0; i < 40; ++i) {
    const Case c = g->make(13, i);
    const oracle::RayFrame f = oracle::make_ray_frame(c.ray);
    for (std::size_t t = 0; t < c.triangles.size(); ++t) {
      const Triangle& tri = c.triangles[t];
      const PairFrames pf(c.ray, f, tri);
      const oracle::ScreenVertex sv[3] = {oracle::screen_vertex(pf.v[0]), oracle::screen_vertex(pf.v[1]),
                                          oracle::screen_vertex(pf.v[2])};
      const oracle::ScreenVertex* const psv[3] = {&sv[0], &sv[1], &sv[2]};
      const oracle::ScreenedMiss m = oracle::screen_opposite_miss(f, pf.pv, psv, oracle::edges_exact(tri, pf.pv));
      ++pairs;
      if (!m.applies) continue;
      ++screened;
      oracle::Stats stats;
      expect_same(oracle::opposite_miss_result(m.s, m.det),
                  oracle::classify_general(c.ray, tri, f, pf.pv, pf.e, m.edges_exact, stats),
                  "closed_small case " + std::to_string(i) + " triangle " + std::to_string(t));
      EXPECT_EQ(stats.exact_path + stats.exact_t, 0u);
    }
  }
  EXPECT_GT(screened, pairs * 9 / 10) << screened << " of " << pairs;
}

// A lone pair skips the premise replay and the float scales where the inputs and the
// band's boxes show it plain (`lone_pair_plain`): that must never
// say plain where the replay's stages do not, and the lone pair's result must be the one
// from whole frames. On every generator's pairs, and on pairs of special magnitudes:
// coordinates at the ends of the moderate range and beyond, zeros, subnormal and huge
// direction components.
TEST(OracleFrames, PlainFromTheBoxesOnlyWhereTheReplayIsPlain) {
  std::uint64_t pairs = 0, box_plain = 0, stage_plain = 0;
  auto check = [&](const Ray& ray, const Triangle& tri, const std::string& where) {
    const ShearAxes ax = shear_axes(ray.dir);
    const oracle::BandRay s = oracle::band_ray(ray, ax);
    const oracle::BandVertex bv[3] = {oracle::band_vertex(ray, ax, s, tri[0]), oracle::band_vertex(ray, ax, s, tri[1]),
                                      oracle::band_vertex(ray, ax, s, tri[2])};
    const oracle::RayFrame f = oracle::make_ray_frame(ray);
    const PairFrames pf(ray, f, tri);
    bool vertices = true;
    for (const auto& v : pf.v) vertices &= oracle::screen_vertex(v).plain;
    const bool by_boxes = oracle::lone_pair_plain(ray, tri, ax, oracle::moderate_boxes(bv));
    const bool by_stages = oracle::plain_pair(f, vertices, oracle::edges_exact(tri, pf.pv));
    ++pairs;
    box_plain += by_boxes;
    stage_plain += by_stages;
    ASSERT_TRUE(!by_boxes || by_stages) << where;
    expect_same_decision([&](oracle::Stats& st) { return oracle::classify(ray, tri, st); },
                         [&](oracle::Stats& st) { return oracle::classify(ray, tri, f, pf.pv, st); }, where);
  };
  for_each_generator_pair(17, check);
  EXPECT_GT(box_plain, pairs / 2);
  for_each_special_pair(80000, [&](const Ray& ray, const Triangle& tri, int n) {
    check(ray, tri, "special pair " + std::to_string(n));
  });
  EXPECT_GT(box_plain, 0u);
  EXPECT_GT(stage_plain, box_plain);  // the boxes are a sufficient condition, not the rule
  // A direction with a NaN or an infinite component is never plain: the boxes' test reads
  // finite boxes only, and a NaN box would pass unseen through its smallest and largest
  // ends. (Not classified: no case file gives the oracle such a ray.)
  for (const float bad : {NAN, INFINITY, -INFINITY})
    for (int k = 0; k < 3; ++k) {
      Vec3f dir(0.25f, 0.5f, 1.0f);
      dir[k] = bad;
      const Ray ray{Vec3f(0.25f, 0.5f, 0.25f), dir, 0.0f, INFINITY};
      const Triangle tri{{Vec3f(1, 1, 1), Vec3f(-1, 1, 1.5f), Vec3f(1, -1, 1)}};
      const ShearAxes ax = shear_axes(ray.dir);
      const oracle::BandRay s = oracle::band_ray(ray, ax);
      const oracle::BandVertex bv[3] = {oracle::band_vertex(ray, ax, s, tri[0]),
                                        oracle::band_vertex(ray, ax, s, tri[1]),
                                        oracle::band_vertex(ray, ax, s, tri[2])};
      EXPECT_FALSE(oracle::lone_pair_plain(ray, tri, ax, oracle::moderate_boxes(bv))) << bad << " in component " << k;
    }
  // Pairs with moderate boxes and close coordinates that the replay calls not plain, one
  // for each condition on the ray: a tiny shear constant in x, then in y (2^-100 over
  // 2^30); a tiny product in x, then in y, from a minor component below 2^-100 (2^-140 over
  // 2^-60 makes 2^-80, times an offset of about 2^-60); a range that is not moderate; a
  // float 1 / Dz that overflows (Dz = 2^-130).
  const float b = 0x1p14f;
  struct Named {
    const char* what;
    Ray ray;
    Triangle tri;
  };
  const Named cases[] = {
      {"tiny shear constant in x", Ray{Vec3f(1, 1, 1024), Vec3f(0x1p-100f, 0, 0x1p30f), 0.0f, INFINITY},
       Triangle{{Vec3f(b, b, 0x1p30f), Vec3f(-b, b, 0x1.8p30f), Vec3f(b, -b, 0x1p30f)}}},
      {"tiny shear constant in y", Ray{Vec3f(1, 1, 1024), Vec3f(0, 0x1p-100f, 0x1p30f), 0.0f, INFINITY},
       Triangle{{Vec3f(b, b, 0x1p30f), Vec3f(-b, b, 0x1.8p30f), Vec3f(b, -b, 0x1p30f)}}},
      {"tiny product in x", Ray{Vec3f(0.5f, 0.5f, 0x1p-70f), Vec3f(0x1p-140f, 0, 0x1p-60f), 0.0f, INFINITY},
       Triangle{{Vec3f(1, 1, 0x1p-60f), Vec3f(-1, 1, 0x1.8p-60f), Vec3f(1, -1, 0x1p-60f)}}},
      {"tiny product in y", Ray{Vec3f(0.5f, 0.5f, 0x1p-70f), Vec3f(0, 0x1p-140f, 0x1p-60f), 0.0f, INFINITY},
       Triangle{{Vec3f(1, 1, 0x1p-60f), Vec3f(-1, 1, 0x1.8p-60f), Vec3f(1, -1, 0x1p-60f)}}},
      {"tnear below the moderate range", Ray{Vec3f(0.25f, 0.5f, 0.25f), Vec3f(0, 0, 1), 0x1p-20f, INFINITY},
       Triangle{{Vec3f(1, 1, 1), Vec3f(-1, 1, 1.5f), Vec3f(1, -1, 1)}}},
      {"1 / Dz overflows", Ray{Vec3f(0.5f, 0.5f, 0x1p-140f), Vec3f(0, 0, 0x1p-130f), 0.0f, INFINITY},
       Triangle{{Vec3f(1, 0.75f, 0x1p-140f + 0x1p-130f), Vec3f(-1, 1, 0x1p-140f + 0x1.8p-130f),
                 Vec3f(0.75f, -1, 0x1p-140f + 0x1p-130f)}}},
  };
  for (const Named& n : cases) {
    const oracle::RayFrame f = oracle::make_ray_frame(n.ray);
    const PairFrames pf(n.ray, f, n.tri);
    bool vertices = true;
    for (const auto& v : pf.v) vertices &= oracle::screen_vertex(v).plain;
    EXPECT_FALSE(oracle::plain_pair(f, vertices, oracle::edges_exact(n.tri, pf.pv))) << n.what;
    EXPECT_TRUE(oracle::coordinates_close(n.ray, n.tri)) << n.what;
    const oracle::BandVertex boxes[3] = {pf.v[0].band, pf.v[1].band, pf.v[2].band};
    EXPECT_TRUE(oracle::moderate_boxes(boxes)) << n.what;
    check(n.ray, n.tri, n.what);
  }
}

// The lanes' band against the scalar one, bit for bit (a -0 and a +0 differ here): every
// box and edge enclosure of the pair, and the verdict of the boxes' ends. In a function
// built for AVX2, as the lanes are; "" where they agree.
[[gnu::target("avx2")]] std::string lane_band_differs(const Ray& ray, const Triangle& tri) {
  const ShearAxes ax = shear_axes(ray.dir);
  const oracle::BandRay s = oracle::band_ray(ray, ax);
  const oracle::LaneBand lanes = oracle::lane_band(ray, tri, ax, s);
  const oracle::BandVertex v[3] = {oracle::band_vertex(ray, ax, s, tri[0]), oracle::band_vertex(ray, ax, s, tri[1]),
                                   oracle::band_vertex(ray, ax, s, tri[2])};
  const oracle::Enc e[3] = {oracle::band_edge(v[2], v[1]), oracle::band_edge(v[0], v[2]),
                            oracle::band_edge(v[1], v[0])};
  const auto same = [](const oracle::Enc& a, const oracle::Enc& b) {
    return std::bit_cast<std::uint64_t>(a.m) == std::bit_cast<std::uint64_t>(b.m) &&
           std::bit_cast<std::uint64_t>(a.r) == std::bit_cast<std::uint64_t>(b.r);
  };
  for (int i = 0; i < 3; ++i) {
    const oracle::BandVertex l = lanes.vertex(i);
    if (!same(l.x, v[i].x) || !same(l.y, v[i].y) || !same(l.z, v[i].z)) return "box " + std::to_string(i);
    if (!same(lanes.edge(i), e[i])) return "edge " + std::to_string(i);
  }
  double lo, hi;
  oracle::box_ends(lanes, lo, hi);
  if (oracle::moderate_ends(lo, hi) != oracle::moderate_boxes(v)) return "moderate boxes";
  return "";
}

// The lone pair's two builds (oracle/band_lanes.h): the lanes' band has the scalar band's
// bits, and the two builds give the same result and stats, on every generator's pairs and
// on the special pairs. Skipped on a CPU without AVX2, where only the scalar build runs.
TEST(OracleFrames, LaneBandIsTheScalarBandBitForBit) {
  if (!oracle::oracle_lanes_available()) GTEST_SKIP() << "this CPU has no AVX2: the lone pair runs its scalar build only";
  std::uint64_t pairs = 0;
  auto check = [&](const Ray& ray, const Triangle& tri, const std::string& where) {
    ++pairs;
    const std::string differs = lane_band_differs(ray, tri);
    ASSERT_EQ(differs, "") << where;
    expect_same_decision(
        [&](oracle::Stats& st) { return oracle::classify_lone(ray, tri, oracle::OracleBuild::scalar, st); },
        [&](oracle::Stats& st) { return oracle::classify_lone(ray, tri, oracle::OracleBuild::lanes, st); }, where);
  };
  for_each_generator_pair(29, check);
  for_each_special_pair(80000, [&](const Ray& ray, const Triangle& tri, int n) {
    check(ray, tri, "special pair " + std::to_string(n));
  });
  EXPECT_GT(pairs, 80000u);
}

}  // namespace
}  // namespace wtcheck
