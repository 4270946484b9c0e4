// The held fraction against a continuous figure of the quasistatic analysis (the weight margin,
// the pose robustness), binned: for fidelity.md a table, for report.html a bar chart and a table.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace graspsim {

struct HeldBin {
  double lo{0.0};
  double hi{0.0};    // the last bin includes hi, the others end before it
  int candidates{0};
  int held{0};
  double Fraction() const { return candidates > 0 ? static_cast<double>(held) / candidates : 0.0; }
};

// Bins [edges[i], edges[i+1]) of (value, held) pairs, the last one closed; a value outside
// [edges.front(), edges.back()] goes to the nearest end bin. At least two edges, increasing.
std::vector<HeldBin> BinHeld(const std::vector<std::pair<double, bool>>& values, const std::vector<double>& edges);

// A markdown table: bin, candidates, held, held fraction.
std::string HeldBinsMarkdown(const std::string& figure, const std::vector<HeldBin>& bins);

// A bar chart of the held fraction per bin (report/charts.h: drawn by Chart.js, each bin's held /
// candidates on hover), with the same figures beneath it as an HTML table (the page without scripts).
std::string HeldBinsHtml(const std::string& title, const std::string& figure, const std::vector<HeldBin>& bins);

}  // namespace graspsim
