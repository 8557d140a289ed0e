// The human-readable campaign summary: a table for the terminal and report.md.
#pragma once

#include <string>

#include "campaign/results.h"

namespace wtcheck {

std::string summary_table(const CampaignResult& r);  // plain text, one row per kernel x generator
std::string report_markdown(const CampaignResult& r);

}  // namespace wtcheck
