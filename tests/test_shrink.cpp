// Tests of the shrinker: significant_bits, shrink_case on real failing cases from the
// generators (same kernel, same failure kind, never larger, shared vertices stay
// shared, within budget, deterministic), and the `wtcheck shrink` command.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "judge/judge.h"
#include "cli_fixture.h"
#include "campaign/shrink.h"
#include "generators/generator.h"
#include "io/case_io.h"
#include "kernels/registry.h"

namespace {

namespace fs = std::filesystem;
using namespace wtcheck;
using nlohmann::json;

constexpr std::uint64_t kSeed = 1;

int kind_of(const char* name) {
  const auto k = failure_kind_from_name(name);
  if (!k) throw std::runtime_error(std::string("no failure kind ") + name);
  return *k;
}

const KernelInfo& kernel_named(const char* name) {
  const KernelInfo* k = find_kernel(name);
  if (!k) throw std::runtime_error(std::string("no kernel ") + name);
  return *k;
}

bool fails_with(const KernelInfo& k, const Case& c, int kind) { return judge_case(k, c).fails(kind); }

// Significant bits summed over every coordinate, vertex copies included.
int total_bits(const Case& c) { return total_significant_bits(c); }

bool same_bits(const Vec3f& a, const Vec3f& b) {
  for (int k = 0; k < 3; ++k)
    if (std::bit_cast<std::uint32_t>(a[k]) != std::bit_cast<std::uint32_t>(b[k])) return false;
  return true;
}

bool identical_geometry(const Case& a, const Case& b) {
  if (!same_bits(a.ray.org, b.ray.org) || !same_bits(a.ray.dir, b.ray.dir)) return false;
  if (std::bit_cast<std::uint32_t>(a.ray.tnear) != std::bit_cast<std::uint32_t>(b.ray.tnear) ||
      std::bit_cast<std::uint32_t>(a.ray.tfar) != std::bit_cast<std::uint32_t>(b.ray.tfar))
    return false;
  if (a.topology != b.topology || a.triangles.size() != b.triangles.size()) return false;
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    for (int v = 0; v < 3; ++v)
      if (!same_bits(a.triangles[i][v], b.triangles[i][v])) return false;
  return true;
}

// Distinct (bitwise) corners of `a` that are also corners of `b`.
int shared_vertices(const Triangle& a, const Triangle& b) {
  int n = 0;
  for (int v = 0; v < 3; ++v) {
    bool repeated = false;
    for (int w = 0; w < v; ++w) repeated |= same_bits(a[v], a[w]);
    bool in_b = false;
    for (int w = 0; w < 3; ++w) in_b |= same_bits(a[v], b[w]);
    if (!repeated && in_b) ++n;
  }
  return n;
}

std::string describe(const Case& c) { return case_to_json(c).dump(); }

// ---- significant_bits -------------------------------------------------------------

TEST(SignificantBits, ZeroHasNone) {
  EXPECT_EQ(significant_bits(0.0f), 0);
  EXPECT_EQ(significant_bits(-0.0f), 0);
}

TEST(SignificantBits, PowersOfTwoHaveOne) {
  EXPECT_EQ(significant_bits(1.0f), 1);
  EXPECT_EQ(significant_bits(0.5f), 1);
  EXPECT_EQ(significant_bits(-1.0f), 1);
  for (int e = -126; e <= 127; ++e) EXPECT_EQ(significant_bits(std::ldexp(1.0f, e)), 1) << "2^" << e;
  EXPECT_EQ(significant_bits(0x1p-126f), 1);  // FLT_MIN
}

TEST(SignificantBits, CountsFromLeadingToTrailingOne) {
  EXPECT_EQ(significant_bits(3.0f), 2);    // 1.1b
  EXPECT_EQ(significant_bits(1.5f), 2);
  EXPECT_EQ(significant_bits(-0.75f), 2);
  EXPECT_EQ(significant_bits(5.0f), 3);    // 101b
  EXPECT_EQ(significant_bits(7.0f), 3);
  EXPECT_EQ(significant_bits(0.1f), 24);   // 0x1.99999ap-4: ...1010, trailing zero
  EXPECT_EQ(significant_bits(std::nextafter(1.0f, 2.0f)), 24);  // 1 + 2^-23
  EXPECT_EQ(significant_bits(1.0f + 0x1p-23f), 24);
  EXPECT_EQ(significant_bits(std::nextafter(1.0f, 0.0f)), 24);  // 1 - 2^-24: 24 ones
  EXPECT_EQ(significant_bits(0x1.fffffep+127f), 24);             // FLT_MAX
  EXPECT_EQ(significant_bits(16777215.0f), 24);                  // 2^24 - 1
  EXPECT_EQ(significant_bits(16777216.0f), 1);                   // 2^24
}

TEST(SignificantBits, Subnormals) {
  EXPECT_EQ(significant_bits(0x1p-149f), 1);  // the smallest subnormal
  EXPECT_EQ(significant_bits(3 * 0x1p-149f), 2);
  EXPECT_EQ(significant_bits(-3 * 0x1p-149f), 2);
  EXPECT_EQ(significant_bits(0x1p-140f), 1);
  EXPECT_EQ(significant_bits(5 * 0x1p-149f), 3);
  EXPECT_EQ(significant_bits(std::nextafter(0x1p-126f, 0.0f)), 23);  // largest subnormal: 23 ones
}

TEST(SignificantBits, NonFiniteHasNone) {
  EXPECT_EQ(significant_bits(INFINITY), 0);
  EXPECT_EQ(significant_bits(-INFINITY), 0);
  EXPECT_EQ(significant_bits(NAN), 0);
}

// ---- shrink_case on real failures ---------------------------------------------------

struct Failing {
  std::string generator, kernel;
  std::uint64_t index = 0;
  int kind = 0;
  Case input;
  Case shrunk;
  ShrinkStats stats;
};

std::string label(const Failing& f) {
  return f.kernel + " " + failure_kind_name(f.kind) + " on " + f.generator + " index " + std::to_string(f.index);
}

// Up to `per_kind` failing cases for each (generator, kernel, failure kind), each
// shrunk once. Computed once per process.
const std::vector<Failing>& failing_cases() {
  static const std::vector<Failing> all = [] {
    std::vector<Failing> out;
    constexpr int per_kind = 3;
    for (const char* gname : {"edge_aimed", "fans", "grazing", "large_offset", "shared_edges", "vertex_exact"}) {
      const GeneratorInfo* g = find_generator(gname);
      for (const char* kname : {"moller_trumbore", "plucker"}) {
        const KernelInfo& k = kernel_named(kname);
        std::map<int, int> taken;
        for (std::uint64_t i = 0; i < 400; ++i) {
          const Case c = g->make(kSeed, i);
          const FailureMask m = judge_case(k, c).failures;
          for (int kind = 0; kind < kFailureKinds; ++kind) {
            if (!((m >> kind) & 1u) || taken[kind] >= per_kind) continue;
            ++taken[kind];
            Failing f{gname, kname, i, kind, c, {}, {}};
            f.shrunk = shrink_case(c, k, kind, f.stats);
            out.push_back(std::move(f));
          }
        }
      }
    }
    return out;
  }();
  return all;
}

TEST(ShrinkCase, FindsFailuresOfTheMainKinds) {
  std::map<int, int> kinds;
  for (const Failing& f : failing_cases()) ++kinds[f.kind];
  for (const char* k : {"false_negative", "false_positive", "crack", "double_hit", "metamorphic_relabel"})
    EXPECT_GT(kinds[kind_of(k)], 0) << "no " << k << " failure found to shrink";
  EXPECT_GE(failing_cases().size(), 40u);
}

TEST(ShrinkCase, KeepsTheFailureKind) {
  for (const Failing& f : failing_cases()) {
    ASSERT_TRUE(fails_with(kernel_named(f.kernel.c_str()), f.input, f.kind)) << label(f);
    EXPECT_TRUE(fails_with(kernel_named(f.kernel.c_str()), f.shrunk, f.kind))
        << label(f) << "\nshrunk: " << describe(f.shrunk);
  }
}

TEST(ShrinkCase, NeverGrows) {
  for (const Failing& f : failing_cases()) {
    EXPECT_GE(f.shrunk.triangles.size(), 1u) << label(f);
    EXPECT_LE(f.shrunk.triangles.size(), f.input.triangles.size()) << label(f);
    EXPECT_LE(total_bits(f.shrunk), total_bits(f.input)) << label(f);
  }
}

TEST(ShrinkCase, StatsDescribeTheShrink) {
  for (const Failing& f : failing_cases()) {
    EXPECT_EQ(f.stats.triangles_before, f.input.triangles.size()) << label(f);
    EXPECT_EQ(f.stats.triangles_after, f.shrunk.triangles.size()) << label(f);
    EXPECT_EQ(f.stats.bits_before, total_bits(f.input)) << label(f);
    EXPECT_EQ(f.stats.bits_after, total_bits(f.shrunk)) << label(f);
    EXPECT_GT(f.stats.evaluations, 0u) << label(f);
    EXPECT_LE(f.stats.evaluations, 20000u) << label(f);
  }
}

TEST(ShrinkCase, ReducesMostCases) {
  int reduced = 0, n = 0;
  std::string unchanged;
  for (const Failing& f : failing_cases()) {
    ++n;
    if (total_bits(f.shrunk) < total_bits(f.input) || f.shrunk.triangles.size() < f.input.triangles.size())
      ++reduced;
    else
      unchanged += "\n  " + label(f);
  }
  EXPECT_GE(reduced * 10, n * 9) << reduced << "/" << n << " reduced; unchanged:" << unchanged;
}

TEST(ShrinkCase, DropsTrianglesFromLargeFans) {
  // Fans of dozens of triangles fail through one or two of them.
  int fans = 0, small = 0;
  for (const Failing& f : failing_cases()) {
    if (f.generator != "fans" || f.input.triangles.size() < 10) continue;
    ++fans;
    if (f.shrunk.triangles.size() <= 3) ++small;
  }
  ASSERT_GT(fans, 0);
  EXPECT_GE(small * 2, fans) << small << "/" << fans;
}

TEST(ShrinkCase, KeepsTheRayRangeAndTopology) {
  for (const Failing& f : failing_cases()) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(f.shrunk.ray.tnear), std::bit_cast<std::uint32_t>(f.input.ray.tnear));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(f.shrunk.ray.tfar), std::bit_cast<std::uint32_t>(f.input.ray.tfar));
    EXPECT_EQ(f.shrunk.topology, f.input.topology) << label(f);
    EXPECT_FALSE(f.shrunk.ray.dir == Vec3f()) << label(f);
    EXPECT_TRUE(all_finite(f.shrunk.ray.org) && all_finite(f.shrunk.ray.dir)) << label(f);
    for (const Triangle& t : f.shrunk.triangles)
      for (int v = 0; v < 3; ++v) EXPECT_TRUE(all_finite(t[v])) << label(f);
  }
}

