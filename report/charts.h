// Charts of the report's pages drawn in the browser by Chart.js (Debian's libjs-chart.js, copied
// into the page's viewer/ folder; no network): each chart a <canvas> holding its figures as JSON,
// which viewer/charts.js draws with the values on hover (docs/design.md section 20). The pages keep
// a plain table of the same figures beside each chart, for a browser without scripts.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "render/heatmap.h"

namespace graspsim {

struct ChartSeries {
  std::string label;
  std::vector<double> values;       // one per label; NaN: no value (a gap)
  std::vector<std::string> notes;   // empty, or one per value: shown on hover after it
};

struct ChartSpec {
  std::string type{"bar"};          // "bar" or "line"
  std::string title;
  std::string x_title;
  std::string y_title;
  std::vector<std::string> labels;  // the x axis's categories
  std::vector<ChartSeries> series;
  double y_max{std::numeric_limits<double>::quiet_NaN()};  // NaN: the data's
  int digits{2};                    // of the values on hover
  int width{560};                   // canvas size (CSS pixels)
  int height{300};
};

// The chart's <canvas class="graspsim-chart" data-chart="...">. Throws std::logic_error for a
// type other than bar or line, or a series whose values (or notes) do not match the labels.
std::string ChartHtml(const ChartSpec& spec);

// A heatmap of `spec` (render/heatmap.h: values(row, col), row 0 at the bottom; NaN cells empty),
// its colour scale spec.value_min..value_max (NaN: the data's), each cell's value on hover.
std::string HeatmapChartHtml(const HeatmapSpec& spec, int width = 560, int height = 460);

// The status line #charts-status (data-state "ok" with data-charts and data-fewest-pixels once
// every chart is drawn, or "error") and the two scripts, from `viewer_dir` (relative to the page).
std::string ChartScriptsHtml(const std::string& viewer_dir = "viewer/");

}  // namespace graspsim
