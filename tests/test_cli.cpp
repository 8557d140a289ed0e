// End-to-end tests of the wtcheck command line: listings, exit codes (0 pass,
// 1 gate failed, 2 usage or input error), the campaign report, saved failure
// cases that replay on their own, and input validation that never touches --out.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "io/case_io.h"
#include "kernels/registry.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using wtcheck::testing::read_file;
using wtcheck::testing::RunResult;

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string join(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Each test gets a fresh folder under the system temp folder; the binary runs
// with that folder as its working directory.
class Cli : public wtcheck::testing::CliFixture {};

// Describes a run for failure messages.
std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  return "wtcheck " + join(args) + "\nexit " + std::to_string(r.code) + "\n--- stdout:\n" + r.out +
         "--- stderr:\n" + r.err;
}

// The first word of every line of a listing.
std::set<std::string> first_words(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ') continue;
    out.insert(line.substr(0, line.find(' ')));
  }
  return out;
}

const json* find_row(const json& report, const std::string& kernel, const std::string& generator) {
  for (const json& row : report.at("results"))
    if (row.at("kernel") == kernel && row.at("generator") == generator) return &row;
  return nullptr;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

bool array_contains(const json& a, const std::string& s) {
  return a.is_array() && std::find(a.begin(), a.end(), json(s)) != a.end();
}

// The hand-written case of the interior test: decimal strings and JSON numbers.
const char* kInteriorCase = R"({
  "format": "wtcheck-case/1",
  "ray": {"org": ["0.25", 0.25, -1], "dir": [0, "0", 1.0], "tnear": "0", "tfar": "inf"},
  "triangles": [[[0, 0, 0], ["1.0", 0, 0], [0, "1", "0"]]],
  "topology": "single"
})";

// ---------------------------------------------------------------------------
// Listings

TEST_F(Cli, KernelsListsTheReferenceKernels) {
  const RunResult r = run({"kernels"});
  ASSERT_EQ(r.code, 0) << describe({"kernels"}, r);
  const std::set<std::string> names = first_words(r.out);
  for (const char* k : {"watertight", "watertight_cull", "watertight_nofallback", "moller_trumbore",
                        "moller_trumbore_double", "plucker"})
    EXPECT_TRUE(names.count(k)) << k << " missing from\n" << r.out;
  // The listing and the registry agree.
  for (const wtcheck::KernelInfo& k : wtcheck::all_kernels()) EXPECT_TRUE(names.count(std::string(k.name))) << k.name;
}

TEST_F(Cli, GeneratorsListsRandomAndEdgeAimed) {
  const RunResult r = run({"generators"});
  ASSERT_EQ(r.code, 0) << describe({"generators"}, r);
  const std::set<std::string> names = first_words(r.out);
  EXPECT_TRUE(names.count("random")) << r.out;
  EXPECT_TRUE(names.count("edge_aimed")) << r.out;
}

