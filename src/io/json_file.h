// Reading a JSON input file: a missing file or invalid JSON is an InputError naming it.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace wtcheck {

nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace wtcheck
