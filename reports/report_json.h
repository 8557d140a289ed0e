// The campaign report, "wtcheck-report/1" (see docs/formats.md).
#pragma once

#include <nlohmann/json.hpp>

#include "campaign/results.h"

namespace wtcheck {

inline constexpr const char* kReportFormat = "wtcheck-report/1";

nlohmann::json report_to_json(const CampaignResult& r);

}  // namespace wtcheck
