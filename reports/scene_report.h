// The scene report, "wtcheck-scene-report/1", and its Markdown summary.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene_results.h"

namespace wtcheck {

inline constexpr const char* kSceneReportFormat = "wtcheck-scene-report/1";

// One results row (the scene report's, and the peer table's before its library fields).
nlohmann::json scene_row_to_json(const SceneRow& row);
nlohmann::json scene_report_to_json(const SceneResult& r);
std::string scene_summary(const SceneResult& r);

}  // namespace wtcheck
