// The Gappa proofs in src/verify/gappa/: every script must be proved (exit 0, no error, no
// rewriting hint that Gappa could not check), and variants that claim too much must not be,
// which shows that a broken proof would fail this test.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace {

namespace fs = std::filesystem;
using wtcheck::testing::read_file;
using wtcheck::testing::shell_quote;

const fs::path kScriptDir = fs::path(WTCHECK_SOURCE_DIR) / "src" / "verify" / "gappa";

// Every script in kScriptDir; a new one must be added here so that it is run.
const std::vector<std::string> kScripts = {
    "shear_bound.g",
    "shear_bound_sharp.g",
    "shear_bound_subnormal.g",
    "appendix_b_rounding.g",
    "appendix_b_round_to_nearest.g",
    "appendix_b_error_term.g",
    "counterexamples.g",
    "det3_filter.g",
};

struct GappaResult {
  int code = -1;       // gappa's exit status; -1 when it did not exit normally
  std::string output;  // stdout and stderr together (Gappa reports on stderr)
};

fs::path temp_path(const std::string& stem, const std::string& ext) {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() /
         ("wtcheck_gappa_" + stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext);
}

GappaResult run_gappa(const fs::path& script) {
  const fs::path log = temp_path(script.stem().string(), ".log");
  std::string cmd = shell_quote(WTCHECK_GAPPA);
  cmd.append(" ").append(shell_quote(script.string())).append(" </dev/null >").append(shell_quote(log.string()));
  cmd.append(" 2>&1");
  const int status = std::system(cmd.c_str());
  GappaResult r;
  r.code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_file(log);
  fs::remove(log);
  return r;
}

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// Writes `text` with every line that contains `marker` replaced by `replacement` (empty: the
// line is dropped) to a temporary script; fails the test when no line contains it.
fs::path write_variant(const std::string& name, const std::string& marker, const std::string& replacement) {
  const std::string text = read_file(kScriptDir / name);
  std::string out;
  int changed = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    if (contains(line, marker)) {
      ++changed;
      if (!replacement.empty()) out.append(replacement).append("\n");
    } else {
      out.append(line).append("\n");
    }
    pos = end + 1;
  }
  EXPECT_GT(changed, 0) << "no line of " << name << " contains \"" << marker << "\"";
  const fs::path p = temp_path(fs::path(name).stem().string() + "_variant", ".g");
  std::ofstream(p, std::ios::binary) << out;
  return p;
}

class GappaScript : public ::testing::TestWithParam<std::string> {};

TEST_P(GappaScript, IsProved) {
  const fs::path script = kScriptDir / GetParam();
  ASSERT_TRUE(fs::exists(script)) << script;
  const GappaResult r = run_gappa(script);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "Error")) << r.output;
  EXPECT_FALSE(contains(r.output, "failed")) << r.output;
  // A rewriting hint that is not a field identity is used unchecked: it must not occur.
  EXPECT_FALSE(contains(r.output, "not trivially equal")) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Scripts, GappaScript, ::testing::ValuesIn(kScripts), [](const auto& info) {
  std::string n = info.param.substr(0, info.param.size() - 2);
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
});

TEST(GappaScripts, EveryScriptInTheFolderIsListed) {
  std::set<std::string> listed(kScripts.begin(), kScripts.end()), found;
  for (const auto& e : fs::directory_iterator(kScriptDir))
    if (e.path().extension() == ".g") found.insert(e.path().filename().string());
  EXPECT_EQ(found, listed);
}

// Negative controls: each variant states something false, so no sound prover can prove it.
// The variant keeps every hint (they stay field identities); only the claim changes.
void expect_not_proved(const std::string& name, const std::string& marker, const std::string& replacement) {
  const fs::path p = write_variant(name, marker, replacement);
  const GappaResult r = run_gappa(p);
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Error")) << r.output;
  fs::remove(p);
}

// Section 3.3 without the no-underflow hypothesis H3: false (counterexamples.g, case 1).
TEST(GappaNegative, ShearBoundWithoutNoUnderflowHypothesisIsNotProved) {
  expect_not_proved("shear_bound.g", "# H3 no-underflow hypothesis", "");
}

// The subnormal-safe bound with half the absolute term, 5 eps (...) + 2^-151: false, the
// counterexample's error is 2^-150.
TEST(GappaNegative, ShearBoundWithHalfTheAbsoluteTermIsNotProved) {
  expect_not_proved("shear_bound_subnormal.g", "c = 1b-126;", "c = 1b-127;");
}

// Up / Dn from 2^-127 on: false, Up(2^-127) = 2^-127 (counterexamples.g, case 2).
TEST(GappaNegative, RoundingWorkaroundDownToTwoToTheMinus127IsNotProved) {
  expect_not_proved("appendix_b_rounding.g", "{ a in [4194305b-149, 1b127]",
                    "{ a in [1b-127, 1b127] /\\ b in [-1b127, -4194305b-149]");
}

// The oracle's determinant filter without the no-underflow hypothesis on one product: false,
// the script's own example has the ratio -2^-15.
TEST(GappaNegative, DeterminantFilterWithoutNoUnderflowHypothesisIsNotProved) {
  expect_not_proved("det3_filter.g", "# H2 no underflow in b1 c2", "");
}

// Appendix B's per-ray term with the paper's full 5 eps: false (counterexamples.g, case 3).
TEST(GappaNegative, ErrorTermWithTheFullFiveEpsIsNotProved) {
  expect_not_proved("appendix_b_error_term.g", "/\\ G / N0 >= 10485755b-45",
                    "  /\\ G / N0 >= 5b-24 /\\ G / N1 >= 5b-24 }");
}

}  // namespace