TEST_F(Cli, NoSubcommandIsAUsageError) {
  const RunResult r = run({});
  EXPECT_EQ(r.code, 2) << describe({}, r);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(Cli, UnknownSubcommandIsAUsageError) {
  const RunResult r = run({"nosuchcommand"});
  EXPECT_EQ(r.code, 2) << describe({"nosuchcommand"}, r);
  // CLI11 reports "A subcommand is required" here, without the word itself.
  EXPECT_FALSE(r.err.empty());
}

// ---------------------------------------------------------------------------
// Campaigns

TEST_F(Cli, WatertightPassesItsGateOnEdgeAimedCases) {
  const fs::path out = dir() / "campaign";
  const std::vector<std::string> args = {"campaign", "--kernels", "watertight", "--generators", "edge_aimed",
                                         "--cases", "3000", "--threads", "2", "--out", out.string(),
                                         "--gate", "watertight"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  ASSERT_TRUE(fs::is_regular_file(out / "report.json")) << describe(args, r);
  EXPECT_TRUE(fs::is_regular_file(out / "report.md"));
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report.at("format"), "wtcheck-report/1");
  const json* row = find_row(report, "watertight", "edge_aimed");
  ASSERT_NE(row, nullptr) << report.at("results").dump(2);
  EXPECT_EQ(row->at("cases"), 3000);
  EXPECT_GT(row->at("pairs").get<std::uint64_t>(), 0u);
  EXPECT_EQ(row->at("false_negatives"), 0);
  EXPECT_EQ(row->at("cracks"), 0);
  EXPECT_EQ(report.at("gate").at("passed"), true);
  EXPECT_TRUE(array_contains(report.at("gate").at("kernels"), "watertight")) << report.at("gate");
  EXPECT_TRUE(report.at("gate").at("failed").empty()) << report.at("gate");
  ASSERT_TRUE(report.at("build").is_object());
  ASSERT_TRUE(report.at("build").at("flags").is_string());
  EXPECT_TRUE(contains(report.at("build").at("flags").get<std::string>(), "-ffp-contract=off"))
      << report.at("build");
}

TEST_F(Cli, MollerTrumboreFailsItsGateAndItsCracksReplay) {
  const fs::path out = dir() / "campaign";
  const std::vector<std::string> args = {"campaign", "--kernels", "moller_trumbore", "--generators",
                                         "edge_aimed", "--cases", "3000", "--threads", "2",
                                         "--out", out.string(), "--gate", "moller_trumbore"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 1) << describe(args, r);
  EXPECT_TRUE(contains(r.err, "moller_trumbore")) << r.err;
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report.at("gate").at("passed"), false);
  EXPECT_TRUE(array_contains(report.at("gate").at("failed"), "moller_trumbore")) << report.at("gate");
  const json* row = find_row(report, "moller_trumbore", "edge_aimed");
  ASSERT_NE(row, nullptr) << report.at("results").dump(2);
  EXPECT_GT(row->at("cracks").get<std::uint64_t>(), 0u);

  // The saved crack examples, and the report's record of them.
  const fs::path crack_dir = out / "failures" / "moller_trumbore" / "crack";
  std::vector<fs::path> files, shrunk;
  if (fs::is_directory(crack_dir))
    for (const auto& e : fs::directory_iterator(crack_dir)) {
      const std::string name = e.path().filename().string();
      if (name.size() > 9 && name.substr(name.size() - 9) == ".min.json")
        shrunk.push_back(e.path());
      else if (e.path().extension() == ".json")
        files.push_back(e.path());
    }
  ASSERT_FALSE(files.empty()) << "no crack cases under " << crack_dir;
  std::sort(files.begin(), files.end());
  int recorded = 0, recorded_shrunk = 0;
  for (const json& f : report.at("failures")) {
    if (f.at("kernel") != "moller_trumbore" || f.at("verdict") != "crack") continue;
    ++recorded;
    EXPECT_TRUE(fs::is_regular_file(out / f.at("file").get<std::string>())) << f;
    if (!f.at("shrunk_file").get<std::string>().empty()) {
      ++recorded_shrunk;
      EXPECT_TRUE(fs::is_regular_file(out / f.at("shrunk_file").get<std::string>())) << f;
    }
  }
  EXPECT_EQ(recorded, int(files.size()));
  // The first crack is also saved shrunk, named by its own content hash; it still cracks.
  ASSERT_EQ(recorded_shrunk, 1);
  ASSERT_EQ(shrunk.size(), 1u);
  {
    const wtcheck::Case small = wtcheck::load_case(shrunk.front());
    EXPECT_EQ(shrunk.front().filename().string(), wtcheck::case_content_hash(small) + ".min.json");
    const std::vector<std::string> rs = {"replay", shrunk.front().string(), "--json", "--kernels", "moller_trumbore"};
    const RunResult r2 = run(rs);
    ASSERT_EQ(r2.code, 0) << describe(rs, r2);
    EXPECT_TRUE(array_contains(json::parse(r2.out).at("verdicts").at("moller_trumbore"), "crack")) << r2.out;
  }
  // Saved failures are named by their content hash (docs/formats.md).
  for (const fs::path& f : files) {
    const wtcheck::Case c = wtcheck::load_case(f);
    EXPECT_EQ(f.stem().string(), wtcheck::case_content_hash(c)) << f;
    EXPECT_EQ(c.generator, "edge_aimed") << f;
  }

  // Replay from the saved file alone: copy it away and delete the campaign.
  const fs::path lone = dir() / "lone" / files.front().filename();
  fs::create_directories(lone.parent_path());
  fs::copy_file(files.front(), lone);
  fs::remove_all(out);
  const std::vector<std::string> replay = {"replay", lone.string(), "--json"};
  const RunResult rr = run(replay);
  ASSERT_EQ(rr.code, 0) << describe(replay, rr);
  json j;
  ASSERT_NO_THROW(j = json::parse(rr.out)) << rr.out;
  ASSERT_TRUE(j.at("triangles").is_array());
  const std::size_t nt = j.at("triangles").size();
  ASSERT_GE(nt, 2u) << "a crack needs a patch of at least two triangles";
  for (const json& t : j.at("triangles")) {
    ASSERT_TRUE(t.is_object()) << t;
    EXPECT_TRUE(t.at("oracle").is_string()) << t;
    EXPECT_TRUE(t.at("in_band").is_boolean()) << t;
    EXPECT_TRUE(t.at("t_exact").is_string() || t.at("t_exact").is_null()) << t;
  }
  ASSERT_TRUE(j.at("kernels").is_object());
  for (const wtcheck::KernelInfo& k : wtcheck::all_kernels()) {
    const std::string name(k.name);
    ASSERT_TRUE(j.at("kernels").contains(name)) << name;
    const json& hits = j.at("kernels").at(name);
    ASSERT_TRUE(hits.is_array());
    EXPECT_EQ(hits.size(), nt) << name;
    for (const json& h : hits) {
      ASSERT_TRUE(h.at("hit").is_boolean()) << h;
      if (h.at("hit").get<bool>())
        EXPECT_TRUE(h.at("t").is_string()) << h;
      else
        EXPECT_TRUE(h.at("t").is_null()) << h;
    }
  }
  EXPECT_TRUE(array_contains(j.at("verdicts").at("moller_trumbore"), "crack")) << j.at("verdicts");
}