// Each shrunk case is a valid case file that loads back bit for bit.
TEST(ShrinkCase, ResultIsAValidCaseFile) {
  for (const Failing& f : failing_cases()) {
    Case back;
    ASSERT_NO_THROW(back = case_from_json(json::parse(case_to_json(f.shrunk).dump()), label(f))) << label(f);
    EXPECT_TRUE(identical_geometry(back, f.shrunk)) << label(f);
  }
}

TEST(ShrinkCase, SharedVerticesStayShared) {
  int checked = 0;
  for (const Failing& f : failing_cases()) {
    if (f.input.triangles.size() != 2 || f.shrunk.triangles.size() != 2) continue;
    if (shared_vertices(f.input.triangles[0], f.input.triangles[1]) != 2) continue;
    ++checked;
    EXPECT_EQ(shared_vertices(f.shrunk.triangles[0], f.shrunk.triangles[1]), 2)
        << label(f) << "\ninput: " << describe(f.input) << "\nshrunk: " << describe(f.shrunk);
  }
  EXPECT_GE(checked, 10) << "too few two-triangle shrinks to check";
}

// Every distinct vertex of the result is one input vertex moved (all its copies
// together): the result never has more distinct vertices than the surviving input.
TEST(ShrinkCase, NeverSplitsAVertex) {
  for (const Failing& f : failing_cases()) {
    std::vector<Vec3f> in, out;
    auto add = [](std::vector<Vec3f>& s, const Vec3f& p) {
      for (const Vec3f& q : s)
        if (same_bits(p, q)) return;
      s.push_back(p);
    };
    for (const Triangle& t : f.input.triangles)
      for (int v = 0; v < 3; ++v) add(in, t[v]);
    for (const Triangle& t : f.shrunk.triangles)
      for (int v = 0; v < 3; ++v) add(out, t[v]);
    EXPECT_LE(out.size(), in.size()) << label(f);
  }
}

