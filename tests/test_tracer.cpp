// Users' ray casters through the tracer ABI (include/wtcheck/tracer.h): the example
// tracers against the built-ins on the same rays, culling judged as culling, invalid
// answers counted and never trusted, and every malformed tracer refused with exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace wtcheck::testing {
namespace {

using nlohmann::json;

class Tracer : public CliFixture {
 protected:
  json report(const std::string& folder) { return json::parse(read_file(dir() / folder / "report.json")); }
  static const json& row(const json& r, const std::string& kernel, const std::string& effect) {
    for (const json& x : r.at("results"))
      if (x.at("kernel") == kernel && x.at("effect") == effect) return x;
    throw std::runtime_error("no row for " + kernel + " " + effect);
  }
  // A scene file: `mesh` with the three effects.
  std::string scene(const std::string& name, const std::string& geometry, int rays) {
    const std::string text = R"({"format": "wtcheck-scene/1", "geometry": )" + geometry +
                             R"(, "kernels": "all", "traversals": ["standard"], "effects": [
      {"effect": "interior_visibility", "rays": )" + std::to_string(rays) + R"(, "origin": "center"},
      {"effect": "exact_closest_hit", "rays": )" + std::to_string(rays) + R"(, "origin": "center"},
      {"effect": "grazing_visibility", "rays": )" + std::to_string(rays) + R"(}]})";
    std::ofstream(dir() / name) << text;
    return name;
  }
  static std::string test_tracer(int kind) {
    return std::string(WTCHECK_TEST_TRACER_DIR) + "/test_tracer_" + std::to_string(kind) + ".so";
  }
};

