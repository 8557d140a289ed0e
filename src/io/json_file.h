// Reading a JSON input file: a missing file or invalid JSON is an InputError naming it.
#pragma once

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace wtcheck {

nlohmann::json read_json_file(const std::filesystem::path& path);

// A non-negative integer, whether the JSON holds it as unsigned (parsed files) or as a
// signed value (documents built in memory).
inline bool is_count(const nlohmann::json& j) {
  return j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0);
}

}  // namespace wtcheck
