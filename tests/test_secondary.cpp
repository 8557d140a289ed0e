// The secondary_visibility effect: the same rows and saved cases whatever the thread count,
// positive controls for each finding (tracers built to fail one way), the geometric facts
// each policy must show, the replay of a saved case, and bad input in scene files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "io/case_io.h"
#include "io/input_error.h"
#include "scene/effects.h"
#include "scene/meshes.h"
#include "scene/scene_file.h"
#include "report_docs.h"
#include "reports/report_html.h"
#include "reports/report_inputs.h"
#include "scene_test_helpers.h"

namespace wtcheck {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using scene_test::observe;
using scene_test::tracers;

IndexedMesh slab() {
  GeometrySpec g;
  g.mesh = "file";
  g.path = std::string(WTCHECK_SOURCE_DIR) + "/scenes/meshes/thin_slab.obj";
  std::string described;
  return load_geometry(g, "thin_slab", described);
}

std::vector<SpawnPolicy> policies(std::initializer_list<const char*> names) {
  std::vector<SpawnPolicy> out;
  for (const char* n : names) out.push_back(parse_spawn_policy(n, "test", "policies"));
  return out;
}

EffectConfig config(const Bvh& bvh, const std::vector<const SceneTracer*>& list, std::uint64_t rays) {
  EffectConfig cfg;
  cfg.kind = EffectKind::secondary_visibility;
  cfg.bvh = &bvh;
  cfg.rays = rays;
  cfg.seed = 5;
  cfg.tracers = list;
  cfg.max_saved = 4;
  cfg.scene = "test";
  cfg.policies = policies({"none", "tmin:1e-2", "normal_bound"});
  cfg.directions = {parse_secondary_direction("reflect", "test", "d"), parse_secondary_direction("hemisphere", "test", "d")};
  return cfg;
}

const SceneRow& row(const EffectResult& r, const std::string& kernel, const std::string& dir, const std::string& policy) {
  for (const SceneRow& x : r.rows)
    if (x.kernel == kernel && x.direction == dir && x.policy == policy) return x;
  ADD_FAILURE() << "no row " << kernel << " " << dir << " " << policy;
  return r.rows.front();
}

TEST(Secondary, SameRowsAndSavedCasesWhateverTheThreadCount) {
  const std::vector<Triangle> soup = uv_sphere(2000, 1.0, Vec3d(20000, -5000, 3000)).triangles();
  const Bvh bvh = build_bvh(soup);
  auto t = tracers(bvh, {{"watertight", TraversalKind::conservative}, {"moller_trumbore", TraversalKind::standard}});
  const auto embree = make_scene_kernel("embree", soup);  // a tracer whose code is not ours: no bound
  t.list.push_back(embree.get());
  EffectConfig cfg = config(bvh, t.list, 700);  // more than two chunks of 256
  cfg.threads = 1;
  const EffectResult one = run_effect(cfg);
  cfg.threads = 3;
  const EffectResult three = run_effect(cfg);
  ASSERT_EQ(one.rows.size(), 3u * 2 * 3);
  ASSERT_EQ(three.rows.size(), one.rows.size());
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    const SceneRow &a = one.rows[i], &b = three.rows[i];
    const std::string what = a.kernel + " " + a.direction + " " + a.policy;
    EXPECT_TRUE(a.judged_secondary);
    EXPECT_EQ(a.policy, b.policy);
    EXPECT_EQ(a.secondary_rays, b.secondary_rays) << what;
    EXPECT_GT(a.secondary_rays, 0u) << what;
    EXPECT_EQ(a.rays + a.unspawned, a.secondary_rays) << what;
    EXPECT_EQ(a.self_hits, b.self_hits) << what;
    EXPECT_EQ(a.skipped_hits, b.skipped_hits) << what;
    EXPECT_EQ(a.missed_hits, b.missed_hits) << what;
    EXPECT_EQ(a.false_hits, b.false_hits) << what;
    EXPECT_EQ(a.origins_inside, b.origins_inside) << what;
    EXPECT_EQ(a.unspawned, b.unspawned) << what;
    ASSERT_EQ(one.saved[i].size(), three.saved[i].size()) << what;
    for (std::size_t k = 0; k < one.saved[i].size(); ++k)
      EXPECT_EQ(case_to_json(one.saved[i][k]), case_to_json(three.saved[i][k])) << what;
    observe(what + ": " + std::to_string(a.secondary_rays) + " rays, self " + std::to_string(a.self_hits) + ", skipped " +
            std::to_string(a.skipped_hits) + ", inside " + std::to_string(a.origins_inside));
  }
  // Far from the origin the computed point lies on either side of the plane: `none` starts
  // on the wrong side about half the time, and hits its own surface from there.
  for (const char* k : {"watertight", "moller_trumbore"}) {
    const SceneRow& none = row(one, k, "reflect", "none");
    EXPECT_GT(none.self_hits, none.secondary_rays / 4) << k;
    EXPECT_GT(none.origins_inside, none.secondary_rays / 4) << k;
  }
  // The kernels' boxes hold p*: moved out by them, no origin is on the wrong side.
  for (const char* k : {"watertight", "moller_trumbore"}) {
    const SceneRow& nb = row(one, k, "hemisphere", "normal_bound");
    EXPECT_EQ(nb.origins_inside, 0u) << k;
    EXPECT_EQ(nb.unspawned, 0u) << k;
  }
  // Embree claims no bound: normal_bound spawns nothing.
  const SceneRow& pl = row(one, "embree", "reflect", "normal_bound");
  EXPECT_EQ(pl.unspawned, pl.secondary_rays);
  EXPECT_EQ(pl.rays, 0u);
}

