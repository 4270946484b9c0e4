#include "report/charts.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "report/html_escape.h"

namespace graspsim {
namespace {

using nlohmann::json;

json Value(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string Canvas(const json& spec, int width, int height) {
  return "<canvas class=\"graspsim-chart\" width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
         "\" data-chart=\"" + HtmlEscape(spec.dump()) + "\"></canvas>\n";
}

}  // namespace

std::string ChartHtml(const ChartSpec& spec) {
  if (spec.type != "bar" && spec.type != "line") throw std::logic_error("ChartHtml: type " + spec.type);
  json series = json::array();
  for (const ChartSeries& s : spec.series) {
    if (s.values.size() != spec.labels.size() || (!s.notes.empty() && s.notes.size() != spec.labels.size()))
      throw std::logic_error("ChartHtml: series " + s.label + " does not match the labels");
    json values = json::array();
    for (double v : s.values) values.push_back(Value(v));
    json one = {{"label", s.label}, {"values", values}};
    if (!s.notes.empty()) one["notes"] = s.notes;
    series.push_back(one);
  }
  json j = {{"type", spec.type}, {"title", spec.title}, {"x_title", spec.x_title}, {"y_title", spec.y_title},
            {"labels", spec.labels}, {"series", series}, {"digits", spec.digits}};
  if (std::isfinite(spec.y_max)) j["y_max"] = spec.y_max;
  return Canvas(j, spec.width, spec.height);
}

std::string HeatmapChartHtml(const HeatmapSpec& spec, int width, int height) {
  json rows = json::array();
  double lo = spec.value_min, hi = spec.value_max;
  const bool find_lo = !std::isfinite(lo), find_hi = !std::isfinite(hi);
  for (int r = 0; r < spec.values.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < spec.values.cols(); ++c) {
      const double v = spec.values(r, c);
      row.push_back(Value(v));
      if (!std::isfinite(v)) continue;
      if (find_lo && (!std::isfinite(lo) || v < lo)) lo = v;
      if (find_hi && (!std::isfinite(hi) || v > hi)) hi = v;
    }
    rows.push_back(row);
  }
  json j = {{"type", "heatmap"}, {"title", spec.title}, {"x_title", spec.x_title}, {"y_title", spec.y_title},
            {"x_labels", spec.x_labels}, {"y_labels", spec.y_labels}, {"values", rows},
            {"scale_title", spec.scale_title}, {"min", Value(lo)}, {"max", Value(hi)}};
  return Canvas(j, width, height);
}

std::string ChartScriptsHtml(const std::string& viewer_dir) {
  return "<p id=\"charts-status\" data-state=\"loading\">The charts need JavaScript; the tables show the same "
         "figures.</p>\n<script src=\"" + viewer_dir + "chart.min.js\"></script>\n<script src=\"" + viewer_dir +
         "charts.js\"></script>\n";
}

}  // namespace graspsim
