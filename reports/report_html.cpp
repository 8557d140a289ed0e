#include "reports/report_html.h"

#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck {

namespace {

constexpr const char* kPageStyle = R"css(
body{font-family:'DejaVu Sans',Arial,Helvetica,sans-serif;font-size:14px;color:#222;margin:24px auto;max-width:1280px;padding:0 16px;line-height:1.4}
h1{font-size:24px;margin-bottom:4px}h2{font-size:19px;border-bottom:1px solid #ccc;padding-bottom:3px;margin-top:36px}
h3{font-size:15px;margin-bottom:4px}h4{font-size:14px}
.meta,.sub{color:#555}.sub{font-size:11px;font-weight:normal}
.verdict{padding:10px 14px;border-radius:4px;font-size:16px;margin:14px 0}
.verdict.pass{background:#e6f4e6;border:1px solid #3a3}.verdict.fail{background:#fbe7e7;border:1px solid #c33}
.verdict.none{background:#f1f1f1;border:1px solid #999}.verdict ul{margin:6px 0 0 0;font-size:14px}
.missing{background:#fff8e1;border-left:4px solid #e0a800;padding:6px 10px}
table{border-collapse:collapse;margin:8px 0 12px 0;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 7px;vertical-align:top}th{background:#f3f3f3;text-align:left}
table.num td{text-align:right}table.num td:first-child{text-align:left}
td.text{text-align:left;max-width:640px}td.flags code{word-break:break-all}
tr.fail td{background:#fbe7e7}td.nonzero,tr.nonzero td{color:#b00}td.zero{color:#262}
.paper{color:#555}code{font-family:'DejaVu Sans Mono',monospace;font-size:12px}
.status{padding:0 5px;border-radius:3px;font-size:12px}.status.proved{background:#cfe8cf}.status.holds{background:#e3f1e3}
.status.refuted{background:#f6cccc}.status.measured{background:#dde6f4}
.chart-box{overflow-x:auto;margin:6px 0}svg.chart{max-width:100%;height:auto;background:#fff}
details{margin:6px 0}summary{cursor:pointer;color:#245}
)css";

std::string inputs_list(const ReportInputs& in) {
  std::string h = "<ul class=\"inputs\">";
  const auto add = [&](const auto& docs, const char* kind) {
    for (const auto& d : docs) h += fmt::format("<li>{}: {}</li>", kind, html::code(d.source));
  };
  add(in.campaigns, "campaign report");
  add(in.scenes, "scene report");
  add(in.paper_tables, "Table 2 (paper-table)");
  add(in.claims, "claims ledger");
  add(in.peers, "peer table");
  return h + "</ul>";
}

std::string verdict_box(const ReportInputs& in) {
  const Verdict v = overall_verdict(in);
  if (!v.gated)
    return "<div class=\"verdict none\"><b>No gate</b> in these inputs (<code>--gate</code> on <code>wtcheck "
           "campaign</code> or <code>wtcheck scene</code>).</div>";
  if (v.passed()) return "<div class=\"verdict pass\"><b>Gate passed</b>: no gated kernel has false negatives, cracks "
                         "or leaks, and no claim the watertight kernel depends on is refuted.</div>";
  std::string h = "<div class=\"verdict fail\"><b>Gate failed</b><ul>";
  for (const std::string& f : v.failures) h += "<li>" + xml_escape(f) + "</li>";
  return h + "</ul></div>";
}

}  // namespace

std::string report_html(const ReportInputs& in) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                  "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                  "<title>wtcheck report</title><style>";
  h += kPageStyle;
  h += "</style></head><body><h1>wtcheck report</h1>"
       "<p class=\"meta\">Watertight ray/triangle intersection (Woop, Benthin, Wald, JCGT 2013) checked against an "
       "exact oracle. Every number on this page comes from these inputs:</p>";
  h += inputs_list(in);
  h += verdict_box(in);
  h += html::campaign_sections(in);
  h += html::table2_section(in);
  h += html::peers_section(in);
  h += html::secondary_section(in);
  h += html::claims_section(in);
  h += html::build_section(in);
  h += "</body></html>\n";
  return h;
}

}  // namespace wtcheck
