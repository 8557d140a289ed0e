// `wtcheck peers`: every available ray caster on the same rays of the same four scenes and
// three effects, peers.json in its format, and a saved failing ray behind every nonzero count.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "adapters/adapters.h"
#include "cli_fixture.h"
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
  // watertight+conservative, the scene kernels, the adapters and the loaded tracer.
  const std::size_t tracers = 1 + std::size(kSceneKernels) + adapters().size() + 1;
  EXPECT_EQ(j.at("results").size(), 4 * 3 * tracers);
  std::size_t nonzero = 0;
  for (const json& row : j.at("results")) {
    for (const char* k : {"kernel", "traversal", "scene", "effect", "rays", "leaks", "false_hits", "wrong_closest",
                          "invalid_hits", "rays_per_second", "library", "version"})
      EXPECT_TRUE(row.contains(k)) << k << " in " << row.dump();
    auto count = [&](const char* k) { return row.at(k).is_null() ? 0 : row.at(k).get<std::uint64_t>(); };
    const std::uint64_t bad = count("leaks") + count("false_hits") + count("wrong_closest") + count("invalid_hits");
    if (bad == 0) continue;
    ++nonzero;
    ASSERT_FALSE(row.at("saved").empty()) << row.dump();
    for (const json& s : row.at("saved")) EXPECT_TRUE(fs::exists(dir() / "p" / s.at("file").get<std::string>())) << s;
  }
  // Bullet far from the origin and Embree's default flags leak here (the finding of
  // docs/peers.md): the saved-ray path is exercised.
  EXPECT_GT(nonzero, 0u);
  const std::string md = read_file(dir() / "p" / "peers.md");
  EXPECT_NE(md.find("tracer:embree_robust_example+native"), std::string::npos);
  EXPECT_NE(md.find("Needles40k"), std::string::npos);
}

}  // namespace
}  // namespace wtcheck::testing
