// The case file format, "wtcheck-case/1" (see docs/formats.md). Floats are
// written as C99 hex-float strings, so a saved case replays bit-exactly.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/case.h"

namespace wtcheck {

inline constexpr const char* kCaseFormat = "wtcheck-case/1";

std::string hex_float(float f);  // "%a" of f, e.g. "0x1.8p+1", "inf"
nlohmann::json case_to_json(const Case& c);
// Throws InputError naming `source` and the offending field.
Case case_from_json(const nlohmann::json& j, const std::string& source);
Case load_case(const std::filesystem::path& path);
// Stable name derived from the geometry (ray and triangles), 16 hex digits.
std::string case_content_hash(const Case& c);

// Parses one float field: a hex or decimal string (strtof, correctly rounded) or
// a JSON number (through double). Non-finite values are rejected unless allowed.
float parse_float_field(const nlohmann::json& j, const std::string& source,
                        const std::string& field, bool allow_inf = false);

}  // namespace wtcheck
