// Reads a scene report ("wtcheck-scene-report/1") back into SceneResult, for `wtcheck
// merge` and the report writers. Strict: a missing or mistyped field is an InputError
// naming the file and field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/json_fields.h"
#include "scene/scene_results.h"

namespace wtcheck {

// One results row of a scene report or a peer table; `where` is its path ("results[3]").
SceneRow scene_row_from_json(const JsonFields& r, const nlohmann::json& row, const std::string& where);

SceneResult scene_report_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace wtcheck
