#include "reports/svg_charts.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/svg_axis.h"
#include "reports/text_format.h"

namespace wtcheck::svg {

namespace {

// Approximate text width at the charts' 11px sans-serif font (no font metrics without a
// browser; generous so that labels do not touch).
double text_width(const std::string& s, double font_px = 11) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xc0) != 0x80;  // UTF-8 code points
  return 0.6 * font_px * double(chars);
}

std::string truncated(const std::string& s, std::size_t max_chars) {
  if (s.size() <= max_chars) return s;
  return s.substr(0, max_chars - 1) + "\u2026";
}

std::string title_element(const std::string& t) { return t.empty() ? "" : "<title>" + xml_escape(t) + "</title>"; }

double max_positive(double a, double b) { return std::max(a, b); }

// The CSS of every chart, inside the svg so that a chart copied out still looks right.
constexpr const char* kChartStyle =
    "<style>text{font-family:'DejaVu Sans',Arial,Helvetica,sans-serif;font-size:11px;fill:#222}"
    ".ptitle{font-weight:bold;font-size:12px}.tick{font-size:10px;fill:#444}.axis-title{font-size:12px}"
    ".note{font-size:11px;fill:#555}.emph{font-weight:bold}.value{font-size:10px;fill:#333}"
    ".grid{stroke:#ddd;stroke-width:1}.axis{stroke:#555;stroke-width:1}"
    ".zero-line{stroke:#999;stroke-width:1;stroke-dasharray:3,3}.leader{stroke:#999;stroke-width:0.7}"
    ".mark{stroke:#333;stroke-width:0.5}.zero{stroke-width:1.2}</style>";

}  // namespace

std::string series_color(std::size_t i) {
  // 20 colours in an order where neighbours differ (the Tableau 10, then darker or more
  // saturated hues that stay apart from the first ten).
  static const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
                                        "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#ad494a", "#637939", "#e7969c",
                                        "#7b4173", "#a55194", "#111111", "#f0027f", "#00a087", "#b15928"};
  return kColors[i % std::size(kColors)];
}