TEST(Secondary, AFixedTminLargerThanTheSlabSkipsItsOtherFace) {
  const IndexedMesh m = slab();
  const std::vector<Triangle> soup = m.triangles();
  const Bvh bvh = build_bvh(soup);
  const auto t = tracers(bvh, {{"watertight_single", TraversalKind::conservative}});
  const EffectResult r = run_effect(config(bvh, t.list, 3000));
  // The slab is 2^-9 thick: from a hit on the inside of one face, the reflected ray meets
  // the other face within 1e-2 whenever it leaves at more than about 11 degrees.
  const SceneRow& far = row(r, "watertight_single", "reflect", "tmin:1e-2");
  EXPECT_GT(far.skipped_hits, far.secondary_rays / 4);
  EXPECT_EQ(far.self_hits, 0u);
  EXPECT_EQ(row(r, "watertight_single", "reflect", "none").skipped_hits, 0u);
  EXPECT_GT(row(r, "watertight_single", "reflect", "none").self_hits, 0u);
}

// A tracer that answers the ray after a primary with a hit on the primary's triangle:
// every secondary ray from it is a self hit.
class StickyTracer final : public SceneTracer {
 public:
  explicit StickyTracer(const SceneTracer& inner) : inner_(inner) {}
  std::string kernel() const override { return "sticky"; }
  std::string traversal() const override { return "native"; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const override {
    if (last_) {
      const TraceResult self{ray.tnear + 1e-2f, last_->triangle};
      last_.reset();
      return self;
    }
    last_ = inner_.trace(ray, ts, ks);
    return last_;
  }
  bool counts_tests() const override { return false; }

 private:
  const SceneTracer& inner_;
  mutable std::optional<TraceResult> last_;
};

// A tracer that finds the primary hit and then nothing.
class BlindTracer final : public SceneTracer {
 public:
  explicit BlindTracer(const SceneTracer& inner) : inner_(inner) {}
  std::string kernel() const override { return "blind"; }
  std::string traversal() const override { return "native"; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const override {
    if (primary_) {
      primary_ = false;
      return inner_.trace(ray, ts, ks);
    }
    return std::nullopt;
  }
  bool counts_tests() const override { return false; }

 private:
  const SceneTracer& inner_;
  mutable bool primary_ = true;
};

TEST(Secondary, EachFindingIsCountedWhenATracerFailsThatWay) {
  const std::vector<Triangle> soup = icosphere(1280, 1.0, Vec3d(0, 0, 0)).triangles();
  const Bvh bvh = build_bvh(soup);
  const std::vector<std::uint32_t> bvh_index = leaf_order_index(bvh);
  const auto t = tracers(bvh, {{"watertight", TraversalKind::conservative}});
  const SecondaryDirection reflect = parse_secondary_direction("reflect", "test", "d");
  const SpawnPolicy tmin = parse_spawn_policy("tmin:1e-3", "test", "p");
  std::uint64_t judged = 0, self = 0, missed = 0, correct = 0, inside_rays = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const Ray primary = secondary_primary_ray(bvh, 9, i);
    KernelStats ks;
    TraversalStats ts;
    const auto hit = t.list[0]->trace(primary, ts, ks);
    const SecondaryLine line = secondary_line(bvh, bvh_index, *t.list[0], primary, hit, reflect, 9, i);
    if (!line.judged) continue;
    ++judged;
    // The correct tracer, at a tmin that the unit sphere's facets cannot hide anything behind.
    correct += judge_spawn(bvh, bvh_index, *t.list[0], line, tmin).finding == SecondaryFinding::none;
    // A self hit on the primary triangle, reported at a tiny t.
    StickyTracer sticky(*t.list[0]);
    sticky.trace(primary, ts, ks);
    self += judge_spawn(bvh, bvh_index, sticky, line, tmin).finding == SecondaryFinding::self_hit;
    // Nothing reported: from inside the sphere the line always meets it again.
    BlindTracer blind(*t.list[0]);
    blind.trace(primary, ts, ks);
    const bool from_inside = line.truth.any_first;
    inside_rays += from_inside;
    missed += judge_spawn(bvh, bvh_index, blind, line, tmin).finding == SecondaryFinding::missed_hit;
  }
  observe("judged " + std::to_string(judged) + ", correct " + std::to_string(correct) + ", self " + std::to_string(self) +
          ", inside " + std::to_string(inside_rays) + ", missed " + std::to_string(missed));
  EXPECT_GT(judged, 100u);
  EXPECT_EQ(correct, judged);
  EXPECT_EQ(self, judged);
  EXPECT_GT(inside_rays, 10u);
  EXPECT_EQ(missed, inside_rays);
}

class SecondaryCli : public testing::CliFixture {};

TEST_F(SecondaryCli, SavedCasesReplayPrimaryAndSecondaryAsRecorded) {
  const std::string scene = std::string(WTCHECK_SOURCE_DIR) + "/scenes/secondary_thin_slab.json";
  const testing::RunResult r = run({"scene", scene, "--rays", "600", "--out", "s"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(testing::read_file(dir() / "s" / "report.json"));
  std::size_t replayed = 0;
  for (const json& row : j.at("results")) {
    EXPECT_FALSE(row.at("policy").is_null());
    for (const char* k : {"policy", "direction", "self_hits", "skipped_hits", "origins_inside", "rays_per_second"})
      EXPECT_TRUE(row.contains(k)) << k;
    if (row.at("saved").empty() || replayed >= 6) continue;
    const json& s = row.at("saved")[0];
    const testing::RunResult rep = run({"replay", (dir() / "s" / s.at("file").get<std::string>()).string(), "--json"});
    ASSERT_EQ(rep.code, 0) << rep.err;
    const json w = json::parse(rep.out).at("whole_scene");
    EXPECT_TRUE(w.at("rebuilt").get<bool>()) << w.dump();
    EXPECT_TRUE(w.at("fails_as_recorded").get<bool>()) << s << " " << w.dump();
    EXPECT_EQ(w.at("finding"), s.at("finding"));
    ++replayed;
  }
  EXPECT_GT(replayed, 2u);
  // report.html: one point per policy of the scene file (seven), and the rows behind them.
  const std::string html = testing::read_file(dir() / "s" / "report.html");
  EXPECT_NE(html.find("id=\"secondary-chart\" class=\"chart\" data-marks=\"7\""), std::string::npos);
  EXPECT_NE(html.find("tmin_scaled:1e-6"), std::string::npos);
}

TEST(SecondaryReport, RowsWithoutThePolicyKeyAreNotSecondaryAndAMistypedOneIsRefused) {
  json doc = testing::scene_doc("old", {{"watertight", "standard", "interior_visibility", 100, 0}}, {});
  // Written before the secondary and parity effects existed: none of their keys.
  for (const char* k : {"policy", "direction", "secondary_rays", "self_hits", "skipped_hits", "missed_hits",
                        "origins_inside", "unspawned", "parity_judged", "parity_errors", "extra_hits", "missing_hits"})
    doc["results"][0].erase(k);
  ReportInputs in;
  add_report_json(in, doc, "old.json");
  EXPECT_NE(report_html(in).find("Not among the inputs: a scene report or peers.json with secondary_visibility rows"),
            std::string::npos);
  doc["results"][0]["policy"] = "none";  // a secondary row must then carry its counts
  try {
    ReportInputs bad;
    add_report_json(bad, doc, "new.json");
    ADD_FAILURE() << "a secondary row without its counts was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results[0].direction"), std::string::npos) << e.what();
  }
}

TEST_F(SecondaryCli, BadPoliciesAndDirectionsExitTwoNamingTheField) {
  struct Bad {
    const char* effect;
    const char* field;
  };
  const Bad bad[] = {
      {R"({"effect": "secondary_visibility", "policies": ["nearest"]})", "effects[0].policies[0]"},
      {R"({"effect": "secondary_visibility", "policies": ["none", "tmin:-1e-3"]})", "effects[0].policies[1]"},
      {R"({"effect": "secondary_visibility", "policies": ["tmin_scaled:inf"]})", "effects[0].policies[0]"},
      {R"({"effect": "secondary_visibility", "policies": ["ulps:1.5"]})", "effects[0].policies[0]"},
      {R"({"effect": "secondary_visibility", "directions": ["towards:1,2"]})", "effects[0].directions[0]"},
      {R"({"effect": "secondary_visibility", "directions": ["reflect", "sideways"]})", "effects[0].directions[1]"},
      {R"({"effect": "secondary_visibility", "policies": []})", "effects[0].policies"},
      {R"({"effect": "hit_parity", "policies": ["none"]})", "effects[0].policies"},
  };
  for (const Bad& b : bad) {
    const std::string text = std::string(R"({"format": "wtcheck-scene/1", "geometry": {"mesh": "uv_sphere", "triangles": 100},
      "kernels": ["watertight"], "traversals": ["standard"], "effects": [)") + b.effect + "]}";
    const fs::path file = dir() / "bad.json";
    std::ofstream(file) << text;
    const testing::RunResult r = run({"scene", file.string(), "--out", "o"});
    EXPECT_EQ(r.code, 2) << b.effect << "\n" << r.err;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << b.effect << "\n" << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "o" / "report.json")) << "nothing half-written";
  }
}

}  // namespace
}  // namespace wtcheck
