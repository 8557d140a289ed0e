// The files people read, rendered together from the reports (read from their JSON by
// report_inputs.h): report.md (short),
// report.html and junit.xml. `wtcheck campaign`, `wtcheck scene` and `wtcheck report`
// all go through here.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "reports/report_inputs.h"

namespace wtcheck {

// (file name, content) for report.md, report.html and junit.xml. Renders everything in
// memory first, so nothing is written when an input is bad.
std::vector<std::pair<std::string, std::string>> render_report_files(const ReportInputs& in);

// Writes the rendered files into `dir`, each atomically (write_file_atomic).
void write_report_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace wtcheck