// The Embree example through the ABI gives exactly the built-in embree_robust's counts on
// the same rays, and the shifted sphere makes those counts worth comparing (embree_robust
// has false hits on grazing rays there; both must have the same).
TEST_F(Tracer, EmbreeExampleGivesExactlyTheBuiltInEmbreeRobustCounts) {
  const std::string file =
      scene("s.json", R"({"mesh": "uv_sphere", "triangles": 40000, "shift": [1000, 0, 0]})", 200000);
  const RunResult r = run({"scene", file, "--tracer", WTCHECK_EMBREE_TRACER, "--kernels",
                           "embree_robust,tracer:embree_robust_example", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const json rep = report("o");
  for (const char* effect : {"interior_visibility", "exact_closest_hit", "grazing_visibility"}) {
    const json& a = row(rep, "embree_robust", effect);
    const json& b = row(rep, "tracer:embree_robust_example", effect);
    EXPECT_EQ(b.at("traversal"), "native");
    for (const char* k : {"rays", "leaks", "wrong_closest", "t_error_max_ulps", "must_hit", "must_miss", "false_hits",
                          "invalid_hits"})
      EXPECT_EQ(a.at(k), b.at(k)) << effect << " " << k;
    EXPECT_EQ(b.at("invalid_hits"), 0);
    EXPECT_NE(b.at("library").get<std::string>().find("Embree 3."), std::string::npos) << b.at("library");
  }
  // What makes the equality worth having: the same path counts a failure (with seed 1,
  // one grazing ray in 200,000 gets a false hit from Embree's robust mode).
  EXPECT_GT(row(rep, "tracer:embree_robust_example", "grazing_visibility").at("false_hits").get<int>(), 0);
}

// A brute-force loop over a small closed mesh with the example watertight kernel: no leak,
// no wrong closest hit.
TEST_F(Tracer, BruteForceWatertightTracerDoesNotLeak) {
  const std::string file = scene("s.json", R"({"mesh": "icosphere", "triangles": 320, "shift": [3, -2, 1]})", 20000);
  const RunResult r = run({"scene", file, "--tracer", WTCHECK_BRUTEFORCE_TRACER, "--kernels",
                           "tracer:bruteforce_watertight", "--gate", "tracer:bruteforce_watertight+native", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const json rep = report("o");
  EXPECT_EQ(row(rep, "tracer:bruteforce_watertight", "interior_visibility").at("leaks"), 0);
  EXPECT_EQ(row(rep, "tracer:bruteforce_watertight", "exact_closest_hit").at("leaks"), 0);
  EXPECT_EQ(row(rep, "tracer:bruteforce_watertight", "exact_closest_hit").at("wrong_closest"), 0);
  EXPECT_EQ(row(rep, "tracer:bruteforce_watertight", "grazing_visibility").at("leaks"), 0);
}

// Culling is judged as culling: from inside a closed outward-facing mesh no front face is
// visible, so neither watertight_cull nor a culling tracer that never hits leaks; the same
// never-hitting tracer without the culling flag leaks every ray (the positive control).
TEST_F(Tracer, CullingTracersOweOnlyFrontFaceHits) {
  RunResult r = run({"scene", "--mesh", "sphere:2000", "--rays", "5000", "--tracer", test_tracer(1), "--kernels",
                     "watertight_cull,watertight,tracer:test_tracer_1", "--traversals", "standard", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = report("o");
  EXPECT_EQ(row(rep, "watertight_cull", "interior_visibility").at("leaks"), 0);
  EXPECT_EQ(row(rep, "tracer:test_tracer_1", "interior_visibility").at("leaks"), 0);
  // The control: a kernel that culls must still hit front faces. A grazing effect aims at
  // the outside of the sphere too, where front faces are visible: the never-hitting
  // culling tracer leaks there.
  const std::string file = scene("g.json", R"({"mesh": "uv_sphere", "triangles": 2000})", 4000);
  r = run({"scene", file, "--tracer", test_tracer(1), "--kernels", "watertight_cull,tracer:test_tracer_1", "--out", "g"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json g = report("g");
  EXPECT_EQ(row(g, "watertight_cull", "grazing_visibility").at("leaks"), 0);
  EXPECT_GT(row(g, "tracer:test_tracer_1", "grazing_visibility").at("leaks").get<int>(), 0);
  EXPECT_EQ(row(g, "tracer:test_tracer_1", "grazing_visibility").at("leaks"),
            row(g, "tracer:test_tracer_1", "grazing_visibility").at("must_hit"));
}

// Invalid answers (an index out of range, a NaN t, t outside (tnear, tfar)) are counted,
// judged as misses, and crash nothing.
TEST_F(Tracer, InvalidHitsAreCountedNotTrusted) {
  const std::string file = scene("s.json", R"({"mesh": "uv_sphere", "triangles": 500})", 2000);
  const RunResult r = run({"scene", file, "--tracer", test_tracer(2), "--kernels", "tracer:test_tracer_2", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const json rep = report("o");
  for (const char* effect : {"interior_visibility", "exact_closest_hit", "grazing_visibility"}) {
    const json& x = row(rep, "tracer:test_tracer_2", effect);
    EXPECT_EQ(x.at("invalid_hits"), x.at("rays")) << effect;
  }
  EXPECT_EQ(row(rep, "tracer:test_tracer_2", "interior_visibility").at("leaks"), 2000);
}

struct BadTracer {
  int kind;
  const char* field;
  const char* message;
};

TEST_F(Tracer, MalformedTracersExitTwoNamingTheFileAndTheField) {
  const BadTracer bad[] = {{3, "'build'", "refuses every mesh"},
                           {4, "'abi_version'", "is 2"},
                           {5, "'closest'", "NULL"},
                           {6, "'name'", "letters"},
                           {7, "'wtcheck_tracer_v1'", "null tracer"},
                           {8, "'flags'", "does not define"}};
  for (const BadTracer& b : bad) {
    const RunResult r = run({"scene", "--mesh", "sphere:200", "--rays", "10", "--tracer", test_tracer(b.kind), "--kernels",
                             "tracer:test_tracer_" + std::to_string(b.kind), "--out", "o"});
    EXPECT_EQ(r.code, 2) << b.kind << r.err;
    EXPECT_NE(r.err.find("test_tracer_" + std::to_string(b.kind) + ".so"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "o" / "report.json")) << b.kind;
  }
  // Not a shared object; no such file; a tracer name that was not loaded.
  std::ofstream(dir() / "junk.so") << "not an ELF file";
  RunResult r = run({"scene", "--mesh", "sphere:200", "--tracer", "junk.so", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("junk.so"), std::string::npos) << r.err;
  r = run({"scene", "--mesh", "sphere:200", "--tracer", "nowhere.so", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no such tracer file"), std::string::npos) << r.err;
  r = run({"scene", "--mesh", "sphere:200", "--kernels", "tracer:nosuch", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a loaded tracer"), std::string::npos) << r.err;
  // The same tracer twice is a taken name.
  r = run({"scene", "--mesh", "sphere:200", "--tracer", test_tracer(1), "--tracer", test_tracer(1), "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("already registered"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace wtcheck::testing
