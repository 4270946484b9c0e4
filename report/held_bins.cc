#include "report/held_bins.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "report/charts.h"
#include "report/html_escape.h"

namespace graspsim {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

std::string Label(const HeldBin& b, bool last) { return "[" + Num(b.lo) + ", " + Num(b.hi) + (last ? "]" : ")"); }

}  // namespace

std::vector<HeldBin> BinHeld(const std::vector<std::pair<double, bool>>& values, const std::vector<double>& edges) {
  if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end()) ||
      std::adjacent_find(edges.begin(), edges.end()) != edges.end())
    throw std::logic_error("BinHeld: at least two increasing edges");
  std::vector<HeldBin> bins(edges.size() - 1);
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    bins[i].lo = edges[i];
    bins[i].hi = edges[i + 1];
  }
  for (const auto& [value, held] : values) {
    const std::ptrdiff_t found = std::upper_bound(edges.begin(), edges.end(), value) - edges.begin() - 1;
    const size_t i = static_cast<size_t>(std::clamp<std::ptrdiff_t>(found, 0, static_cast<std::ptrdiff_t>(bins.size()) - 1));
    bins[i].candidates++;
    bins[i].held += held;
  }
  return bins;
}

std::string HeldBinsMarkdown(const std::string& figure, const std::vector<HeldBin>& bins) {
  std::ostringstream s;
  s << "| " << figure << " | candidates | held | held fraction |\n|---|---|---|---|\n";
  for (size_t i = 0; i < bins.size(); ++i) {
    const HeldBin& b = bins[i];
    char frac[16];
    std::snprintf(frac, sizeof(frac), "%.2f", b.Fraction());
    s << "| " << Label(b, i + 1 == bins.size()) << " | " << b.candidates << " | " << b.held << " | "
      << (b.candidates > 0 ? frac : "-") << " |\n";
  }
  return s.str();
}

std::string HeldBinsHtml(const std::string& title, const std::string& figure, const std::vector<HeldBin>& bins) {
  ChartSpec chart;
  chart.title = title;
  chart.x_title = figure;
  chart.y_title = "held fraction";
  chart.y_max = 1.0;
  ChartSeries held{"held fraction", {}, {}};
  std::ostringstream table;
  table << "<table><tr><th>" << HtmlEscape(figure) << "</th><th>candidates</th><th>held</th><th>held fraction</th></tr>\n";
  for (size_t i = 0; i < bins.size(); ++i) {
    const HeldBin& b = bins[i];
    const std::string label = Label(b, i + 1 == bins.size());
    char frac[16];
    std::snprintf(frac, sizeof(frac), "%.2f", b.Fraction());
    chart.labels.push_back(label);
    held.values.push_back(b.candidates > 0 ? b.Fraction() : std::numeric_limits<double>::quiet_NaN());
    held.notes.push_back(std::to_string(b.held) + "/" + std::to_string(b.candidates) + " held");
    table << "<tr><td>" << HtmlEscape(label) << "</td><td>" << b.candidates << "</td><td>" << b.held << "</td><td>"
          << (b.candidates > 0 ? frac : "-") << "</td></tr>\n";
  }
  chart.series.push_back(std::move(held));
  table << "</table>\n";
  return "<div class=\"chart\">" + ChartHtml(chart) + table.str() + "</div>\n";
}

}  // namespace graspsim