TEST_F(Cli, FailuresWithoutAGateExitZero) {
  const fs::path out = dir() / "campaign";
  const std::vector<std::string> args = {"campaign", "--kernels", "moller_trumbore", "--generators",
                                         "edge_aimed", "--cases", "1000", "--threads", "1",
                                         "--out", out.string()};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report.at("gate").at("passed"), true);
  const json* row = find_row(report, "moller_trumbore", "edge_aimed");
  ASSERT_NE(row, nullptr);
  EXPECT_GT(row->at("cracks").get<std::uint64_t>(), 0u);
}

// --max-failures 0 saves no examples (it used to crash in keep_smallest()).
TEST_F(Cli, MaxFailuresZeroSavesNoExamples) {
  const fs::path out = dir() / "campaign";
  const std::vector<std::string> args = {"campaign", "--kernels", "moller_trumbore", "--generators",
                                         "edge_aimed", "--cases", "1000", "--threads", "1",
                                         "--out", out.string(), "--max-failures", "0"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_TRUE(report.at("failures").empty());
  EXPECT_FALSE(fs::exists(out / "failures" / "moller_trumbore"));
}

// ---------------------------------------------------------------------------
// Bad campaign input: exit 2, a message naming the flag, --out untouched.

struct BadFlag {
  std::string name;
  std::map<std::string, std::string> flags;  // overrides of the valid defaults; "" value: a bare flag
  std::vector<std::string> needles;          // each must appear on stderr
};

std::ostream& operator<<(std::ostream& os, const BadFlag& b) { return os << b.name; }

std::vector<std::string> campaign_args(const BadFlag& b, const std::string& out) {
  std::map<std::string, std::string> flags = {{"--kernels", "watertight"}, {"--generators", "edge_aimed"},
                                              {"--cases", "50"},           {"--threads", "1"},
                                              {"--out", out}};
  for (const auto& [k, v] : b.flags) flags[k] = v;
  std::vector<std::string> args = {"campaign"};
  for (const auto& [k, v] : flags) {
    args.push_back(k);
    if (!v.empty()) args.push_back(v);
  }
  return args;
}

const BadFlag kBadFlags[] = {
    {"UnknownKernel", {{"--kernels", "nosuch"}}, {"--kernels", "nosuch", "watertight", "plucker"}},
    {"UnknownKernelInAList", {{"--kernels", "watertight,nosuch"}}, {"--kernels", "nosuch"}},
    {"UnknownGenerator", {{"--generators", "nosuch"}}, {"--generators", "nosuch", "edge_aimed"}},
    {"ZeroCases", {{"--cases", "0"}}, {"--cases"}},
    {"NegativeCases", {{"--cases", "-5"}}, {"--cases"}},
    {"NonNumericCases", {{"--cases", "abc"}}, {"--cases", "abc"}},
    {"ExponentCases", {{"--cases", "1e3"}}, {"--cases", "1e3"}},
    {"TrailingGarbageCases", {{"--cases", "10x"}}, {"--cases"}},
    {"HugeCases", {{"--cases", "99999999999999999999999"}}, {"--cases"}},
    {"ZeroThreads", {{"--threads", "0"}}, {"--threads"}},
    {"NonNumericThreads", {{"--threads", "two"}}, {"--threads"}},
    {"BadSeed", {{"--seed", "-1"}}, {"--seed"}},
    {"BadMaxFailures", {{"--max-failures", "x"}}, {"--max-failures"}},
    {"GatedKernelNotRun", {{"--gate", "plucker"}}, {"--gate", "plucker"}},
    {"UnknownGateKernel", {{"--gate", "nosuch"}}, {"--gate", "nosuch"}},
    {"UnknownFlag", {{"--no-such-flag", "1"}}, {"--no-such-flag"}},
    {"UnknownBareFlag", {{"--frobnicate", ""}}, {"--frobnicate"}},
};

class CliBadCampaign : public Cli, public ::testing::WithParamInterface<BadFlag> {};

TEST_P(CliBadCampaign, ExitsTwoAndDoesNotCreateOut) {
  const BadFlag& b = GetParam();
  const fs::path out = dir() / "never_created";
  ASSERT_FALSE(fs::exists(out));
  const std::vector<std::string> args = campaign_args(b, out.string());
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  for (const std::string& n : b.needles) EXPECT_TRUE(contains(r.err, n)) << "'" << n << "' not in\n" << describe(args, r);
  EXPECT_FALSE(fs::exists(out)) << describe(args, r);
}

INSTANTIATE_TEST_SUITE_P(All, CliBadCampaign, ::testing::ValuesIn(kBadFlags),
                         [](const ::testing::TestParamInfo<BadFlag>& info) { return info.param.name; });

TEST_F(Cli, OutThatIsAFileIsRejected) {
  const fs::path out = dir() / "a_file";
  write_file(out, "keep me\n");
  const std::vector<std::string> args = campaign_args({"", {}, {}}, out.string());
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
  EXPECT_EQ(read_file(out), "keep me\n");
}

TEST_F(Cli, BadInputLeavesAnExistingReportAlone) {
  const fs::path out = dir() / "campaign";
  // A good run; watertight on edge_aimed also saves some (double hit) examples.
  const std::vector<std::string> good = campaign_args({"", {{"--cases", "500"}, {"--gate", "watertight"}}, {}},
                                                      out.string());
  const RunResult g = run(good);
  ASSERT_EQ(g.code, 0) << describe(good, g);
  const std::string report = read_file(out / "report.json");
  const std::string markdown = read_file(out / "report.md");
  ASSERT_FALSE(report.empty());
  auto listing = [&] {
    std::set<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(out)) files.insert(fs::relative(e.path(), out).string());
    return files;
  };
  const std::set<std::string> before = listing();
  for (const BadFlag& b : kBadFlags) {
    SCOPED_TRACE(b.name);
    const std::vector<std::string> args = campaign_args(b, out.string());
    const RunResult r = run(args);
    EXPECT_EQ(r.code, 2) << describe(args, r);
    EXPECT_EQ(read_file(out / "report.json"), report);
    EXPECT_EQ(read_file(out / "report.md"), markdown);
    EXPECT_EQ(listing(), before);
  }
}

