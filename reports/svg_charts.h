// The two chart kinds of report.html, as inline SVG (no scripts, no external resources):
// small multiples of horizontal bars on a shared log axis, and a log-log scatter. Zero
// values are drawn on a "0" baseline outside the log range. Every data value is one
// element of class "mark" (zeros: "mark zero") with a <title> for hovering.
#pragma once

#include <string>
#include <vector>

namespace wtcheck::svg {

struct Bar {
  std::string label;  // left of the bar
  double value = 0;   // >= 0
  std::string value_text;  // right of the panel
  std::string color;
  std::string title;  // hover text
  bool emphasis = false;  // label in bold
};

struct BarPanel {
  std::string title;
  std::vector<Bar> bars;
};

struct BarChartStyle {
  std::string id;          // the svg's id
  std::string axis_title;  // under the panels
  std::string note;        // a line under the axis title (e.g. what bold means)
  std::string value_title;  // over the value column
  double width = 1240;  // of the whole chart
  int columns = 0;      // 0: three, or two when labels are long
  double min_positive = 1;  // the axis reaches down at least to here (e.g. one failure)
};

std::string log_bar_panels(const std::vector<BarPanel>& panels, const BarChartStyle& style);

struct Point {
  std::string label;
  double x = 0, y = 0;  // x > 0 (clamped otherwise), y >= 0
  std::string color;
  std::string title;
  bool emphasis = false;
};

struct ScatterStyle {
  std::string id, x_title, y_title;
  double min_positive_y = 1;
  double min_positive_x = 0;  // > 0: x may be 0, drawn on a baseline left of the log range
  std::string legend_title = "kernels";
};

std::string log_scatter(const std::vector<Point>& points, const ScatterStyle& style);

// A categorical colour for the i-th series (cycles after 20).
std::string series_color(std::size_t i);

}  // namespace wtcheck::svg
