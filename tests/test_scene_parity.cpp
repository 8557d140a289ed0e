// The hit_parity effect: every hit of a ray from a random point, counted, must have the
// parity of the point's side of a closed mesh. watertight_single keeps it; the same path
// counts a parity error as soon as one crossing is counted twice (a duplicated triangle)
// or lost (a hole), and saves the ray as a case that replays.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "scene/effects.h"
#include "scene/meshes.h"
#include "scene/parity_effect.h"
#include "scene_test_helpers.h"

namespace wtcheck {
namespace {

using scene_test::Tracers;
using scene_test::tracers;

EffectConfig parity_config(const Bvh& bvh, const Tracers& t, std::uint64_t rays) {
  EffectConfig cfg;
  cfg.kind = EffectKind::hit_parity;
  cfg.bvh = &bvh;
  cfg.rays = rays;
  cfg.seed = 7;
  cfg.threads = 2;
  cfg.tracers = t.list;
  cfg.max_saved = 3;
  cfg.scene = "parity";
  return cfg;
}

TEST(HitParity, WatertightSingleKeepsTheParityOfAClosedMesh) {
  const Mesh m = icosphere(20000, 1.0, Vec3d(0.25, -0.5, 0.125));
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight_single", TraversalKind::conservative},
                                  {"watertight_single_cull", TraversalKind::conservative}});
  const EffectResult r = run_effect(parity_config(bvh, t, 30000));
  ASSERT_EQ(r.rows.size(), 2u);
  const SceneRow& two_sided = r.rows[0];
  EXPECT_TRUE(two_sided.judged_parity);
  EXPECT_EQ(two_sided.rays, 30000u);
  EXPECT_GT(two_sided.parity_judged, 29000u);
  EXPECT_EQ(two_sided.parity_errors, 0u);
  EXPECT_EQ(two_sided.missing_hits, 0u);
  EXPECT_EQ(two_sided.invalid_hits, 0u);
  // A culling tracer's front-face hits have no parity to keep: not judged.
  EXPECT_FALSE(r.rows[1].judged_parity);
  EXPECT_EQ(r.rows[1].rays, 0u);
}

// A tracer that lists every hit of another but reports each hit on every 16th triangle
// twice, or not at all: a crossing counted twice or lost.
class MiscountingTracer final : public SceneTracer {
 public:
  MiscountingTracer(const SceneTracer& inner, bool doubles) : inner_(inner), doubles_(doubles) {}
  std::string kernel() const override { return doubles_ ? "doubling" : "dropping"; }
  std::string traversal() const override { return kNativeTraversal; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const override {
    return inner_.trace(ray, ts, ks);
  }
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    std::vector<TraceResult> all;
    inner_.all_hits(ray, all);
    out.clear();
    for (const TraceResult& h : all) {
      const bool marked = h.triangle % 16 == 0;
      if (!marked || doubles_) out.push_back(h);
      if (marked && doubles_) out.push_back(h);
    }
    return true;
  }

 private:
  const SceneTracer& inner_;
  bool doubles_;
};

// Positive controls: the same effect and mesh, through the counting path, with a tracer
// that counts some crossings twice or drops them.
TEST(HitParity, CountsAParityErrorWhenACrossingIsCountedTwiceOrLost) {
  const Mesh m = icosphere(2000, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  const Tracers t = tracers(bvh, {{"watertight_single", TraversalKind::conservative}});
  const MiscountingTracer doubling(*t.list[0], true), dropping(*t.list[0], false);
  EffectConfig cfg = parity_config(bvh, t, 20000);
  cfg.tracers = {t.list[0], &doubling, &dropping};
  const EffectResult r = run_effect(cfg);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[0].parity_errors, 0u);
  for (const std::size_t i : {std::size_t(1), std::size_t(2)}) {
    SCOPED_TRACE(r.rows[i].kernel);
    const SceneRow& row = r.rows[i];
    EXPECT_GT(row.parity_errors, 100u);
    // A ray through two marked triangles miscounts by two: wrong count, right parity.
    EXPECT_GE(i == 1 ? row.extra_hits : row.missing_hits, row.parity_errors);
    EXPECT_EQ(i == 1 ? row.missing_hits : row.extra_hits, 0u);
    ASSERT_EQ(r.saved[i].size(), 3u);
    EXPECT_EQ(r.saved[i][0].scene->finding, "parity_error");
    EXPECT_EQ(r.saved[i][0].scene->effect, "hit_parity");
  }
}

