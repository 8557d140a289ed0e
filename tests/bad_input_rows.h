// The rows of the bad-input suite (test_bad_input.cpp runs them; docs/bad_input.md lists
// them by name): each a command line, the inputs it needs, the words its message must hold.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wtcheck::testing {

namespace fs = std::filesystem;

enum class Out { folder, file, none };

struct Row {
  const char* name;
  // "@out" is replaced by the output path, "@in/" by the inputs' folder, "@fix/" by the
  // shared fixtures (fixtures()).
  std::vector<std::string> args;
  std::function<void(const fs::path& in)> setup;  // writes the inputs under in/
  std::vector<std::string> message;                                     // each must be in stderr
  Out out = Out::folder;
  bool memory_limited = false;
};

inline void PrintTo(const Row& r, std::ostream* os) { *os << r.name; }

// Shared by the rows that need them, made on first use: a real campaign report with saved
// failures (camp/) and a partial one (part/).

// Shared by the rows that need them, made on first use: a real campaign report with saved
// failures (camp/) and a partial one (part/). Defined in test_bad_input.cpp.
const fs::path& fixtures();

// The rows about command-line flags and case and scene files, and those about mesh files,
// reports, merge and plugins.
std::vector<Row> command_rows();
std::vector<Row> file_rows();

// Helpers the rows share (bad_input_rows.cpp).
inline bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }
void write(const fs::path& p, const std::string& text);
extern const std::function<void(const fs::path&)> no_setup;
std::function<void(const fs::path&)> file(const std::string& name, const std::string& text);
std::function<void(const fs::path&)> edited_report(const std::string& name, const std::string& source,
                                                   std::function<void(nlohmann::json&)> edit);
std::function<void(const fs::path&)> report_dir(const std::string& file, const std::string& text);
std::string case_with(const std::string& pointer, const std::string& value);
std::string scene_with(const std::string& pointer, const std::string& value);
std::string scene_of_mesh(const std::string& file);
std::string binary_ply(const std::string& count_type, std::uint32_t count);
std::vector<std::string> scene_args(std::vector<std::string> head);
std::vector<std::string> mesh_args(const std::string& file);
std::vector<std::string> verify_args(std::vector<std::string> extra);
extern const char* const kCase;
extern const char* const kScene;
extern const char* const kTetVertices;
extern const char* const kTetFaces;
extern const char* const kPlyHeader3;

}  // namespace wtcheck::testing
