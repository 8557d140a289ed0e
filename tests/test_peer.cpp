// Programs in other languages through the process protocol (docs/tracer_protocol.md): the
// example peer in both modes against the same kernel loaded in-process, and every way a
// peer can fail (crash, hang, garbage, early exit, not a peer) reported by name, exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace wtcheck::testing {
namespace {

using nlohmann::json;

class Peer : public CliFixture {
 protected:
  json report(const std::string& folder) { return json::parse(read_file(dir() / folder / "report.json")); }
  static std::string peer(const std::string& args = "") {
    return std::string(WTCHECK_PEER) + (args.empty() ? "" : " " + args);
  }
  void write_scene() {
    std::ofstream(dir() / "s.json") << R"({"format": "wtcheck-scene/1",
      "geometry": {"mesh": "icosphere", "triangles": 320, "shift": [3, -2, 1]},
      "kernels": "all", "traversals": ["standard"], "effects": [
      {"effect": "interior_visibility", "rays": 3000, "origin": "center"},
      {"effect": "exact_closest_hit", "rays": 3000, "origin": "center"},
      {"effect": "grazing_visibility", "rays": 3000}]})";
  }
};

// Scene mode: the peer (the example watertight kernel over every triangle, in another
// process) gives exactly the in-process brute-force tracer's counts on the same rays.
TEST_F(Peer, SceneModeMatchesTheSameTracerInProcess) {
  write_scene();
  const RunResult r = run({"scene", "s.json", "--tracer", WTCHECK_BRUTEFORCE_TRACER, "--tracer-cmd", "pw=" + peer(),
                           "--kernels", "tracer:bruteforce_watertight,tracer:pw", "--out", "o"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const json rep = report("o");
  std::size_t compared = 0;
  for (const json& a : rep.at("results")) {
    if (a.at("kernel") != "tracer:pw") continue;
    EXPECT_NE(a.at("library").get<std::string>().find("examples/peer_watertight"), std::string::npos);
    for (const json& b : rep.at("results")) {
      if (b.at("kernel") != "tracer:bruteforce_watertight" || b.at("effect") != a.at("effect")) continue;
      for (const char* k : {"rays", "leaks", "wrong_closest", "t_error_max_ulps", "must_hit", "must_miss", "false_hits",
                            "invalid_hits"})
        EXPECT_EQ(a.at(k), b.at(k)) << a.at("effect") << " " << k;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3u);
}

// Pairs mode: cmd:pw in a campaign gives the counts of the same kernel as a plugin.
TEST_F(Peer, PairsModeMatchesThePluginKernelInACampaign) {
  const RunResult r = run({"campaign", "--kernel-cmd", "pw=" + peer(), "--plugin", WTCHECK_WT_PLUGIN, "--kernels",
                           "cmd:pw,plugin:my_watertight", "--cases", "600", "--out", "c"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = report("c");
  std::size_t compared = 0, subnormal_misses = 0;
  for (const json& a : rep.at("results")) {
    if (a.at("kernel") != "cmd:pw") continue;
    for (const json& b : rep.at("results")) {
      if (b.at("kernel") != "plugin:my_watertight" || b.at("generator") != a.at("generator")) continue;
      for (const char* k : {"pairs", "false_negatives", "false_positives", "cracks", "double_hits", "boundary_misses",
                            "boundary_hits", "t_error_ulps_max", "metamorphic_violations"})
        EXPECT_EQ(a.at(k), b.at(k)) << a.at("generator") << " " << k;
      ++compared;
    }
    if (a.at("generator") == "subnormal") subnormal_misses = a.at("false_negatives").get<std::size_t>();
  }
  EXPECT_EQ(compared, 13u);
  // The path counts failures: outside the paper's premise the kernel misses hits.
  EXPECT_GT(subnormal_misses, 0u);
}

struct Misbehaviour {
  const char* args;
  const char* message;
};

TEST_F(Peer, FailingPeersAreNamedWithHowFarTheyGotAndExitTwo) {
  const Misbehaviour bad[] = {{"--crash-after 4096", "crashed (signal 6)"},
                              {"--hang-after 4096", "within 1 s (hung?)"},
                              {"--garbage-after 4096", "(garbage?)"},
                              {"--exit-after 4096", "exited"}};
  for (const Misbehaviour& b : bad) {
    const RunResult r = run({"scene", "--mesh", "sphere:200", "--rays", "20000", "--tracer-cmd", "pw=" + peer(b.args),
                             "--kernels", "tracer:pw", "--peer-timeout", "1", "--threads", "1", "--out", "o"});
    EXPECT_EQ(r.code, 2) << b.args << r.err;
    EXPECT_NE(r.err.find("--tracer-cmd pw"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args << ": " << r.err;
    EXPECT_NE(r.err.find("after 4096 answered"), std::string::npos) << b.args << ": " << r.err;
    // What was judged before is kept: one thread, so exactly the first chunk of 4096 rays.
    const json rep = report("o");
    ASSERT_TRUE(rep.at("interrupted").is_string()) << b.args;
    EXPECT_NE(rep.at("interrupted").get<std::string>().find(b.message), std::string::npos) << rep.at("interrupted");
    EXPECT_FALSE(rep.at("gate").at("passed").get<bool>());
    ASSERT_EQ(rep.at("results").size(), 1u);
    EXPECT_EQ(rep.at("results")[0].at("rays"), 4096u) << b.args;
    EXPECT_EQ(rep.at("results")[0].at("leaks"), 0u) << b.args;
    EXPECT_NE(read_file(dir() / "o" / "report.md").find("interrupted"), std::string::npos);
    fs::remove_all(dir() / "o");
  }
  // The peer table keeps its rows too, and says where it stopped.
  {
    const RunResult p = run({"peers", "--rays", "8192", "--tracer-cmd", "pw=" + peer("--crash-after 6000"),
                             "--threads", "1", "--out", "p"});
    EXPECT_EQ(p.code, 2) << p.err;
    const json j = json::parse(read_file(dir() / "p" / "peers.json"));
    ASSERT_TRUE(j.at("interrupted").is_string());
    EXPECT_NE(j.at("interrupted").get<std::string>().find("Sphere40k interior_visibility"), std::string::npos);
    std::uint64_t pw_rays = 0, other_rows = 0;
    for (const json& row : j.at("results")) {
      if (row.at("kernel") == "tracer:pw") pw_rays += row.at("rays").get<std::uint64_t>();
      else ++other_rows;
    }
    EXPECT_EQ(pw_rays, 4096u);  // the first chunk; the peer died in the second
    EXPECT_GT(other_rows, 0u);
    EXPECT_NE(read_file(dir() / "p" / "report.html").find("Interrupted"), std::string::npos);
  }
  // Not a peer at all; a malformed spec; a bad timeout; a crash in pairs mode.
  // Whether such a program exits before or after the hello is written, the message is about
  // the hello frame (printing text, or printing nothing, with or without reading).
  RunResult r;
  for (const char* not_a_peer : {"x=echo hello", "x=true", "x=exec 0<&-; echo hello"}) {
    r = run({"scene", "--mesh", "sphere:200", "--tracer-cmd", not_a_peer, "--kernels", "tracer:x", "--out", "o"});
    EXPECT_EQ(r.code, 2) << not_a_peer;
    EXPECT_NE(r.err.find("hello frame"), std::string::npos) << not_a_peer << ": " << r.err;
  }
  r = run({"scene", "--mesh", "sphere:200", "--tracer-cmd", "no-equals-sign", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("NAME=COMMAND"), std::string::npos) << r.err;
  r = run({"campaign", "--kernel-cmd", "pw=" + peer(), "--peer-timeout", "0", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--peer-timeout"), std::string::npos) << r.err;
  // Two worker threads: the error of the one that meets the crash reaches the command.
  r = run({"campaign", "--kernel-cmd", "pw=" + peer("--crash-after 10"), "--kernels", "cmd:pw", "--cases", "100",
           "--threads", "2", "--out", "o"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--kernel-cmd pw"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("crashed"), std::string::npos) << r.err;
  // A campaign keeps the report of the chunks judged before the failing one (one thread:
  // the needles generator's two pairs per case, so 5,000 pairs end in the third chunk).
  fs::remove_all(dir() / "o");
  r = run({"campaign", "--kernel-cmd", "pw=" + peer("--crash-after 5000"), "--kernels", "cmd:pw,watertight",
           "--generators", "needles", "--cases", "2000", "--threads", "1", "--out", "o"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("marked partial"), std::string::npos) << r.err;
  const json c = report("o");
  EXPECT_TRUE(c.at("partial").get<bool>());
  const std::uint64_t chunks = c.at("progress").at("chunks_end").get<std::uint64_t>();
  EXPECT_GT(chunks, 0u);
  EXPECT_LT(chunks, c.at("progress").at("chunks_total").get<std::uint64_t>());
  EXPECT_EQ(c.at("generators")[0].at("cases").get<std::uint64_t>(), chunks * 128);
}

}  // namespace
}  // namespace wtcheck::testing
