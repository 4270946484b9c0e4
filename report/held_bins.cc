#include "report/held_bins.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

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

std::string HeldBinsSvg(const std::string& title, const std::string& figure, const std::vector<HeldBin>& bins) {
  const int bar = 70, gap = 20, left = 50, top = 40, height = 160, bottom = 50;
  const int width = left + static_cast<int>(bins.size()) * (bar + gap) + gap;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << top + height + bottom
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\">" << HtmlEscape(title) << "</text>\n";
  // Axis: held fraction 0..1.
  s << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << top + height
    << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top + height << "\" x2=\"" << width
    << "\" y2=\"" << top + height << "\" stroke=\"black\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double y = top + height - t * height / 4.0;
    s << "<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << Num(t / 4.0) << "</text>\n";
  }
  for (size_t i = 0; i < bins.size(); ++i) {
    const HeldBin& b = bins[i];
    const int x = left + gap + static_cast<int>(i) * (bar + gap);
    const double h = b.Fraction() * height;
    s << "<rect x=\"" << x << "\" y=\"" << top + height - h << "\" width=\"" << bar << "\" height=\"" << h
      << "\" fill=\"#4878a8\"/>\n";
    s << "<text x=\"" << x + bar / 2 << "\" y=\"" << top + height - h - 4 << "\" text-anchor=\"middle\">"
      << b.held << "/" << b.candidates << "</text>\n";
    s << "<text x=\"" << x + bar / 2 << "\" y=\"" << top + height + 16 << "\" text-anchor=\"middle\">"
      << HtmlEscape(Label(b, i + 1 == bins.size())) << "</text>\n";
  }
  s << "<text x=\"" << left + (width - left) / 2 << "\" y=\"" << top + height + 38 << "\" text-anchor=\"middle\">"
    << HtmlEscape(figure) << " (bars: held fraction)</text>\n</svg>\n";
  return s.str();
}

}  // namespace graspsim