// The judge on hand-made answers: one crossing, reported once, twice or not at all.
TEST(HitParity, JudgeComparesTheCountWithTheExactCrossings) {
  const Mesh m = icosphere(2000, 1.0, Vec3d(0, 0, 0));
  const Bvh bvh = build_bvh(m.triangles());
  const Ray ray{Vec3f(0.1f, 0.05f, -0.02f), Vec3f(0.6f, 0.48f, 0.64f), 0.0f, INFINITY};  // from inside
  RayAnalysis a;
  oracle::Stats st;
  analyze_ray(bvh, ray, st, a);
  std::vector<std::uint32_t> hit;
  for (std::size_t i = 0; i < a.results.size(); ++i)
    if (oracle::is_hit(a.results[i].category)) hit.push_back(a.triangles[i]);
  ASSERT_EQ(hit.size(), 1u);
  const ParityVerdict once = judge_parity(bvh, ray, a, hit, st);
  EXPECT_TRUE(once.judged);
  EXPECT_TRUE(once.inside);
  ASSERT_TRUE(once.crossings.has_value());
  EXPECT_EQ(*once.crossings, 1u);
  EXPECT_FALSE(once.parity_error);
  const std::vector<std::uint32_t> twice = {hit[0], hit[0]};
  const ParityVerdict two = judge_parity(bvh, ray, a, twice, st);
  EXPECT_TRUE(two.parity_error);
  EXPECT_TRUE(two.extra);
  const ParityVerdict none = judge_parity(bvh, ray, a, {}, st);
  EXPECT_TRUE(none.parity_error);
  EXPECT_TRUE(none.missing);
}

class HitParityCli : public testing::CliFixture {};

TEST_F(HitParityCli, SceneFileRunsTheEffectAndASavedRayReplays) {
  const std::string scene = R"({"format": "wtcheck-scene/1", "name": "parity",
    "geometry": {"mesh": "icosphere", "triangles": 2000, "radius": 1, "center": [0, 0, 0]},
    "kernels": ["watertight_single", "moller_trumbore"], "traversals": ["standard"],
    "effects": [{"effect": "hit_parity", "rays": 200000, "save": 2}]})";
  std::ofstream(dir_ / "s.json") << scene;
  const auto r = run({"scene", "s.json", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("parity_errors"), std::string::npos) << r.out;
  const nlohmann::json rep = nlohmann::json::parse(testing::read_file(dir_ / "o" / "report.json"));
  for (const auto& row : rep.at("results")) {
    EXPECT_EQ(row.at("effect"), "hit_parity");
    if (row.at("kernel") == "watertight_single") {
      EXPECT_EQ(row.at("parity_errors"), 0);
    }
    for (const auto& s : row.at("saved")) {
      const auto rr = run({"replay", (dir_ / "o" / s.at("file").get<std::string>()).string()});
      EXPECT_EQ(rr.code, 0) << rr.out << rr.err;
      EXPECT_NE(rr.out.find("parity_error, as recorded"), std::string::npos) << rr.out;
    }
  }
  // An origin means nothing to hit_parity: exit 2 naming the field.
  std::ofstream(dir_ / "bad.json") << R"({"format": "wtcheck-scene/1", "name": "p",
    "geometry": {"mesh": "icosphere", "triangles": 2000, "radius": 1, "center": [0, 0, 0]},
    "kernels": ["watertight_single"], "traversals": ["standard"],
    "effects": [{"effect": "hit_parity", "rays": 10, "origin": "center"}]})";
  const auto bad = run({"scene", "bad.json", "--out", "o2"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("effects[0].origin"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace wtcheck
