// Exactly one hit (docs/single_hit.md): `watertight_single` reports a ray through an inner
// edge or vertex once, where the paper's kernel reports every triangle around it; a
// silhouette counts 0 or 2; the judge sorts double hits by place and counts single-hit
// violations; `--gate-double-hits` fails a gated kernel on them.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "campaign/campaign.h"
#include "cli_fixture.h"
#include "generators/generator.h"
#include "judge/judge.h"
#include "kernels/registry.h"
#include "reports/report_json.h"
#include "reports/report_parse.h"

namespace wtcheck {
namespace {

int hits_of(const char* kernel, const Ray& ray, std::span<const Triangle> tris) {
  std::vector<std::optional<KernelHit>> out(tris.size());
  KernelStats st;
  find_kernel(kernel)->impl->intersect(ray, tris, out, st);
  int n = 0;
  for (const auto& h : out) n += h.has_value();
  return n;
}

// A fan of `n` triangles around the hub (0, 0, 0) in the plane z = 0, with rim points on
// a lattice (so that every coordinate is exact), wound counter-clockwise seen from +z.
std::vector<Triangle> lattice_fan() {
  const Vec3f rim[] = {Vec3f(4, 0, 0),  Vec3f(3, 3, 0),  Vec3f(0, 5, 0),   Vec3f(-2, 2, 0),
                       Vec3f(-4, -1, 0), Vec3f(-1, -4, 0), Vec3f(2, -3, 0)};
  std::vector<Triangle> fan;
  const int n = int(std::size(rim));
  for (int i = 0; i < n; ++i) fan.push_back(Triangle{{Vec3f(0, 0, 0), rim[i], rim[(i + 1) % n]}});
  return fan;
}

TEST(SingleHit, RayThroughTheHubOfAFanIsReportedOnceFromEitherSide) {
  const std::vector<Triangle> fan = lattice_fan();
  for (const float dz : {1.0f, -1.0f}) {
    // Straight down the axis and tilted: the hub is on the ray either way.
    for (const Vec3f d : {Vec3f(0, 0, dz), Vec3f(0.25f, -0.125f, dz), Vec3f(-0.5f, 0.375f, dz)}) {
      const Ray ray{Vec3f(-2 * d[0], -2 * d[1], -2 * d[2]), d, 0.0f, INFINITY};
      SCOPED_TRACE(::testing::Message() << d[0] << " " << d[1] << " " << d[2]);
      EXPECT_EQ(hits_of("watertight_single", ray, fan), 1);
      EXPECT_GT(hits_of("watertight", ray, fan), 1);  // the paper's rule: zero counts as inside
      // Front faces are seen from +z looking down (dz < 0).
      EXPECT_EQ(hits_of("watertight_single_cull", ray, fan), dz < 0 ? 1 : 0);
    }
  }
}

TEST(SingleHit, RayThroughAnInnerEdgeIsReportedOnceWhateverTheWindings) {
  // Two triangles sharing the edge (0,0,0)-(0,4,0), on opposite sides of it.
  const Vec3f p(0, 0, 0), q(0, 4, 0), left(-3, 1, 0), right(3, 2, 0);
  const Ray ray{Vec3f(0, 1.5f, 1), Vec3f(0, 0, -1), 0.0f, INFINITY};
  for (int flip = 0; flip < 4; ++flip) {
    const Triangle a = flip & 1 ? Triangle{{p, left, q}} : Triangle{{p, q, left}};
    const Triangle b = flip & 2 ? Triangle{{q, right, p}} : Triangle{{q, p, right}};
    const Triangle pair[] = {a, b};
    SCOPED_TRACE(flip);
    EXPECT_EQ(hits_of("watertight_single", ray, pair), 1);
    EXPECT_EQ(hits_of("watertight", ray, pair), 2);
  }
}

TEST(SingleHit, SilhouetteEdgeCountsZeroOrTwo) {
  // Both triangles on the same side of the shared edge, as the ray sees them (a fold).
  const Vec3f p(0, 0, 0), q(0, 4, 0);
  const Ray ray{Vec3f(0, 1.5f, 1), Vec3f(0, 0, -1), 0.0f, INFINITY};
  for (const float side : {-3.0f, 3.0f}) {
    const Triangle pair[] = {Triangle{{p, q, Vec3f(side, 1, 0)}}, Triangle{{q, p, Vec3f(side, 2, -1)}}};
    const int n = hits_of("watertight_single", ray, pair);
    EXPECT_TRUE(n == 0 || n == 2) << side << ": " << n;
  }
}

// Random lattice height fields seen along random lattice directions through lattice
// points: every ray through a vertex or an edge of the surface, which covers the ray's
// neighbourhood once, is reported exactly once.
TEST(SingleHit, LatticeHeightFieldsAreCrossedOnceAtEveryVertexAndEdge) {
  std::mt19937_64 rng(5);
  // Gentle enough (height steps of at most 2, direction tilted by at most 0.25 per axis)
  // that every ray crosses the field once.
  std::uniform_int_distribution<int> height(-1, 1), slope(-2, 2);
  constexpr int N = 6;
  int rays = 0, paper_multiple = 0;
  for (int field = 0; field < 40; ++field) {
    float h[N + 1][N + 1];
    for (auto& row : h)
      for (float& v : row) v = float(height(rng));
    std::vector<Triangle> tris;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        const Vec3f a(float(i), float(j), h[i][j]), b(float(i + 1), float(j), h[i + 1][j]);
        const Vec3f c(float(i), float(j + 1), h[i][j + 1]), d(float(i + 1), float(j + 1), h[i + 1][j + 1]);
        tris.push_back(Triangle{{a, b, d}});
        tris.push_back(Triangle{{a, d, c}});
      }
    for (int k = 0; k < 20; ++k) {
      // A steep direction (|dz| dominant), so the field projects one-to-one along it.
      const Vec3f dir(0.125f * float(slope(rng)), 0.125f * float(slope(rng)), -1.0f);
      // Through an inner vertex, or the midpoint of an inner edge (half-integer coordinates).
      const int i = 1 + int(rng() % (N - 1)), j = 1 + int(rng() % (N - 1));
      const int kind = int(rng() % 3);
      Vec3f target(float(i), float(j), h[i][j]);
      if (kind == 1) target = Vec3f(i + 0.5f, float(j), 0.5f * (h[i][j] + h[i + 1][j]));
      if (kind == 2) target = Vec3f(i + 0.5f, j + 0.5f, 0.5f * (h[i][j] + h[i + 1][j + 1]));
      const Ray ray{Vec3f(target[0] - 8 * dir[0], target[1] - 8 * dir[1], target[2] - 8 * dir[2]), dir, 0.0f,
                    INFINITY};
      ++rays;
      EXPECT_EQ(hits_of("watertight_single", ray, tris), 1) << field << " " << k;
      paper_multiple += hits_of("watertight", ray, tris) > 1;
    }
  }
  EXPECT_EQ(rays, 800);
  EXPECT_GT(paper_multiple, 0);  // the same rays catch the paper's kernel reporting twice
}

// The judge on a hand-made inner edge: two hits are a double hit there and a violation,
// one is right, none is a violation (and a crack is not required: the pair is in band).
TEST(SingleHit, JudgeSortsTheInnerEdgeCases) {
  Case c;
  const Vec3f p(0, 0, 0), q(0, 4, 0);
  c.triangles = {Triangle{{p, q, Vec3f(-3, 1, 0)}}, Triangle{{q, p, Vec3f(3, 2, 0)}}};
  c.ray = Ray{Vec3f(0, 1.5f, 1), Vec3f(0, 0, -1), 0.0f, INFINITY};
  c.topology = Topology::shared_edge;
  CaseFacts facts;
  oracle::Stats os;
  facts.establish(c, os);
  const KernelHit h{1.0f, 0.5f, 0.25f, 0.25f};
  Judge judge;
  const std::optional<KernelHit> both[] = {h, h}, one[] = {h, std::nullopt}, none[] = {std::nullopt, std::nullopt};
  const KernelInfo& k = *find_kernel("watertight");
  const Counts two = judge.judge(k, c, facts, both).counts;
  EXPECT_EQ(two.double_hits, 1u);
  EXPECT_EQ(two.double_hits_inner_edge, 1u);
  EXPECT_EQ(two.double_hits_silhouette_edge, 0u);
  EXPECT_EQ(two.single_hit_violations, 1u);
  const Counts right = judge.judge(k, c, facts, one).counts;
  EXPECT_EQ(right.double_hits, 0u);
  EXPECT_EQ(right.single_hit_violations, 0u);
  const Counts missed = judge.judge(k, c, facts, none).counts;
  EXPECT_EQ(missed.single_hit_violations, 1u);
  EXPECT_EQ(missed.double_hits, 0u);
}

CampaignConfig shared_feature_campaign() {
  CampaignConfig cfg;
  for (const char* k : {"watertight", "watertight_single", "watertight_single_cull", "moller_trumbore"})
    cfg.kernels.push_back(find_kernel(k));
  for (const char* g : {"fans", "shared_edges", "vertex_exact", "axis_ties", "edge_aimed", "large_offset", "subnormal"})
    cfg.generators.push_back(find_generator(g));
  cfg.cases = 3000;
  cfg.threads = 2;
  cfg.shrink = false;
  return cfg;
}

TEST(SingleHit, CampaignFindsNoViolationForTheSingleKernelAndSomeForTheOthers) {
  CampaignConfig cfg = shared_feature_campaign();
  cfg.gate = cfg.kernels;
  cfg.gate_double_hits = true;
  const CampaignResult r = run_campaign(cfg, {});
  Counts total[4];
  for (const ResultRow& row : r.rows)
    for (std::size_t k = 0; k < cfg.kernels.size(); ++k)
      if (row.kernel == cfg.kernels[k]->name) total[k] += row.counts;
  for (const int k : {1, 2}) {
    SCOPED_TRACE(cfg.kernels[std::size_t(k)]->name);
    EXPECT_EQ(total[k].false_negatives, 0u);
    EXPECT_EQ(total[k].cracks, 0u);
    EXPECT_EQ(total[k].single_hit_violations, 0u);
    EXPECT_EQ(total[k].double_hits_inner_edge + total[k].double_hits_inner_vertex, 0u);
  }
  EXPECT_GT(total[0].single_hit_violations, 0u);
  EXPECT_GT(total[0].double_hits_inner_edge, 0u);
  EXPECT_GT(total[0].double_hits_inner_vertex, 0u);
  EXPECT_GT(total[3].single_hit_violations, 0u);
  // The gate with --gate-double-hits: watertight and moller_trumbore fail, the single ones pass.
  EXPECT_EQ(r.gate_failed, (std::vector<std::string>{"watertight", "moller_trumbore"}));
  // The counts and the rule survive a round trip through report.json.
  const CampaignResult back = report_from_json(report_to_json(r), "report.json");
  EXPECT_TRUE(back.gate_double_hits);
  for (std::size_t i = 0; i < r.rows.size(); ++i) EXPECT_EQ(back.rows[i].counts.single_hit_violations, r.rows[i].counts.single_hit_violations);
  EXPECT_EQ(failed_gates(back), r.gate_failed);
  // Without the flag the single kernels still pass (they have no false negative or crack).
  CampaignResult relaxed = r;
  relaxed.gate_double_hits = false;
  for (const std::string& k : failed_gates(relaxed)) EXPECT_EQ(k.find("watertight_single"), std::string::npos) << k;
}

class SingleHitCli : public testing::CliFixture {};

TEST_F(SingleHitCli, GateDoubleHitsExitsOneNamingTheKernel) {
  const auto r = run({"campaign", "--kernels", "watertight,watertight_single", "--generators", "fans", "--cases", "2000",
                      "--gate", "all", "--gate-double-hits", "--out", "o"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("single-hit violations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("watertight"), std::string::npos);
  EXPECT_EQ(r.err.find("watertight_single"), std::string::npos) << r.err;
  const auto ok = run({"campaign", "--kernels", "watertight_single", "--generators", "fans", "--cases", "2000", "--gate",
                       "all", "--gate-double-hits", "--out", "o2"});
  EXPECT_EQ(ok.code, 0) << ok.err;
  const auto bad = run({"campaign", "--kernels", "watertight", "--cases", "10", "--gate-double-hits", "--out", "o3"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--gate-double-hits"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace wtcheck
