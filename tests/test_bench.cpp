// End-to-end tests of `wtcheck bench` through the built binary, at a tiny budget: every
// benchmark is in bench.json under its name, cost.md has one row per kernel whose failure
// counts are what a campaign on the same cases reports, and bad flags exit 2 before any
// output. Timings are never asserted: they are noise at this budget.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvh/traversal.h"
#include "cli_fixture.h"
#include "adapters/adapters.h"
#include "generators/generator.h"
#include "kernels/registry.h"
#include "scene/tracer.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using wtcheck::testing::read_file;
using wtcheck::testing::RunResult;

class Bench : public wtcheck::testing::CliFixture {};

// The smallest budget that still runs every benchmark, and the campaign's cases.
const std::vector<std::string> kQuick = {"--min-time", "0.0005", "--repetitions", "2", "--cases", "300",
                                         "--rays",     "64",     "--spheres",     "small"};
const char* kSpheres[] = {"Sphere40k", "Shifted40k"};

std::vector<std::string> with_quick(std::vector<std::string> args) {
  args.insert(args.end(), kQuick.begin(), kQuick.end());
  return args;
}

std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  std::string s = "wtcheck";
  for (const std::string& a : args) s.append(" ").append(a);
  s.append("\nexit ").append(std::to_string(r.code)).append("\n--- stdout:\n").append(r.out);
  s.append("--- stderr:\n").append(r.err);
  return s;
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  std::getline(ss, cell, '|');  // before the first bar
  while (std::getline(ss, cell, '|')) {
    const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

// The table after `heading` in a markdown text: the header's cells, then the rows' cells.
std::vector<std::vector<std::string>> table_after(const std::string& md, const std::string& heading) {
  std::vector<std::vector<std::string>> rows;
  const auto at = md.find(heading);
  if (at == std::string::npos) return rows;
  std::stringstream ss(md.substr(at + heading.size()));
  std::string line;
  bool in_table = false;
  while (std::getline(ss, line)) {
    if (line.rfind("|", 0) == 0) {
      in_table = true;
      if (line.rfind("|---", 0) != 0) rows.push_back(split_cells(line));
    } else if (in_table) {
      break;
    } else if (line.rfind("## ", 0) == 0) {
      break;
    }
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return header.size();
}

// False negatives + cracks per kernel over all generators, from a campaign report.
std::map<std::string, std::uint64_t> campaign_failures(const json& report) {
  std::map<std::string, std::uint64_t> out;
  for (const json& row : report.at("results"))
    out[row.at("kernel").get<std::string>()] +=
        row.at("false_negatives").get<std::uint64_t>() + row.at("cracks").get<std::uint64_t>();
  return out;
}

TEST_F(Bench, MeasuresEverythingAndPricesEachGuaranteeWithTheCampaignsFailures) {
  const std::vector<std::string> args = with_quick({"bench", "--out", "b"});
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  ASSERT_TRUE(fs::is_regular_file(dir() / "b" / "bench.json")) << describe(args, r);
  ASSERT_TRUE(fs::is_regular_file(dir() / "b" / "cost.md")) << describe(args, r);

  // bench.json is Google Benchmark's output, standard JSON, one name per benchmark.
  const json bench = json::parse(read_file(dir() / "b" / "bench.json"));
  ASSERT_TRUE(bench.at("context").is_object());
  EXPECT_EQ(bench.at("context").at("wtcheck_cases_per_generator"), "300");
  std::set<std::string> names, medians;
  for (const json& b : bench.at("benchmarks")) {
    names.insert(b.at("run_name").get<std::string>());
    if (b.value("aggregate_name", "") == "median") {
      medians.insert(b.at("run_name").get<std::string>());
      EXPECT_GT(b.at("items_per_second").get<double>(), 0.0) << b.dump();
    }
  }
  std::vector<std::string> expected;
  for (const wtcheck::GeneratorInfo& g : wtcheck::all_generators()) {
    const std::string gn(g.name);
    for (const wtcheck::KernelInfo& k : wtcheck::all_kernels()) {
      expected.push_back("kernel/" + std::string(k.name) + "/" + gn);
      expected.push_back("kernel_batch/" + std::string(k.name) + "/" + gn);
    }
    expected.push_back("oracle/" + gn);
    expected.push_back("cgal_do_intersect/" + gn);
  }
  for (const char* s : kSpheres) {
    for (const wtcheck::KernelInfo& k : wtcheck::all_kernels())
      for (wtcheck::TraversalKind t : wtcheck::kTraversals)
        expected.push_back("trace/" + std::string(k.name) + "+" + std::string(wtcheck::to_string(t)) + "/" + s);
    for (const char* e : wtcheck::kSceneKernels) expected.push_back("trace/" + std::string(e) + "+" + e + "/" + s);
    for (const wtcheck::AdapterInfo& a : wtcheck::adapters())
      expected.push_back("trace/" + std::string(a.name) + "+native/" + s);
  }
  for (const std::string& n : expected) {
    EXPECT_TRUE(names.count(n)) << n << " missing from bench.json";
    EXPECT_TRUE(medians.count(n)) << n << " has no median";
  }
  EXPECT_EQ(names.size(), expected.size());
  // Fallback rates are user counters, on the kernels and on our traversals.
  for (const json& b : bench.at("benchmarks")) {
    if (b.at("run_name") == "kernel/watertight/tiny_far" || b.at("run_name") == "trace/watertight+conservative/Sphere40k") {
      EXPECT_TRUE(b.contains("fallbacks_per_M_tests")) << b.dump();
    }
    // The batch path's screens reject most of closed_small's pairs.
    if (b.at("run_name") == "kernel_batch/watertight/closed_small" && b.value("aggregate_name", "") == "median") {
      EXPECT_GT(b.at("screened_per_M_tests").get<double>(), 500000.0) << b.dump();
    }
  }

  // The campaign on the same cases (same count, same seed).
  const std::vector<std::string> cargs = {"campaign", "--cases", "300", "--seed", "1", "--out", "c", "--max-failures", "0"};
  const RunResult cr = run(cargs);
  ASSERT_EQ(cr.code, 0) << describe(cargs, cr);
  const json report = json::parse(read_file(dir() / "c" / "report.json"));
  const std::map<std::string, std::uint64_t> failures = campaign_failures(report);

  // cost.md: one row per kernel with its ratio and the campaign's failures.
  const std::string md = read_file(dir() / "b" / "cost.md");
  const auto table = table_after(md, "## Price of each guarantee");
  ASSERT_GE(table.size(), 2u) << md;
  const auto& header = table.front();
  const std::size_t ratio_col = column(header, "time per pair vs moller_trumbore");
  const std::size_t fail_col = column(header, "false negatives + cracks");
  ASSERT_LT(ratio_col, header.size()) << md;
  ASSERT_LT(fail_col, header.size()) << md;
  std::map<std::string, std::vector<std::string>> rows;
  for (std::size_t i = 1; i < table.size(); ++i) {
    ASSERT_EQ(table[i].size(), header.size()) << md;
    EXPECT_FALSE(rows.count(table[i][0])) << "two rows for " << table[i][0];
    rows[table[i][0]] = table[i];
  }
  EXPECT_EQ(rows.size(), wtcheck::all_kernels().size()) << md;
  const std::regex ratio_re("[0-9]+\\.[0-9][0-9]x");
  for (const wtcheck::KernelInfo& k : wtcheck::all_kernels()) {
    const std::string name(k.name);
    ASSERT_TRUE(rows.count(name)) << name << " has no row in\n" << md;
    EXPECT_TRUE(std::regex_match(rows[name][ratio_col], ratio_re)) << rows[name][ratio_col];
    ASSERT_TRUE(failures.count(name)) << name;
    EXPECT_EQ(rows[name][fail_col], std::to_string(failures.at(name))) << name;
  }
  EXPECT_EQ(rows["moller_trumbore"][ratio_col], "1.00x");
  // Accuracy has a price only where it buys something: moller_trumbore fails on some hard
  // generator, watertight only outside the paper's premise (the table says how many of its
  // failures lie there), watertight_widefallback nowhere.
  const std::size_t outside_col = column(header, "of them outside the premise");
  ASSERT_LT(outside_col, header.size()) << md;
  EXPECT_GT(failures.at("moller_trumbore"), 0u);
  EXPECT_NE(rows["moller_trumbore"][fail_col], "0");
  EXPECT_EQ(rows["watertight"][fail_col], rows["watertight"][outside_col]);
  EXPECT_EQ(rows["watertight_widefallback"][fail_col], "0");
  for (const json& row : report.at("results")) {
    if (row.at("kernel") == "watertight") {
      EXPECT_EQ(row.at("false_negatives"), row.at("false_negatives_outside_premise")) << row.dump();
      EXPECT_EQ(row.at("cracks"), row.at("cracks_outside_premise")) << row.dump();
    }
    if (row.at("kernel") == "watertight_widefallback") {
      EXPECT_EQ(row.at("false_negatives"), 0) << row.dump();
      EXPECT_EQ(row.at("cracks"), 0) << row.dump();
    }
  }

  // The targets are stated with a verdict, whatever the numbers are.
  EXPECT_NE(md.find("## Targets"), std::string::npos) << md;
  EXPECT_TRUE(std::regex_search(md, std::regex("`watertight` at most 1\\.05x.*\\*\\*(met|not met)\\*\\*"))) << md;
  EXPECT_TRUE(std::regex_search(md, std::regex("oracle at least 8x faster.*\\*\\*(met|not met)\\*\\*"))) << md;
  EXPECT_TRUE(std::regex_search(md, std::regex("oracle at least 2x faster.*on `random` \\|.*\\*\\*(met|not met)\\*\\*")))
      << md;
  // The batch path against the per-triangle test: a row per kernel.
  EXPECT_EQ(table_after(md, "## The batch path against the per-triangle test").size(), 1 + wtcheck::all_kernels().size())
      << md;
  // The rays/s table has every tracer relative to embree_robust, and the build is recorded.
  const auto rays = table_after(md, "## Rays per second relative to `embree_robust`");
  ASSERT_FALSE(rays.empty()) << md;
  EXPECT_EQ(rays.size(), 1 + wtcheck::all_kernels().size() * std::size(wtcheck::kTraversals) + 2 +
                             wtcheck::adapters().size())
      << md;
  EXPECT_NE(md.find("-ffp-contract=off"), std::string::npos);
  EXPECT_NE(md.find("hardware threads"), std::string::npos);
}

TEST_F(Bench, TheReferenceKernelIsAlwaysMeasured) {
  const std::vector<std::string> args = with_quick({"bench", "--out", "b", "--kernels", "watertight"});
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const json bench = json::parse(read_file(dir() / "b" / "bench.json"));
  std::set<std::string> names;
  for (const json& b : bench.at("benchmarks")) names.insert(b.at("run_name").get<std::string>());
  EXPECT_TRUE(names.count("kernel/watertight/random"));
  EXPECT_TRUE(names.count("kernel/moller_trumbore/random"));
  EXPECT_FALSE(names.count("kernel/plucker/random"));
  const auto table = table_after(read_file(dir() / "b" / "cost.md"), "## Price of each guarantee");
  EXPECT_EQ(table.size(), 3u);
}

TEST_F(Bench, BadFlagsExit2NamingTheFlagAndWriteNothing) {
  const std::vector<std::vector<std::string>> bad = {
      {"--min-time", "0"},       {"--min-time", "abc"},  {"--min-time", "nan"},     {"--min-time", "-1"},
      {"--min-time", "1e9"},     {"--repetitions", "0"}, {"--repetitions", "2.5"},  {"--cases", "-3"},
      {"--cases", "0"},          {"--rays", "x"},        {"--spheres", "big"},      {"--kernels", "nosuchkernel"},
      {"--seed", "-1"}};
  for (const auto& flag : bad) {
    std::vector<std::string> args = {"bench", "--out", "o"};
    args.insert(args.end(), flag.begin(), flag.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.code, 2) << describe(args, r);
    EXPECT_NE(r.err.find(flag[0]), std::string::npos) << describe(args, r);
    EXPECT_FALSE(fs::exists(dir() / "o")) << describe(args, r);
  }
  // --out naming a file is refused and the file is left alone.
  {
    std::ofstream f(dir() / "file");
    f << "keep";
  }
  const std::vector<std::string> args = {"bench", "--out", "file"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << describe(args, r);
  EXPECT_EQ(read_file(dir() / "file"), "keep");
}

}  // namespace