std::string log_bar_panels(const std::vector<BarPanel>& panels, const BarChartStyle& style) {
  constexpr double kGap = 22, kMargin = 10, kRowH = 15, kBarH = 10, kTitleH = 24, kAxisH = 30;
  constexpr std::size_t kMaxLabel = 34;
  std::size_t rows_per_panel = 0;
  double label_w = 60, value_w = 44, lo_v = style.min_positive, hi_v = style.min_positive * 10;
  for (const BarPanel& p : panels) {
    rows_per_panel = std::max(rows_per_panel, p.bars.size());
    for (const Bar& b : p.bars) {
      label_w = std::max(label_w, text_width(truncated(b.label, kMaxLabel)) + 10);
      value_w = std::max(value_w, text_width(b.value_text, 10) + 8);
      if (b.value > 0) {
        lo_v = std::min(lo_v, b.value);
        hi_v = max_positive(hi_v, b.value);
      }
    }
  }
  // Three panels a row, or two when the labels would leave the bars too little room.
  const int wanted = style.columns > 0 ? style.columns : label_w > 150 ? 2 : 3;
  const int columns = std::max(1, std::min(wanted, int(panels.size())));
  const double panel_w = (style.width - 2 * kMargin - (wanted - 1) * kGap) / wanted;
  const double panel_h = kTitleH + double(rows_per_panel) * kRowH + kAxisH;
  const int panel_rows = int((panels.size() + std::size_t(columns) - 1) / std::size_t(columns));
  const double width = 2 * kMargin + columns * panel_w + (columns - 1) * kGap;
  const double footer = style.note.empty() ? 30 : 46;
  const double height = kMargin + panel_rows * (panel_h + kGap) + footer;
  std::size_t marks = 0;
  for (const BarPanel& p : panels) marks += p.bars.size();

  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{}\" class=\"chart\" data-marks=\"{}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "width=\"{:.0f}\" role=\"img\" aria-label=\"{}\">",
      xml_escape(style.id), marks, width, height, width, xml_escape(style.axis_title));
  s += kChartStyle;
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    const BarPanel& p = panels[pi];
    const double px = kMargin + double(pi % std::size_t(columns)) * (panel_w + kGap);
    const double py = kMargin + double(pi / std::size_t(columns)) * (panel_h + kGap);
    const double zero_px = px + label_w + 4;
    const LogAxis axis = log_axis(lo_v, hi_v, zero_px, zero_px + 22, px + panel_w - value_w - 10);
    const double top = py + kTitleH, bottom = py + kTitleH + double(p.bars.size()) * kRowH + 4;
    s += "<g class=\"panel\">";
    s += text(px, py + 14, p.title, "ptitle");
    s += text(px + panel_w - 2, py + 14, style.value_title, "tick", "end");
    for (double t : labelled_ticks(axis, 34)) {
      const double x = axis.pos(t);
      s += line(x, top - 2, x, bottom, "grid");
      s += line(x, bottom, x, bottom + 4, "axis");
      s += text(x, bottom + 15, tick_label(t), "tick", "middle");
    }
    s += line(zero_px, top - 2, zero_px, bottom, "zero-line");
    s += line(zero_px, bottom, zero_px, bottom + 4, "axis");
    s += text(zero_px, bottom + 15, "0", "tick", "middle");
    s += line(axis.lo_px, bottom, axis.hi_px, bottom, "axis");  // the gap before it marks the break
    for (std::size_t bi = 0; bi < p.bars.size(); ++bi) {
      const Bar& b = p.bars[bi];
      const double y = top + double(bi) * kRowH;
      s += text(zero_px - 6, y + kBarH - 1, truncated(b.label, kMaxLabel), b.emphasis ? "emph" : "", "end");
      if (b.value > 0) {
        s += fmt::format("<rect class=\"mark\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.0f}\" fill=\"{}\">{}</rect>",
                         zero_px, y, std::max(1.0, axis.pos(b.value) - zero_px), kBarH, b.color, title_element(b.title));
      } else {
        s += fmt::format("<circle class=\"mark zero\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#fff\" stroke=\"{}\">{}</circle>",
                         zero_px, y + kBarH / 2, b.color, title_element(b.title));
      }
      s += text(px + panel_w - 2, y + kBarH - 1, b.value_text, "value", "end");
    }
    s += "</g>";
  }
  const double fy = kMargin + panel_rows * (panel_h + kGap) + 8;
  s += text(width / 2, fy, style.axis_title, "axis-title", "middle");
  if (!style.note.empty()) s += text(width / 2, fy + 16, style.note, "note", "middle");
  return s + "</svg>";
}

namespace {

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

}  // namespace

