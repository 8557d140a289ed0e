// Parser target: the JSON reports. Every reader must reject bad input with an InputError
// only:
//  - the inputs of the files people read (reports/report_inputs.h: campaign and scene
//    reports, paper tables, claims ledgers, peer tables, told apart by "format", each read
//    by its format's strict reader), and once accepted, rendering report.md, report.html
//    and junit.xml from them (a document that reads must render);
//  - a campaign report read, written back as report.json and read again must not change
//    (`wtcheck merge` and `--resume` rely on it).
#include <cstdint>
#include <string_view>

#include "fuzz_finding.h"
#include "io/json_file.h"
#include "reports/claims_parse.h"
#include "reports/peers_parse.h"
#include "reports/report_files.h"
#include "reports/report_inputs.h"
#include "reports/report_json.h"
#include "reports/report_markdown.h"
#include "reports/report_parse.h"

namespace {

using namespace wtcheck;
using nlohmann::json;

constexpr const char* kSource = "fuzz-report.json";

void render_inputs(const json& j) {
  const auto f = j.is_object() ? j.find("format") : j.end();
  const std::string format = f != j.end() && f->is_string() ? f->get<std::string>() : "";
  ReportInputs in;
  if (format == kPaperTableFormat) {
    in.paper_tables.push_back({kSource, paper_table_from_json(j, kSource)});
  } else if (format == kClaimsFormat) {
    in.claims.push_back({kSource, ledger_from_json(j, kSource)});
  } else if (format == kPeersFormat) {
    in.peers.push_back({kSource, peers_from_json(j, kSource)});
  } else {
    add_report_json(in, j, kSource);
  }
  (void)render_report_files(in);
}

void merge_reader(const json& j) {
  const CampaignResult r = report_from_json(j, kSource);
  const json written = report_to_json(r);
  if (report_to_json(report_from_json(written, "written")) != written)
    fuzz::report_finding("report_file", "a campaign report read by merge changes when written and read back");
  (void)summary_table(r);
  (void)report_markdown(r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  json j;
  bool parsed = false;
  fuzz::expect_only_input_errors("report_file", [&] {
    j = parse_json_text(text, kSource);
    parsed = true;
  });
  if (!parsed) return 0;
  fuzz::expect_only_input_errors("report_file", [&] { render_inputs(j); });
  fuzz::expect_only_input_errors("report_file", [&] { merge_reader(j); });
  return 0;
}
