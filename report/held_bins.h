// The held fraction against a continuous figure of the quasistatic analysis (the weight margin,
// the pose robustness), binned: for fidelity.md a table, for report.html a bar chart drawn as SVG.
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

// An SVG bar chart (held fraction per bin, with each bin's count written above its bar).
std::string HeldBinsSvg(const std::string& title, const std::string& figure, const std::vector<HeldBin>& bins);

}  // namespace graspsim
