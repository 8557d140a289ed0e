// report.md: short enough for a pull-request comment. The gate verdict first, then one
// compact table per input (a row per kernel, not per kernel x generator), then where the
// full report is. Built from the typed reports (report_inputs.h).
#pragma once

#include <string>

#include "reports/report_inputs.h"

namespace wtcheck {

// `where` names the full report (e.g. "`report.html` beside this file").
std::string report_brief_markdown(const ReportInputs& in, const std::string& where);

}  // namespace wtcheck
