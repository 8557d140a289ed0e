// `wtcheck scene`: leaks replayed through saved leaves, scene files with every effect, the
// gate, and input validation (exit 2, the file and field named, nothing written).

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

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_file;
using testing::RunResult;
using scene_test::f;
using scene_test::tracers;
using scene_test::Tracers;
using scene_test::observe;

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


}  // namespace
}  // namespace wtcheck
