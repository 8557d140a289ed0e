// Reads a campaign report ("wtcheck-report/1") back into CampaignResult, for `wtcheck
// merge`, `--resume` and the report writers. Strict: a missing or mistyped field is an InputError naming the file and field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "campaign/results.h"

namespace wtcheck {

CampaignResult report_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace wtcheck
