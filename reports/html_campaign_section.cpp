// report.html, campaign part: per campaign report the failures chart (small multiples,
// one panel per generator), the cost-versus-accuracy scatter, and the tables behind them.
#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/svg_charts.h"
#include "reports/text_format.h"

namespace wtcheck::html {

namespace {

std::string failures_chart(const CampaignResult& r, std::size_t n, const std::vector<std::string>& kernels) {
  std::vector<svg::BarPanel> panels;
  std::uint64_t max_pairs = 1;
  const GateRule rule = r.gate_rule();
  for (const std::string& g : campaign_generators(r)) {
    svg::BarPanel p{g, {}};
    for (std::size_t k = 0; k < kernels.size(); ++k) {
      const ResultRow* row = find_result(r, kernels[k], g);
      if (!row) continue;
      const GatedFailures gf = gated_failures(row->counts, rule);
      const std::uint64_t pairs = row->counts.pairs, fn = gf.false_negatives, cr = gf.cracks;
      max_pairs = std::max(max_pairs, pairs);
      const double rate = per_million(gf.total(), pairs);
      p.bars.push_back({kernels[k], rate, short_number(rate), svg::series_color(k),
                        fmt::format("{} on {}: {} false negatives + {} cracks in {} pairs = {} per million pairs", kernels[k],
                                    g, group_digits(fn), group_digits(cr), group_digits(pairs), short_number(rate)),
                        is_gated(r, kernels[k])});
    }
    panels.push_back(std::move(p));
  }
  svg::BarChartStyle style;
  style.id = fmt::format("failures-chart-{}", n);
  style.axis_title = "false negatives + cracks per million pairs (log scale; 0 on the dashed baseline at the left)";
  style.note = "bold: gated kernels; the column on the right repeats each bar's value; hover a bar for the counts";
  style.value_title = "per million";
  style.min_positive = 1e6 / double(max_pairs);  // one failure in the largest row
  return svg::log_bar_panels(panels, style);
}

std::string cost_chart(std::size_t n, const std::vector<KernelTotals>& totals) {
  std::vector<svg::Point> points;
  std::uint64_t max_pairs = 1;
  for (std::size_t k = 0; k < totals.size(); ++k) {
    const KernelTotals& t = totals[k];
    max_pairs = std::max(max_pairs, t.pairs);
    const double rate = per_million(t.failures(), t.pairs);
    points.push_back({t.kernel, t.ns_per_pair(), rate, svg::series_color(k),
                      fmt::format("{}: {} ns per pair; {} false negatives + {} cracks in {} pairs = {} per million",
                                  t.kernel, short_number(t.ns_per_pair()), group_digits(t.gated_counts.false_negatives),
                                  group_digits(t.gated_counts.cracks), group_digits(t.pairs), short_number(rate)),
                      t.gated});
  }
  svg::ScatterStyle style;
  style.id = fmt::format("cost-chart-{}", n);
  style.x_title = "kernel time per pair, ns (log scale; mean over generators, weighted by pairs)";
  style.y_title = "false negatives + cracks per million pairs (log)";
  style.min_positive_y = 1e6 / double(max_pairs);
  return svg::log_scatter(points, style);
}

std::string totals_table(const std::vector<KernelTotals>& totals) {
  std::string h = "<table class=\"num\"><thead><tr><th>kernel</th><th>gated</th><th>pairs</th><th>false negatives</th>"
                  "<th>cracks</th><th>of them outside the premise</th><th>per million</th><th>worst generator</th>"
                  "<th>false positives</th><th>double hits</th><th>ns / pair</th></tr></thead><tbody>";
  for (const KernelTotals& t : totals) {
    const bool bad = t.failures() > 0;
    h += fmt::format("<tr{}><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                     "<td>{}</td><td>{}</td><td>{}</td></tr>",
                     bad && t.gated ? " class=\"fail\"" : "", code(t.kernel), t.gated ? "yes" : "",
                     group_digits(t.pairs), group_digits(t.false_negatives), group_digits(t.cracks),
                     group_digits(t.false_negatives_outside_premise + t.cracks_outside_premise),
                     short_number(per_million(t.failures(), t.pairs)),
                     t.worst_generator.empty() ? "" : xml_escape(t.worst_generator), group_digits(t.false_positives),
                     group_digits(t.double_hits), short_number(t.ns_per_pair()));
  }
  return h + "</tbody></table>";
}

std::string rows_table(const CampaignResult& r) {
  std::string h = "<details><summary>Every kernel x generator row</summary><table class=\"num\"><thead><tr>"
                  "<th>kernel</th><th>generator</th><th>pairs</th><th>pairs outside the premise</th>"
                  "<th>false negatives</th><th>of them outside</th><th>cracks</th><th>of them outside</th>"
                  "<th>false positives</th><th>double hits</th><th>single-hit violations</th><th>ns / pair</th></tr></thead><tbody>";
  const GateRule rule = r.gate_rule();
  for (const ResultRow& row : r.rows) {
    const Counts& c = row.counts;
    h += fmt::format("<tr{}><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                     "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                     gated_failures(c, rule).total() > 0 ? " class=\"nonzero\"" : "", code(row.kernel),
                     xml_escape(row.generator), group_digits(c.pairs), group_digits(c.pairs_outside_premise),
                     group_digits(c.false_negatives), group_digits(c.false_negatives_outside_premise),
                     group_digits(c.cracks), group_digits(c.cracks_outside_premise), group_digits(c.false_positives),
                     group_digits(c.double_hits), group_digits(c.single_hit_violations), short_number(row.ns_per_pair()));
  }
  h += "</tbody></table></details>";
  if (!r.failures.empty()) {
    h += fmt::format("<details><summary>Saved failing cases ({}; replay with <code>wtcheck replay FILE</code>, "
                     "paths relative to the report)</summary><ul>",
                     r.failures.size());
    for (const FailureRecord& f : r.failures)
      h += fmt::format("<li>{} {} ({}): {}</li>", code(f.kernel), xml_escape(f.verdict), xml_escape(f.generator),
                       code(f.file));
    h += "</ul></details>";
  }
  return h;
}

}  // namespace

std::string campaign_sections(const ReportInputs& in) {
  std::string h = "<section id=\"failures\"><h2>1. Failures per generator</h2>";
  std::string cost = "<section id=\"cost\"><h2>2. Cost versus accuracy</h2>";
  if (in.campaigns.empty()) {
    const std::string m = missing("a campaign report (report.json, \"wtcheck-report/1\")", "wtcheck campaign --out DIR");
    return h + m + "</section>" + cost + m + "</section>";
  }
  for (std::size_t n = 0; n < in.campaigns.size(); ++n) {
    const ReportDoc<CampaignResult>& d = in.campaigns[n];
    const CampaignResult& r = d.data;
    const std::vector<std::string> kernels = campaign_kernels(r);
    const std::vector<KernelTotals> totals = campaign_totals(r);
    std::vector<std::string> gated;
    for (const KernelTotals& t : totals)
      if (t.gated) gated.push_back(t.kernel);
    const std::string note = premise_note(r.gate_premise);
    const std::string heading = fmt::format(
        "<h3>Campaign {}</h3><p class=\"meta\">seed {}, {} cases per generator, {} s wall; gate: {}{}</p>", code(d.source),
        r.seed, group_digits(r.cases_per_generator), short_number(r.wall_seconds),
        gated.empty() ? std::string("none") : xml_escape(fmt::format("{}", fmt::join(gated, ", "))),
        note.empty() ? std::string() : "; <b>the gate counts failures " + xml_escape(note) +
                                           "</b>, and so do the charts");
    h += heading;
    h += "<p>Each panel is one generator; each bar is one kernel's <b>false negatives + cracks</b> (the counts the "
         "gate uses) per million pairs. False positives and double hits are in the table under the next chart.</p>";
    h += "<div class=\"chart-box\">" + failures_chart(r, n, kernels) + "</div>";
    cost += heading;
    cost += "<p>One point per kernel: its kernel time per pair against its false negatives + cracks per million pairs, "
            "both over all generators of the campaign. Kernels with none sit on the dashed 0 baseline.</p>";
    cost += "<div class=\"chart-box\">" + cost_chart(n, totals) + "</div>";
    cost += totals_table(totals) + rows_table(r);
  }
  return h + "</section>" + cost + "</section>";
}

}  // namespace wtcheck::html