TEST(ShrinkCase, IsDeterministicAndIdempotent) {
  int n = 0;
  for (const Failing& f : failing_cases()) {
    if (n++ % 3) continue;  // a third of them is plenty
    const KernelInfo& k = kernel_named(f.kernel.c_str());
    ShrinkStats again;
    const Case twice = shrink_case(f.input, k, f.kind, again);
    EXPECT_TRUE(identical_geometry(twice, f.shrunk)) << label(f);
    EXPECT_EQ(again.evaluations, f.stats.evaluations) << label(f);
    // The result is a fixed point (the budget was not exhausted).
    ASSERT_LT(f.stats.evaluations, 20000u) << label(f);
    ShrinkStats fix;
    const Case thrice = shrink_case(f.shrunk, k, f.kind, fix);
    EXPECT_TRUE(identical_geometry(thrice, f.shrunk)) << label(f) << "\n" << describe(f.shrunk) << "\n"
                                                      << describe(thrice);
  }
}

TEST(ShrinkCase, RespectsTheEvaluationBudget) {
  for (const Failing& f : failing_cases()) {
    const KernelInfo& k = kernel_named(f.kernel.c_str());
    for (std::uint64_t budget : {1ull, 7ull, 40ull}) {
      ShrinkStats st;
      const Case c = shrink_case(f.input, k, f.kind, st, budget);
      EXPECT_LE(st.evaluations, budget) << label(f);
      EXPECT_TRUE(fails_with(k, c, f.kind)) << label(f) << " budget " << budget;
      EXPECT_LE(total_bits(c), total_bits(f.input)) << label(f);
    }
    ShrinkStats none;
    const Case same = shrink_case(f.input, k, f.kind, none, 0);
    EXPECT_EQ(none.evaluations, 0u);
    EXPECT_TRUE(identical_geometry(same, f.input)) << label(f);
  }
}

