// The sections of report.html (report_html.cpp assembles them), each a run of HTML
// built from the typed reports (report_inputs.h).
#pragma once

#include <string>

#include "reports/report_inputs.h"

namespace wtcheck::html {

std::string campaign_sections(const ReportInputs& in);  // the two charts per campaign, its table
std::string table2_section(const ReportInputs& in);     // paper-table.json and scene reports
std::string peers_section(const ReportInputs& in);      // peers.json: the ray casters people ship
std::string secondary_section(const ReportInputs& in);  // secondary_visibility rows: spawn policies
std::string claims_section(const ReportInputs& in);
std::string build_section(const ReportInputs& in);

// A paragraph saying that an input is missing and which command writes it.
std::string missing(const std::string& what, const std::string& command);
// "<code>text</code>", escaped.
std::string code(const std::string& text);

}  // namespace wtcheck::html