// ---------------------------------------------------------------------------
// Replay

TEST_F(Cli, ReplayOfAMissingFileIsAnInputError) {
  const std::string file = (dir() / "nosuch_case.json").string();
  const RunResult r = run({"replay", file});
  EXPECT_EQ(r.code, 2) << describe({"replay", file}, r);
  EXPECT_TRUE(contains(r.err, "nosuch_case.json")) << r.err;
}

TEST_F(Cli, ReplayWithoutAFileIsAUsageError) {
  const RunResult r = run({"replay"});
  EXPECT_EQ(r.code, 2) << describe({"replay"}, r);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(Cli, ReplayOfAFileThatIsNotJson) {
  const fs::path file = dir() / "garbage_case.json";
  write_file(file, "ray: (0, 0, 0)\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"replay", file.string()}, std::vector<std::string>{"replay", file.string(), "--json"}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.code, 2) << describe(args, r);
    EXPECT_TRUE(contains(r.err, "garbage_case.json")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(Cli, ReplayRejectsAnotherFormatVersion) {
  json j = json::parse(kInteriorCase);
  j["format"] = "wtcheck-case/9";
  const fs::path file = dir() / "future_case.json";
  write_file(file, j.dump(2));
  const RunResult r = run({"replay", file.string()});
  EXPECT_EQ(r.code, 2) << describe({"replay", file.string()}, r);
  EXPECT_TRUE(contains(r.err, "format")) << r.err;
  EXPECT_TRUE(contains(r.err, "future_case.json")) << r.err;
}

TEST_F(Cli, ReplayRejectsANaNCoordinate) {
  json j = json::parse(kInteriorCase);
  j["triangles"][0][1][2] = "nan";
  const fs::path file = dir() / "nan_case.json";
  write_file(file, j.dump(2));
  const RunResult r = run({"replay", file.string(), "--json"});
  EXPECT_EQ(r.code, 2) << describe({"replay", file.string()}, r);
  EXPECT_TRUE(contains(r.err, "triangles[0][1][2]")) << r.err;
  EXPECT_TRUE(contains(r.err, "nan_case.json")) << r.err;
}

TEST_F(Cli, ReplayRejectsAnUnknownKernel) {
  const fs::path file = dir() / "interior.json";
  write_file(file, kInteriorCase);
  const RunResult r = run({"replay", file.string(), "--kernels", "nosuch"});
  EXPECT_EQ(r.code, 2) << describe({"replay", file.string(), "--kernels", "nosuch"}, r);
  EXPECT_TRUE(contains(r.err, "--kernels")) << r.err;
}

TEST_F(Cli, ReplayOfAHandWrittenInteriorHit) {
  const fs::path file = dir() / "interior.json";
  write_file(file, kInteriorCase);
  const std::vector<std::string> args = {"replay", file.string(), "--json"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  json j;
  ASSERT_NO_THROW(j = json::parse(r.out)) << r.out;
  ASSERT_EQ(j.at("triangles").size(), 1u);
  EXPECT_EQ(j.at("triangles")[0].at("oracle"), "interior");
  EXPECT_EQ(j.at("triangles")[0].at("in_band"), false);
  EXPECT_EQ(j.at("triangles")[0].at("t_exact"), "1");
  int two_sided = 0;
  for (const wtcheck::KernelInfo& k : wtcheck::all_kernels()) {
    const std::string name(k.name);
    ASSERT_TRUE(j.at("kernels").contains(name)) << name;
    ASSERT_EQ(j.at("kernels").at(name).size(), 1u) << name;
    // A clean interior hit: no kernel fails (a culling kernel may skip this back face).
    EXPECT_TRUE(j.at("verdicts").at(name).empty()) << name << ": " << j.at("verdicts").at(name);
    if (k.culls_backfaces) continue;
    ++two_sided;
    const json& h = j.at("kernels").at(name)[0];
    EXPECT_EQ(h.at("hit"), true) << name;
    EXPECT_EQ(h.at("t"), "0x1p+0") << name;
  }
  EXPECT_GE(two_sided, 5);

  // The text form says the same.
  const RunResult text = run({"replay", file.string()});
  ASSERT_EQ(text.code, 0) << describe({"replay", file.string()}, text);
  EXPECT_TRUE(contains(text.out, "interior")) << text.out;
  EXPECT_TRUE(contains(text.out, "hit t=0x1p+0")) << text.out;
}

TEST_F(Cli, ReplayRunsOnlyTheRequestedKernels) {
  const fs::path file = dir() / "interior.json";
  write_file(file, kInteriorCase);
  const std::vector<std::string> args = {"replay", file.string(), "--json", "--kernels", "plucker,watertight"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const json j = json::parse(r.out);
  std::set<std::string> names;
  for (const auto& [name, v] : j.at("kernels").items()) names.insert(name);
  EXPECT_EQ(names, (std::set<std::string>{"plucker", "watertight"}));
}

}  // namespace

// `wtcheck scene` and `wtcheck paper-table`: reports, gate exit codes, bad input.
TEST_F(Cli, SceneReportsLeaksAndGates) {
  const fs::path out = dir() / "scene";
  const std::vector<std::string> ok = {"scene", "--mesh", "sphere:20000", "--shift", "1000,0,0", "--rays", "50000",
                                       "--kernels", "watertight,plucker", "--traversals", "conservative",
                                       "--out", out.string(), "--gate", "watertight+conservative"};
  const RunResult r = run(ok);
  ASSERT_EQ(r.code, 0) << describe(ok, r);
  const json report = json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report.at("format"), "wtcheck-scene-report/1");
  ASSERT_EQ(report.at("results").size(), 2u);
  for (const json& row : report.at("results")) {
    for (const char* key : {"kernel", "traversal", "scene", "effect", "rays", "leaks", "wrong_closest",
                            "rays_per_second", "box_tests_per_ray", "triangle_tests_per_ray"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row.at("rays"), 50000);
    if (row.at("kernel") == "watertight") {
      EXPECT_EQ(row.at("leaks"), 0);
    }
    if (row.at("kernel") == "plucker") {
      EXPECT_GT(row.at("leaks").get<int>(), 0);
    }
  }
  // Plucker leaks on the shifted sphere: gating it fails.
  std::vector<std::string> gated = ok;
  gated.back() = "plucker+conservative";
  const RunResult g = run(gated);
  EXPECT_EQ(g.code, 1) << describe(gated, g);
  EXPECT_NE(g.err.find("plucker+conservative"), std::string::npos) << g.err;
  // Bad input: exit 2, nothing written.
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"scene", "--mesh", "cube:10", "--out", (dir() / "b1").string()},
        std::vector<std::string>{"scene", "--mesh", "sphere:0", "--out", (dir() / "b2").string()},
        std::vector<std::string>{"scene", "--mesh", "sphere:100", "--shift", "1,2", "--out", (dir() / "b3").string()},
        std::vector<std::string>{"scene", "--mesh", "sphere:100", "--traversals", "fast", "--out", (dir() / "b4").string()},
        std::vector<std::string>{"scene", "--mesh", "sphere:100", "--gate", "watertight+nosuch", "--out",
                                 (dir() / "b5").string()}}) {
    const RunResult b = run(bad);
    EXPECT_EQ(b.code, 2) << describe(bad, b);
    EXPECT_FALSE(fs::exists(bad.back())) << describe(bad, b);
  }
}

TEST_F(Cli, PaperTableWritesAllCellsAndRows) {
  const fs::path out = dir() / "pt";
  const std::vector<std::string> args = {"paper-table", "--rays", "2000", "--out", out.string()};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const std::string md = read_file(out / "paper-table.md");
  for (const char* cell : {"Sphere40k", "Shifted40k", "Sphere4M", "Shifted4M"}) EXPECT_NE(md.find(cell), std::string::npos);
  const json j = json::parse(read_file(out / "paper-table.json"));
  ASSERT_EQ(j.at("cells").size(), 4u);
  for (const json& cell : j.at("cells")) {
    EXPECT_EQ(cell.at("rows").size(), 7u);
    for (const json& row : cell.at("rows")) {
      EXPECT_EQ(row.at("rays"), 2000);
      if (row.at("kernel") == "watertight" && row.at("traversal") == "conservative") {
        EXPECT_EQ(row.at("leaks"), 0);
      }
    }
  }
}