// ---- the `wtcheck shrink` command ------------------------------------------------

using wtcheck::testing::read_file;
using wtcheck::testing::RunResult;

class ShrinkCli : public wtcheck::testing::CliFixture {
 protected:
  fs::path save(const Case& c, const std::string& name) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << case_to_json(c).dump(2) << "\n";
    return p;
  }

  // Files in the test folder (recursively), relative names.
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir_).string());
    std::sort(out.begin(), out.end());
    return out;
  }

  // The failure kinds of `replay FILE --json --kernels K`.
  std::vector<std::string> replay_verdicts(const fs::path& file, const std::string& kernel) {
    const RunResult r = run({"replay", file.string(), "--json", "--kernels", kernel});
    EXPECT_EQ(r.code, 0) << r.err;
    std::vector<std::string> out;
    try {
      const json j = json::parse(r.out);  // named: a range-for over a temporary's member dangles
      for (const auto& v : j.at("verdicts").at(kernel)) out.push_back(v.get<std::string>());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "bad replay output: " << e.what() << "\n" << r.out;
    }
    return out;
  }

};

std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  std::string s = "wtcheck";
  for (const std::string& a : args) s += " " + a;
  return s + "\nexit " + std::to_string(r.code) + "\n--- stdout:\n" + r.out + "--- stderr:\n" + r.err;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The first moller_trumbore failure found whose mask satisfies `want`.
Case find_mt_case(const std::function<bool(FailureMask)>& want, FailureMask* mask_out = nullptr) {
  const KernelInfo& mt = kernel_named("moller_trumbore");
  for (const char* gname : {"edge_aimed", "grazing", "fans", "large_offset", "shared_edges"}) {
    const GeneratorInfo* g = find_generator(gname);
    for (std::uint64_t i = 0; i < 2000; ++i) {
      const Case c = g->make(kSeed, i);
      const FailureMask m = judge_case(mt, c).failures;
      if (want(m)) {
        if (mask_out) *mask_out = m;
        return c;
      }
    }
  }
  throw std::runtime_error("no moller_trumbore case with the wanted failures");
}

int lowest_kind(FailureMask m) { return std::countr_zero(m); }

// One triangle, a ray straight through its interior: every kernel hits it.
Case interior_hit_case() {
  Case c;
  c.triangles.push_back(Triangle{{Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)}});
  c.ray.org = Vec3f(0.25f, 0.25f, 1.0f);
  c.ray.dir = Vec3f(0.0f, 0.0f, -1.0f);
  c.topology = Topology::single;
  return c;
}

