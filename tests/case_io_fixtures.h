// Shared by the case-file tests (test_case_io.cpp, test_case_rejections.cpp): a temporary
// folder per test, a file writer and a valid hand-written case to break.
#pragma once

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace wtcheck::case_io_test {

namespace fs = std::filesystem;
using nlohmann::json;

// A temporary folder of this test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    std::string name = info ? info->name() : "x";
    for (char& c : name)  // parameterised names contain '/'
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    path_ = fs::temp_directory_path() /
            ("wtcheck_test_case_io_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << p;
}

// A valid hand-written case; tests break one field of it.
inline json valid_case_json() {
  return json::parse(R"({
    "format": "wtcheck-case/1",
    "ray": {"org": ["0.25", 0.25, "-0x1p+0"], "dir": [0, 0, "1"], "tnear": "0", "tfar": "inf"},
    "triangles": [[[0, 0, 0], ["1", "0", "0"], ["0x0p+0", "0x1p+0", 0]],
                  [[1, 0, 0], [0, 1, 0], [1, 1, 0]]],
    "topology": "shared_edge",
    "generator": "hand",
    "seed": 7,
    "index": 3
  })");
}

}  // namespace wtcheck::case_io_test
