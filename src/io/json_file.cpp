#include "io/json_file.h"

#include <fstream>
#include <sstream>
#include <string>

#include "io/input_error.h"

namespace wtcheck {

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for numbers that overflow a double (1e400).
    throw InputError(path.string(), "", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace wtcheck