TEST_F(ShrinkCli, WritesAMinimalCaseThatFailsTheSameWay) {
  FailureMask mask = 0;
  const Case c = find_mt_case([](FailureMask m) { return m != 0; }, &mask);
  const int kind = lowest_kind(mask);  // the default: the first kind the case shows
  const fs::path in = save(c, "case.json");
  const std::string before = read_file(in);
  const std::vector<std::string> args = {"shrink", in.string(), "--kernel", "moller_trumbore", "--out", "small.json"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  const fs::path out = dir() / "small.json";
  ASSERT_TRUE(fs::exists(out)) << describe(args, r);
  EXPECT_EQ(r.out.rfind(failure_kind_name(kind) + " on moller_trumbore:", 0), 0u) << describe(args, r);
  EXPECT_NE(r.out.find("small.json"), std::string::npos) << describe(args, r);
  EXPECT_EQ(read_file(in), before) << "the input file was modified";

  const json j = json::parse(read_file(out));
  EXPECT_EQ(j.at("format"), "wtcheck-case/1");
  const Case small = load_case(out);
  EXPECT_EQ(small.generator, c.generator);
  EXPECT_EQ(small.seed, c.seed);
  EXPECT_EQ(small.index, c.index);
  EXPECT_LE(small.triangles.size(), c.triangles.size());
  EXPECT_LE(total_bits(small), total_bits(c));
  // The command is shrink_case, nothing else.
  ShrinkStats st;
  EXPECT_EQ(case_content_hash(small), case_content_hash(shrink_case(c, kernel_named("moller_trumbore"), kind, st)));
  EXPECT_TRUE(contains(replay_verdicts(out, "moller_trumbore"), failure_kind_name(kind)));
}

TEST_F(ShrinkCli, DefaultOutputReplacesJsonWithMinJson) {
  const Case c = find_mt_case([](FailureMask m) { return m != 0; });
  const fs::path in = save(c, "edge_case.json");
  const std::vector<std::string> args = {"shrink", "edge_case.json", "--kernel", "moller_trumbore"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  EXPECT_EQ(files(), (std::vector<std::string>{"edge_case.json", "edge_case.min.json"})) << describe(args, r);
  EXPECT_NE(r.out.find("edge_case.min.json"), std::string::npos) << describe(args, r);
  EXPECT_FALSE(replay_verdicts(dir() / "edge_case.min.json", "moller_trumbore").empty());
}

TEST_F(ShrinkCli, DefaultOutputOfAnAbsolutePathIsBesideTheInput) {
  const Case c = find_mt_case([](FailureMask m) { return m != 0; });
  fs::create_directories(dir() / "sub");
  const fs::path in = save(c, "sub/c.json");
  const std::vector<std::string> args = {"shrink", in.string(), "--kernel", "moller_trumbore"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  EXPECT_EQ(files(), (std::vector<std::string>{"sub/c.json", "sub/c.min.json"})) << describe(args, r);
}

// FINDING: the default name is `file.substr(0, file.rfind(".json")) + ".min.json"`
// (src/cli/cmd_shrink.cpp:41), so for a file that does not end in ".json" the last
// ".json" anywhere in the path is cut: "cases.json/c" writes "cases.min.json" next to
// the folder, and "c.json.bak" writes "c.min.json".
TEST_F(ShrinkCli, DefaultOutputOfAFileNotEndingInJsonStaysBesideIt) {
  const Case c = find_mt_case([](FailureMask m) { return m != 0; });
  fs::create_directories(dir() / "cases.json");
  save(c, "cases.json/c");
  const std::vector<std::string> args = {"shrink", "cases.json/c", "--kernel", "moller_trumbore"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  EXPECT_EQ(files(), (std::vector<std::string>{"cases.json/c", "cases.json/c.min.json"})) << describe(args, r);
}

TEST_F(ShrinkCli, VerdictCrackKeepsTheCrack) {
  const int crack = kind_of("crack");
  FailureMask mask = 0;
  // Several kinds, and crack is not the one chosen by default.
  const Case c = find_mt_case([&](FailureMask m) { return ((m >> crack) & 1u) && lowest_kind(m) != crack; }, &mask);
  ASSERT_NE(lowest_kind(mask), crack);
  const fs::path in = save(c, "multi.json");

  const std::vector<std::string> args = {"shrink", in.string(), "--kernel", "moller_trumbore", "--out",
                                         "crack.json", "--verdict", "crack"};
  const RunResult r = run(args);
  ASSERT_EQ(r.code, 0) << describe(args, r);
  EXPECT_EQ(r.out.rfind("crack on moller_trumbore:", 0), 0u) << describe(args, r);
  EXPECT_TRUE(contains(replay_verdicts(dir() / "crack.json", "moller_trumbore"), "crack"));
  EXPECT_TRUE(fails_with(kernel_named("moller_trumbore"), load_case(dir() / "crack.json"), crack));

  // Without --verdict the first kind is kept instead.
  const std::vector<std::string> dflt = {"shrink", in.string(), "--kernel", "moller_trumbore", "--out", "first.json"};
  const RunResult d = run(dflt);
  ASSERT_EQ(d.code, 0) << describe(dflt, d);
  const std::string first = failure_kind_name(lowest_kind(mask));
  EXPECT_EQ(d.out.rfind(first + " on moller_trumbore:", 0), 0u) << describe(dflt, d);
  EXPECT_TRUE(contains(replay_verdicts(dir() / "first.json", "moller_trumbore"), first));
}

TEST_F(ShrinkCli, ACaseThatDoesNotFailIsAnInputError) {
  const Case c = interior_hit_case();
  ASSERT_EQ(judge_case(kernel_named("watertight"), c).failures, 0u);
  save(c, "ok.json");
  const std::vector<std::string> args = {"shrink", "ok.json", "--kernel", "watertight"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("does not fail"), std::string::npos) << describe(args, r);
  EXPECT_NE(r.err.find("ok.json"), std::string::npos) << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"ok.json"}) << "nothing is written";
}

TEST_F(ShrinkCli, AVerdictTheCaseDoesNotShowIsAnInputError) {
  const KernelInfo& mt = kernel_named("moller_trumbore");
  const int fp = kind_of("false_positive");
  FailureMask mask = 0;
  const Case c = find_mt_case([&](FailureMask m) { return m != 0 && !((m >> fp) & 1u); }, &mask);
  ASSERT_FALSE(fails_with(mt, c, fp));
  save(c, "c.json");
  const std::vector<std::string> args = {"shrink", "c.json", "--kernel", "moller_trumbore", "--verdict",
                                         "false_positive"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("does not fail as false_positive"), std::string::npos) << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"c.json"});
}

