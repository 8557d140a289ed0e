// report.html: one self-contained page (inline SVG and CSS, no scripts, nothing loaded
// from elsewhere) built from the typed reports (report_inputs.h): per generator, false negatives + cracks
// per million pairs for each kernel on a log scale; cost (ns per pair) against accuracy;
// the Table 2 reproduction; the claims ledger; the build flags of every input. A section
// whose input is missing says so and names the command that writes it.
#pragma once

#include <string>

#include "reports/report_inputs.h"

namespace wtcheck {

std::string report_html(const ReportInputs& in);

}  // namespace wtcheck
