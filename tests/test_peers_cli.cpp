// `wtcheck peers`: every available ray caster on the same rays of the same four scenes and
// three effects, peers.json in its format, and a saved failing ray behind every nonzero count.
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "adapters/adapters.h"
#include "cli_fixture.h"
#include "scene/effects.h"
#include "scene/tracer.h"

namespace wtcheck::testing {
namespace {

using nlohmann::json;

class PeersCli : public CliFixture {};

TEST_F(PeersCli, EveryTracerOnEverySceneAndEffectWithSavedRaysBehindFailures) {
  const RunResult r = run({"peers", "--rays", "4000", "--tracer", WTCHECK_EMBREE_TRACER, "--out", "p"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(read_file(dir() / "p" / "peers.json"));
  EXPECT_EQ(j.at("format"), "wtcheck-peers/1");
  EXPECT_EQ(j.at("scenes").size(), 4u);
  // watertight+conservative, watertight_single+conservative, moller_trumbore+standard, the
  // scene kernels, the adapters and the loaded tracer, on 4 scenes and 4 effects.
  // secondary_visibility has a row per tracer, direction and policy (no tracer here culls).
  const std::size_t tracers = 3 + std::size(kSceneKernels) + adapters().size() + 1;
  const std::size_t secondary = std::size(kDefaultDirections) * std::size(kDefaultPolicies);
  EXPECT_EQ(j.at("results").size(), 4 * ((std::size(kEffects) - 1) + secondary) * tracers);
  std::size_t nonzero = 0, replayed = 0;
  for (const json& row : j.at("results")) {
    for (const char* k : {"kernel", "traversal", "scene", "effect", "rays", "leaks", "false_hits", "wrong_closest",
                          "invalid_hits", "rays_per_second", "library", "version"})
      EXPECT_TRUE(row.contains(k)) << k << " in " << row.dump();
    auto count = [&](const char* k) { return row.at(k).is_null() ? 0 : row.at(k).get<std::uint64_t>(); };
    const std::uint64_t bad = count("leaks") + count("false_hits") + count("wrong_closest") + count("invalid_hits") +
                              count("parity_errors") + count("self_hits") + count("skipped_hits") +
                              count("missed_hits") + count("origins_inside");
    if (bad == 0) continue;
    ++nonzero;
    ASSERT_FALSE(row.at("saved").empty()) << row.dump();
    for (const json& s : row.at("saved")) EXPECT_TRUE(fs::exists(dir() / "p" / s.at("file").get<std::string>())) << s;
    // The first saved ray replays on the rebuilt scene through the same tracer and fails
    // the way the row counted it.
    const fs::path first = dir() / "p" / row.at("saved")[0].at("file").get<std::string>();
    const RunResult rep = run({"replay", first.string(), "--kernels", "watertight", "--json", "--tracer", WTCHECK_EMBREE_TRACER});
    ASSERT_EQ(rep.code, 0) << rep.err;
    const json w = json::parse(rep.out).at("whole_scene");
    EXPECT_TRUE(w.at("rebuilt").get<bool>()) << w.dump();
    EXPECT_TRUE(w.at("fails_as_recorded").get<bool>()) << first << " " << w.dump();
    ++replayed;
  }
  // Bullet far from the origin and Embree's default flags leak here (the finding of
  // docs/peers.md): the saved-ray path is exercised.
  EXPECT_GT(nonzero, 0u);
  EXPECT_EQ(replayed, nonzero);
  const std::string md = read_file(dir() / "p" / "peers.md");
  EXPECT_NE(md.find("tracer:embree_robust_example+native"), std::string::npos);
  EXPECT_NE(md.find("Needles40k"), std::string::npos);
}

// `wtcheck report` renders a peer table into report.html, and refuses a bad one by file and
// field, writing nothing.
TEST_F(PeersCli, ReportRendersThePeerTableAndRefusesABadOne) {
  ASSERT_EQ(run({"peers", "--rays", "500", "--out", "p"}).code, 0);
  RunResult r = run({"report", (dir() / "p").string(), "--out", "r"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(read_file(dir() / "r" / "report.html").find("4. Peer ray casters"), std::string::npos);
  const json good = json::parse(read_file(dir() / "p" / "peers.json"));
  const auto refused = [&](const std::function<void(json&)>& edit, const std::string& field) {
    json j = good;
    edit(j);
    fs::create_directories(dir() / "bad");
    std::ofstream(dir() / "bad" / "peers.json") << j.dump();
    const RunResult b = run({"report", (dir() / "bad").string(), "--out", "rb"});
    EXPECT_EQ(b.code, 2) << field;
    EXPECT_NE(b.err.find("peers.json: field '" + field + "'"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(dir() / "rb")) << field;
  };
  refused([](json& j) { j["format"] = "wtcheck-peers/2"; }, "format");
  refused([](json& j) { j["results"][0]["leaks"] = -1; }, "results[0].leaks");
  refused([](json& j) { j["results"][2].erase("library"); }, "results[2].library");
  refused([](json& j) { j["interrupted"] = 5; }, "interrupted");
}

// A saved scene case rebuilds its scene only as recorded: a changed mesh fingerprint is
// bad input, and a recorded finding the tracer does not show is reported as not reproduced.
TEST_F(PeersCli, WholeSceneReplayChecksTheMeshAndTheFinding) {
  // Our Pluecker kernel leaks once here (seed 1): a finding of our own code, not a library's.
  ASSERT_EQ(run({"scene", "--mesh", "sphere:2000", "--shift", "1000,0,0", "--kernels", "plucker", "--traversals",
                 "standard", "--rays", "20000", "--out", "s"}).code, 0);
  fs::path leak;
  for (const auto& e : fs::recursive_directory_iterator(dir() / "s" / "cases"))
    if (e.path().filename().string().find("-leak-") != std::string::npos) leak = e.path();
  ASSERT_FALSE(leak.empty()) << "plucker+standard saved no leak";
  json c = json::parse(read_file(leak));
  const RunResult ok = run({"replay", leak.string(), "--json"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(json::parse(ok.out).at("whole_scene").at("fails_as_recorded").get<bool>());
  // The same ray recorded as a false hit: the judge says leak, so it does not reproduce.
  c["scene"]["finding"] = "false_hit";
  std::ofstream(dir() / "relabelled.json") << c.dump(2);
  const RunResult other = run({"replay", (dir() / "relabelled.json").string(), "--json"});
  ASSERT_EQ(other.code, 0) << other.err;
  const json w = json::parse(other.out).at("whole_scene");
  EXPECT_FALSE(w.at("fails_as_recorded").get<bool>());
  EXPECT_EQ(w.at("finding"), "leak");
  // A mesh that differs from the one the case was cut from.
  c["scene"]["geometry"]["triangles"] = 2100;
  std::ofstream(dir() / "moved.json") << c.dump(2);
  const RunResult moved = run({"replay", (dir() / "moved.json").string()});
  EXPECT_EQ(moved.code, 2);
  EXPECT_NE(moved.err.find("scene.mesh_hash"), std::string::npos) << moved.err;
}

}  // namespace
}  // namespace wtcheck::testing