TEST_F(ShrinkCli, UnknownKernelIsAnInputError) {
  save(find_mt_case([](FailureMask m) { return m != 0; }), "c.json");
  const std::vector<std::string> args = {"shrink", "c.json", "--kernel", "no_such_kernel"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("no_such_kernel"), std::string::npos) << describe(args, r);
  EXPECT_NE(r.err.find("moller_trumbore"), std::string::npos) << "lists the valid names\n" << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"c.json"});
}

TEST_F(ShrinkCli, UnknownVerdictIsAnInputError) {
  save(find_mt_case([](FailureMask m) { return m != 0; }), "c.json");
  const std::vector<std::string> args = {"shrink", "c.json", "--kernel", "moller_trumbore", "--verdict", "leak"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("unknown failure kind 'leak'"), std::string::npos) << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"c.json"});
}

TEST_F(ShrinkCli, MissingFileIsAnInputError) {
  const std::vector<std::string> args = {"shrink", "absent.json", "--kernel", "moller_trumbore"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("absent.json"), std::string::npos) << describe(args, r);
  EXPECT_TRUE(files().empty());
}

TEST_F(ShrinkCli, MissingKernelOptionIsAUsageError) {
  save(find_mt_case([](FailureMask m) { return m != 0; }), "c.json");
  const std::vector<std::string> args = {"shrink", "c.json"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"c.json"});
}

TEST_F(ShrinkCli, InvalidCaseFileIsAnInputError) {
  std::ofstream(dir() / "bad.json") << "{\"format\": \"wtcheck-case/1\", \"ray\": 3}";
  const std::vector<std::string> args = {"shrink", "bad.json", "--kernel", "moller_trumbore"};
  const RunResult r = run(args);
  EXPECT_EQ(r.code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << describe(args, r);
  EXPECT_EQ(files(), std::vector<std::string>{"bad.json"});
}

}  // namespace
