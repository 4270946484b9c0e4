#include "report/sweep_outputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "render/heatmap.h"
#include "report/charts.h"
#include "report/grasp_viewer.h"
#include "report/html_escape.h"
#include "render/png.h"
#include "experiment/sweep_state.h"

namespace graspsim {
namespace {

using nlohmann::json;


}  // namespace

SweepSummary WriteSweepOutputs(const std::vector<SweepCell>& cells, const SweepOptions& options,
                               double wall_seconds, const std::vector<SweepFailure>& failed) {
  const std::vector<double> trs = options.torque.Values(), srs = options.stiffness.Values();
  std::vector<std::string> objects;
  for (const SweepCell& c : cells)
    if (std::find(objects.begin(), objects.end(), c.object) == objects.end()) objects.push_back(c.object);
  auto index = [&](const std::vector<double>& v, double x) {
    for (size_t i = 0; i < v.size(); ++i)
      if (std::abs(v[i] - x) < 1e-9) return static_cast<int>(i);
    return -1;
  };
  // counts[o](row = stiffness, col = torque), normalized per object by its maximum.
  std::map<std::string, MatX> counts;
  for (const std::string& o : objects) counts[o] = MatX::Zero(srs.size(), trs.size());
  for (const SweepCell& c : cells) counts[c.object](index(srs, c.stiffness_ratio), index(trs, c.torque_ratio)) = c.stable;
  MatX average = MatX::Zero(srs.size(), trs.size());
  std::map<std::string, MatX> normalized;
  for (const std::string& o : objects) {
    const double max = counts[o].maxCoeff();
    normalized[o] = max > 0 ? MatX(counts[o] / max) : MatX(counts[o]);
    average += normalized[o] / static_cast<double>(objects.size());
  }
  SweepSummary summary;
  Eigen::Index br = 0, bc = 0;
  summary.best_average = average.maxCoeff(&br, &bc);
  summary.best_torque_ratio = trs[bc];
  summary.best_stiffness_ratio = srs[br];

  std::ostringstream csv;
  csv << "object,torque_ratio,stiffness_ratio,stable,candidates,normalized\n";
  for (const SweepCell& c : cells) {
    const double max = counts[c.object].maxCoeff();
    csv << c.object << "," << FormatRatio(c.torque_ratio) << "," << FormatRatio(c.stiffness_ratio) << "," << c.stable << ","
        << c.candidates << "," << (max > 0 ? c.stable / max : 0.0) << "\n";
  }
  WriteFileAtomic(options.out_dir + "/sweep.csv", csv.str());

  json jcells = json::array();
  for (const SweepCell& c : cells) jcells.push_back(json::parse(CellJsonText(c)));
  json javg = json::array();
  for (int r = 0; r < average.rows(); ++r)
    for (int c = 0; c < average.cols(); ++c)
      javg.push_back({{"torque_ratio", trs[c]}, {"stiffness_ratio", srs[r]}, {"average", average(r, c)}});
  json best = {{"torque_ratio", summary.best_torque_ratio}, {"stiffness_ratio", summary.best_stiffness_ratio},
               {"average_normalized", summary.best_average}};
  json jout = {{"software", {{"name", "graspsim"}, {"version", GRASPSIM_VERSION}}},
               {"torque", options.torque.ToString()}, {"stiffness", options.stiffness.ToString()},
               {"candidates_per_object", options.candidates}, {"objects", objects}, {"cells", jcells},
               {"average", javg}, {"best", best}, {"paper_best", {{"torque_ratio", 0.6}, {"stiffness_ratio", 0.3}}},
               {"timing", {{"wall_seconds", wall_seconds}}}};
  if (!failed.empty()) {
    json jfailed = json::array();
    for (const SweepFailure& f : failed) jfailed.push_back({{"object", f.object}, {"message", f.message}});
    jout["failed"] = jfailed;
  }
  WriteFileAtomic(options.out_dir + "/sweep.json", jout.dump(1) + "\n");

  // Each heatmap as a PNG and, in sweep.html, as a chart (each cell's value on hover) above a table.
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>graspsim: design sweep</title>"
       << "<style>body { font-family: DejaVu Sans, Helvetica, Arial, sans-serif; margin: 2em; color: #222; } "
          "table { border-collapse: collapse; margin: 0.5em 0 2em; } th, td { border: 1px solid #bbb; padding: 3px 8px; "
          "text-align: right; } th { background: #eee; }</style>"
       << PageErrorHookHtml() << "</head><body>\n<h1>graspsim: design sweep</h1>\n<p>Data: <a href=\"sweep.csv\">"
       << "sweep.csv</a>, <a href=\"sweep.json\">sweep.json</a>, <a href=\"best.txt\">best.txt</a>. Each object's "
       << "stable grasps normalized to its maximum, over torque ratio (columns) and stiffness ratio (rows).</p>\n";
  auto heatmap = [&](const MatX& values, const std::string& title, const std::string& file) {
    HeatmapSpec spec;
    spec.values = values;
    for (double t : trs) spec.x_labels.push_back(FormatRatio(t));
    for (double s : srs) spec.y_labels.push_back(FormatRatio(s));
    spec.title = title;
    spec.x_title = "torque ratio r_distal / r_proximal";
    spec.y_title = "stiffness ratio k_distal / k_proximal";
    spec.scale_title = "stable grasps / object maximum";
    spec.value_min = 0.0;
    spec.value_max = 1.0;
    WritePng(RenderHeatmap(spec), options.out_dir + "/" + file);
    page << "<h2>" << HtmlEscape(title) << "</h2>\n" << HeatmapChartHtml(spec) << "<p><a href=\"" << file << "\">"
         << file << "</a></p>\n<table><tr><th>stiffness \\ torque</th>";
    for (const std::string& x : spec.x_labels) page << "<th>" << HtmlEscape(x) << "</th>";
    page << "</tr>\n";
    for (int r = static_cast<int>(values.rows()) - 1; r >= 0; --r) {  // the top row first, as drawn
      page << "<tr><th>" << HtmlEscape(spec.y_labels[r]) << "</th>";
      for (int c = 0; c < values.cols(); ++c) {
        char cell[32];
        std::snprintf(cell, sizeof(cell), "%.3f", values(r, c));
        page << "<td>" << (std::isfinite(values(r, c)) ? cell : "-") << "</td>";
      }
      page << "</tr>\n";
    }
    page << "</table>\n";
  };
  for (const std::string& o : objects)
    heatmap(normalized[o], o + ": stable grasps (max " + std::to_string(static_cast<int>(counts[o].maxCoeff())) +
                               " of " + std::to_string(options.candidates) + ")",
            "heatmap_" + o + ".png");
  heatmap(average, "average over " + std::to_string(objects.size()) + " objects: best torque " +
                       FormatRatio(summary.best_torque_ratio) + ", stiffness " + FormatRatio(summary.best_stiffness_ratio),
          "heatmap_average.png");
  page << ChartScriptsHtml() << "</body></html>\n";
  WriteReportScripts(options.out_dir, /*viewer=*/false);
  WriteFileAtomic(options.out_dir + "/sweep.html", page.str());
  std::string failures;
  for (const SweepFailure& f : failed) failures += "not run (failed to load): " + f.object + ": " + f.message + "\n";
  WriteFileAtomic(options.out_dir + "/best.txt",
                  "best design (average of per-object normalized counts): torque ratio " +
                      FormatRatio(summary.best_torque_ratio) + ", stiffness ratio " + FormatRatio(summary.best_stiffness_ratio) +
                      " (average " + FormatRatio(summary.best_average) + "); the paper: torque 0.6, stiffness 0.3\n" + failures);
  return summary;
}

}  // namespace graspsim