std::string log_scatter(const std::vector<Point>& points, const ScatterStyle& style) {
  constexpr double kW = 940, kH = 500, kLeft = 74, kRight = 700, kTop = 20, kBottom = 436;
  const bool zero_x = style.min_positive_x > 0;
  double lo_x = zero_x ? style.min_positive_x : 1, hi_x = zero_x ? style.min_positive_x * 10 : 10;
  double lo_y = style.min_positive_y, hi_y = style.min_positive_y * 10;
  bool first_x = !zero_x;
  for (const Point& p : points) {
    if (p.x > 0) {
      lo_x = first_x ? p.x : std::min(lo_x, p.x);
      hi_x = first_x ? p.x : std::max(hi_x, p.x);
      if (zero_x) lo_x = std::min(lo_x, style.min_positive_x);
      first_x = false;
    }
    if (p.y > 0) {
      lo_y = std::min(lo_y, p.y);
      hi_y = std::max(hi_y, p.y);
    }
  }
  const LogAxis xa = zero_x ? log_axis(lo_x, hi_x, kLeft + 10, kLeft + 40, kRight - 12)
                            : log_axis(lo_x, hi_x, kLeft, kLeft + 12, kRight - 12);
  const LogAxis ya = log_axis(lo_y, hi_y, kBottom - 10, kBottom - 38, kTop + 6);
  const double height = std::max(kH, kTop + 30 + 15 * double(points.size()));  // room for the legend
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{}\" class=\"chart\" data-marks=\"{}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "width=\"{:.0f}\" role=\"img\" aria-label=\"{} against {}\">",
      xml_escape(style.id), points.size(), kW, height, kW, xml_escape(style.y_title), xml_escape(style.x_title));
  s += kChartStyle;
  // Grid, axes, ticks.
  for (double t : labelled_ticks(xa, 40)) {
    const double x = xa.pos(t);
    s += line(x, kTop, x, kBottom, "grid");
    s += line(x, kBottom, x, kBottom + 5, "axis");
    s += text(x, kBottom + 18, tick_label(t), "tick", "middle");
  }
  for (double t : labelled_ticks(ya, 22)) {
    const double y = ya.pos(t);
    s += line(kLeft, y, kRight, y, "grid");
    s += line(kLeft - 5, y, kLeft, y, "axis");
    s += text(kLeft - 8, y + 4, tick_label(t), "tick", "end");
  }
  if (xa.hi - xa.lo <= 3)  // unlabelled minor ticks at 2..9 times each decade
    for (int k = xa.lo; k < xa.hi; ++k)
      for (int m = 2; m <= 9; ++m) {
        const double x = xa.pos(m * std::pow(10.0, k));
        s += line(x, kBottom, x, kBottom + 3, "axis");
      }
  s += line(kLeft, ya.zero_px, kRight, ya.zero_px, "zero-line");
  s += line(kLeft - 5, ya.zero_px, kLeft, ya.zero_px, "axis");
  s += text(kLeft - 8, ya.zero_px + 4, "0", "tick", "end");
  s += line(kLeft, ya.lo_px + 8, kLeft, kTop, "axis");  // broken below: the 0 baseline is not on the log scale
  if (zero_x) {
    s += line(xa.zero_px, kTop, xa.zero_px, kBottom, "zero-line");
    s += text(xa.zero_px, kBottom + 18, "0", "tick", "middle");
  }
  s += line(kLeft, kBottom, kRight, kBottom, "axis");
  s += text((kLeft + kRight) / 2, kBottom + 40, style.x_title, "axis-title", "middle");
  s += fmt::format("<text class=\"axis-title\" text-anchor=\"middle\" transform=\"translate(18 {:.1f}) rotate(-90)\">{}</text>",
                   (kTop + kBottom) / 2, xml_escape(style.y_title));

  // Points, then labels placed where they overlap neither points nor other labels.
  std::vector<Box> taken;
  std::vector<std::pair<double, double>> at;
  for (const Point& p : points) {
    const double x = xa.pos(p.x > 0 || zero_x ? p.x : std::pow(10.0, xa.lo)), y = ya.pos(p.y);
    at.emplace_back(x, y);
    taken.push_back({x - 6, y - 6, x + 6, y + 6});
    s += fmt::format("<circle class=\"mark{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5.5\" fill=\"{}\">{}</circle>",
                     p.y > 0 ? "" : " zero", x, y, p.color, title_element(p.title));
  }
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[a].second < at[b].second; });
  for (std::size_t i : order) {
    const auto [x, y] = at[i];
    const std::string label = truncated(points[i].label, 28);
    const double w = text_width(label);
    bool placed = false;
    for (int step = 0; step < 9 && !placed; ++step) {
      const double dy = (step % 2 ? -1.0 : 1.0) * double((step + 1) / 2) * 13.0;
      for (int side = 0; side < 2 && !placed; ++side) {
        const double lx = side == 0 ? x + 9 : x - 9 - w, ly = y + 4 + dy;
        const Box b{lx - 1, ly - 10, lx + w + 1, ly + 3};
        if (b.x0 < kLeft + 2 || b.x1 > kRight + 4 || b.y0 < kTop - 12 || b.y1 > kBottom - 2) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b); })) continue;
        taken.push_back(b);
        if (dy != 0) s += line(x, y, side == 0 ? lx - 1 : lx + w + 1, ly - 4, "leader");
        s += text(lx, ly, label, points[i].emphasis ? "emph" : "");
        placed = true;
      }
    }
  }
  // The legend: every point by colour, whether or not its label fitted beside it.
  s += text(kRight + 24, kTop + 4, style.legend_title, "ptitle");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double y = kTop + 22 + double(i) * 15;
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4.5\" fill=\"{}\" stroke=\"#333\" stroke-width=\"0.5\"/>",
                     kRight + 30, y - 4, points[i].color);
    s += text(kRight + 40, y, truncated(points[i].label, 34), points[i].emphasis ? "emph" : "");
  }
  return s + "</svg>";
}

}  // namespace wtcheck::svg
