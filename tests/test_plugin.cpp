// Users' kernels through include/wtcheck/plugin.h: loading, errors, and faithfulness (a
// plugin that reimplements moller_trumbore gets the built-in kernel's counts exactly).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "kernels/registry.h"

namespace wtcheck::testing {
namespace {

using nlohmann::json;

std::string bad_plugin(int kind) { return std::string(WTCHECK_BAD_PLUGIN_DIR) + "/bad_plugin_" + std::to_string(kind) + ".so"; }

class Plugin : public CliFixture {
 protected:
  json report(const std::string& folder) { return json::parse(read_file(dir() / folder / "report.json")); }
  const json* row(const json& r, const std::string& kernel, const std::string& gen) {
    for (const json& x : r["results"])
      if (x["kernel"] == kernel && x["generator"] == gen) return &x;
    return nullptr;
  }
};

TEST_F(Plugin, MollerTrumborePluginMatchesTheBuiltInKernelOnEveryGenerator) {
  const RunResult r = run({"campaign", "--plugin", WTCHECK_MT_PLUGIN, "--kernels", "moller_trumbore,plugin:moller_trumbore",
                           "--cases", "1500", "--threads", "2", "--out", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = report("out");
  int generators = 0;
  std::uint64_t failures = 0;
  for (const json& g : rep["generators"]) {
    const std::string gen = g["generator"];
    const json* builtin = row(rep, "moller_trumbore", gen);
    const json* plugin = row(rep, "plugin:moller_trumbore", gen);
    ASSERT_TRUE(builtin && plugin) << gen;
    for (const char* key : {"cases", "pairs", "false_negatives", "false_positives", "cracks", "double_hits",
                            "boundary_misses", "boundary_hits", "nonfinite_results", "t_error_ulps_max",
                            "metamorphic_violations"})
      EXPECT_EQ((*builtin)[key], (*plugin)[key]) << gen << " " << key;
    failures += (*builtin)["false_negatives"].get<std::uint64_t>() + (*builtin)["cracks"].get<std::uint64_t>();
    ++generators;
  }
  EXPECT_GE(generators, 10);
  // Identical because both miss the same pairs, not because neither misses any.
  EXPECT_GT(failures, 0u);
  bool listed = false;
  for (const json& k : rep["kernels"])
    if (k["name"] == "plugin:moller_trumbore") listed = k["source"] == WTCHECK_MT_PLUGIN;
  EXPECT_TRUE(listed);
}

TEST_F(Plugin, GateOnAPluginKernel) {
  RunResult r = run({"campaign", "--plugin", WTCHECK_MT_PLUGIN, "--kernels", "plugin:moller_trumbore", "--generators",
                     "grazing", "--cases", "2000", "--gate", "plugin:moller_trumbore", "--out", "mt"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("plugin:moller_trumbore"), std::string::npos);
  r = run({"campaign", "--plugin", WTCHECK_WT_PLUGIN, "--kernels", "plugin:my_watertight", "--generators",
           "shared_edges,fans,edge_aimed,closed_small", "--cases", "1000", "--gate", "plugin:my_watertight", "--out", "wt"});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(Plugin, TwoPluginsAtOnceAndListedByKernels) {
  const RunResult r = run({"kernels", "--plugin", WTCHECK_MT_PLUGIN, "--plugin", WTCHECK_WT_PLUGIN});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("plugin:moller_trumbore"), std::string::npos);
  EXPECT_NE(r.out.find("plugin:my_watertight"), std::string::npos);
}

TEST_F(Plugin, SavedPluginFailureReplaysWithThePlugin) {
  RunResult r = run({"campaign", "--plugin", WTCHECK_MT_PLUGIN, "--kernels", "plugin:moller_trumbore", "--generators",
                     "grazing", "--cases", "2000", "--out", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = report("out");
  ASSERT_FALSE(rep["failures"].empty());
  const std::string file = (dir() / "out" / rep["failures"][0]["file"].get<std::string>()).string();
  r = run({"replay", "--plugin", WTCHECK_MT_PLUGIN, "--kernels", "moller_trumbore,plugin:moller_trumbore", file});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  // The saved case alone reproduces the plugin's miss, and the built-in kernel's.
  EXPECT_NE(r.out.find("plugin:moller_trumbore   miss  false_negative"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nmoller_trumbore          miss  false_negative"), std::string::npos) << r.out;
  // Without the plugin its kernel is not registered.
  r = run({"replay", "--kernels", "plugin:moller_trumbore", file});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plugin:moller_trumbore"), std::string::npos) << r.err;
}

TEST_F(Plugin, SceneRunsAPluginThroughTheBvh) {
  const RunResult r = run({"scene", "--plugin", WTCHECK_WT_PLUGIN, "--mesh", "sphere:40", "--rays", "20000", "--kernels",
                           "plugin:my_watertight,watertight", "--traversals", "conservative", "--gate",
                           "plugin:my_watertight+conservative", "--out", "s"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(read_file(dir() / "s" / "report.json").find("plugin:my_watertight"), std::string::npos);
}

TEST_F(Plugin, VerifyLedgerHasAClaimPerPlugin) {
  const RunResult r = run({"verify", "--plugin", WTCHECK_MT_PLUGIN, "--cases", "300", "--rays", "2000", "--leak-rays",
                           "20000", "--out", "v"});
  // The shipped kernel's claims decide the exit code, a user's kernel does not.
  EXPECT_EQ(r.code, 0) << r.err;
  const json ledger = json::parse(read_file(dir() / "v" / "claims.json"));
  const json* claim = nullptr;
  for (const json& c : ledger["claims"])
    if (c["id"] == "user_kernel_watertight:plugin:moller_trumbore") claim = &c;
  ASSERT_NE(claim, nullptr);
  EXPECT_EQ((*claim)["status"], "refuted");
  EXPECT_TRUE(std::filesystem::exists(dir() / "v" / (*claim)["counterexample"].get<std::string>()));
}

struct BadCase {
  int kind;
  const char* field;  // named in the message
};

TEST_F(Plugin, MalformedPluginsAreRefusedWithExit2AndNothingWritten) {
  for (const BadCase& b : {BadCase{1, "abi_version"}, BadCase{2, "wtcheck_kernel_v1"}, BadCase{3, "wtcheck_kernel_v1"},
                           BadCase{4, "intersect"}}) {
    const RunResult r = run({"campaign", "--plugin", bad_plugin(b.kind), "--cases", "10", "--out", "bad"});
    EXPECT_EQ(r.code, 2) << b.kind;
    EXPECT_NE(r.err.find(bad_plugin(b.kind)), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir() / "bad")) << b.kind;
  }
}

TEST_F(Plugin, DuplicateNamesAndMissingFilesAreRefused) {
  RunResult r = run({"campaign", "--plugin", WTCHECK_MT_PLUGIN, "--plugin", bad_plugin(5), "--out", "dup"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("already registered"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad_plugin(5)), std::string::npos) << r.err;
  r = run({"campaign", "--plugin", WTCHECK_MT_PLUGIN, "--plugin", WTCHECK_MT_PLUGIN, "--out", "twice"});
  EXPECT_EQ(r.code, 2) << "the same file twice is a duplicate name too";
  r = run({"campaign", "--plugin", "no_such.so", "--out", "missing"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such.so"), std::string::npos) << r.err;
  // A file that is not a shared object.
  std::ofstream(dir() / "junk.so") << "not an ELF file\n";
  r = run({"campaign", "--plugin", "junk.so", "--out", "junk"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("junk.so"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "dup") || std::filesystem::exists(dir() / "junk"));
}

TEST_F(Plugin, FlagVariantsFailTheGateWherePinnedPasses) {
  const RunResult pinned = run({"campaign", "--kernels", "watertight", "--generators", "edge_aimed,shared_edges",
                                "--cases", "20000", "--gate", "watertight", "--out", "pinned"});
  EXPECT_EQ(pinned.code, 0) << pinned.err;
  const RunResult fma = run({"campaign", "--kernels", "watertight@fma", "--generators", "edge_aimed,shared_edges",
                             "--cases", "20000", "--gate", "watertight@fma", "--out", "fma"});
  EXPECT_EQ(fma.code, 1) << fma.err;
  const json rep = report("fma");
  std::uint64_t cracks = 0, sign = 0;
  for (const json& x : rep["results"]) {
    cracks += x["cracks"].get<std::uint64_t>();
    sign += x["sign_violations"].get<std::uint64_t>();
  }
  EXPECT_GT(cracks, 0u);
  EXPECT_GT(sign, 0u);
  EXPECT_EQ(rep["kernels"][0]["flags"], "-O3 -march=native -ffp-contract=fast");
}

TEST_F(Plugin, KernelListExpansions) {
  RunResult r = run({"campaign", "--kernels", "all@fastmath", "--generators", "random", "--cases", "50", "--out", "f"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = report("f");
  EXPECT_EQ(rep["kernels"].size(), wtcheck::all_kernels().size());
  for (const json& k : rep["kernels"]) EXPECT_NE(k["name"].get<std::string>().find("@fastmath"), std::string::npos);
  r = run({"campaign", "--kernels", "all@nosuch", "--out", "n"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("all@fma"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace wtcheck::testing
