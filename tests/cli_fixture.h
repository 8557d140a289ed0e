// A test fixture that runs the built wtcheck binary in a fresh folder per test,
// capturing its exit code, stdout and stderr. Shared by the CLI test suites.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wtcheck::testing {

namespace fs = std::filesystem;

struct RunResult {
  int code = -1;  // exit status; -1 when the process did not exit normally
  std::string out, err;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    // Parameterised test names contain '/': keep the folder name flat.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    dir_ = fs::temp_directory_path() / ("wtcheck_test_" + name + "_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(std::random_device{}()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Runs wtcheck with `args` in the test's folder, no standard input.
  RunResult run(const std::vector<std::string>& args) {
    const int n = runs_++;
    const fs::path out = dir_ / ("stdout_" + std::to_string(n) + ".txt");
    const fs::path err = dir_ / ("stderr_" + std::to_string(n) + ".txt");
    // append(), not operator+: GCC 12 warns spuriously (-Wrestrict) on the chained form.
    std::string cmd = "cd ";
    cmd.append(shell_quote(dir_.string())).append(" && ").append(shell_quote(WTCHECK_BIN));
    for (const std::string& a : args) cmd.append(" ").append(shell_quote(a));
    cmd.append(" </dev/null >").append(shell_quote(out.string()));
    cmd.append(" 2>").append(shell_quote(err.string()));
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  const fs::path& dir() const { return dir_; }

 protected:
  fs::path dir_;

 private:
  int runs_ = 0;
};

}  // namespace wtcheck::testing
