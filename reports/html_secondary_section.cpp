// report.html, section 5: secondary rays (the secondary_visibility rows of scene reports
// and peers.json): the self-hit rate against the skipped rate, one point per spawn policy,
// and the rows behind it.
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "reports/html_sections.h"
#include "reports/report_summary.h"
#include "reports/svg_charts.h"
#include "reports/text_format.h"

namespace wtcheck::html {
namespace {

struct PolicyTotals {
  std::uint64_t rays = 0, self = 0, skipped = 0;
};

std::string rows_table(const std::vector<const SceneRow*>& rows) {
  std::string h = "<table class=\"num\"><thead><tr><th>scene</th><th>ray caster</th><th>direction</th><th>policy</th>"
                  "<th>secondary rays</th><th>self hits</th><th>skipped hits</th><th>missed hits</th><th>false hits</th>"
                  "<th>origins inside</th><th>unspawned</th><th>Mrays/s</th></tr></thead><tbody>";
  for (const SceneRow* r : rows) {
    const bool bad = r->self_hits + r->skipped_hits + r->missed_hits + r->false_hits + r->origins_inside > 0;
    h += fmt::format(
        "<tr{}><td class=\"text\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{:.2f}</td></tr>",
        bad ? " class=\"nonzero\"" : "", xml_escape(r->scene), code(tracer_name(*r)), code(r->direction),
        code(r->policy), group_digits(r->secondary_rays), group_digits(r->self_hits), group_digits(r->skipped_hits),
        group_digits(r->missed_hits), group_digits(r->false_hits), group_digits(r->origins_inside),
        group_digits(r->unspawned), r->rays_per_second() / 1e6);
  }
  return h + "</tbody></table>";
}

}  // namespace

std::string secondary_section(const ReportInputs& in) {
  std::string h = "<section id=\"secondary\"><h2>5. Secondary rays</h2>";
  std::vector<const SceneRow*> rows;
  const auto add = [&](const std::vector<SceneRow>& from) {
    for (const SceneRow& r : from)
      if (r.judged_secondary) rows.push_back(&r);
  };
  for (const auto& d : in.scenes) add(d.data.rows);
  for (const auto& d : in.peers) add(d.data.rows);
  if (rows.empty())
    return h + missing("a scene report or peers.json with secondary_visibility rows",
                       "wtcheck scene scenes/secondary_far_sphere.json --out DIR") +
           "</section>";
  h += "<p>From each primary hit a ray caster reports, secondary rays spawned with each policy (docs/secondary.md) and "
       "judged against the exact line from the exact hit point. A self hit: a hit on the surface at the spawn point. A "
       "skipped hit: the line's first hit lies between the exact hit point and where the policy starts the ray. Each "
       "point is one policy, over every ray caster, direction and scene below (rates of the spawned rays; a policy "
       "that spawns nothing for a ray caster, normal_bound without a claimed bound, adds nothing).</p>";
  std::vector<std::string> order;
  std::map<std::string, PolicyTotals> totals;
  std::uint64_t max_rays = 1;
  for (const SceneRow* r : rows) {
    if (!totals.count(r->policy)) order.push_back(r->policy);
    PolicyTotals& t = totals[r->policy];
    t.rays += r->rays;
    t.self += r->self_hits;
    t.skipped += r->skipped_hits;
    max_rays = std::max(max_rays, t.rays);
  }
  std::vector<svg::Point> points;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const PolicyTotals& t = totals[order[i]];
    if (t.rays == 0) continue;
    const double self = 100.0 * double(t.self) / double(t.rays), skipped = 100.0 * double(t.skipped) / double(t.rays);
    points.push_back({order[i], skipped, self, svg::series_color(i),
                      fmt::format("{}: {} self hits and {} skipped hits in {} spawned rays", order[i],
                                  group_digits(t.self), group_digits(t.skipped), group_digits(t.rays)),
                      false});
  }
  svg::ScatterStyle style;
  style.id = "secondary-chart";
  style.x_title = "skipped hits, % of spawned rays (log scale; 0 on the dashed line at the left)";
  style.y_title = "self hits, % of spawned rays (log)";
  style.min_positive_y = style.min_positive_x = 100.0 / double(max_rays);
  style.legend_title = "spawn policies";
  h += "<div class=\"chart-box\">" + svg::log_scatter(points, style) + "</div>";
  h += "<details><summary>The rows behind the chart</summary>" + rows_table(rows) + "</details>";
  return h + "</section>";
}

}  // namespace wtcheck::html
