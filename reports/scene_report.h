// The scene report, "wtcheck-scene-report/1", and its Markdown summary.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene_results.h"

namespace wtcheck {

inline constexpr const char* kSceneReportFormat = "wtcheck-scene-report/1";

nlohmann::json scene_report_to_json(const SceneResult& r);
std::string scene_summary(const SceneResult& r);

}  // namespace wtcheck
