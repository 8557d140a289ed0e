// Replays every case of tests/corpus/ and checks each kernel's failures (verdicts and
// metamorphic relations, through the judge) against the `expected` map stored in
// the file (kernel name -> list of failure kinds).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "judge/judge.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"

namespace wtcheck {
namespace {

std::vector<std::string> corpus_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(WTCHECK_SOURCE_DIR "/tests/corpus"))
    if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, KernelsGiveTheRecordedVerdicts) {
  const std::filesystem::path path = std::filesystem::path(WTCHECK_SOURCE_DIR "/tests/corpus") / GetParam();
  const Case c = load_case(path);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("expected")) << path;
  for (const auto& [name, verdicts] : j["expected"].items()) {
    const KernelInfo* k = find_kernel(name);
    ASSERT_NE(k, nullptr) << name;
    const FailureMask failed = judge_case(*k, c).failures;
    std::set<std::string> got, want;
    for (int v = 0; v < kFailureKinds; ++v)
      if ((failed >> v) & 1u) got.insert(failure_kind_name(v));
    for (const auto& v : verdicts) want.insert(v.get<std::string>());
    EXPECT_EQ(got, want) << name << " on " << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Corpus, ::testing::ValuesIn(corpus_files()),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 5);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace wtcheck
