// Heatmap plots (the design sweep of the paper's Fig. 2): a matrix of values as coloured
// cells with tick labels, axis titles, a colour scale bar, a title and a marked best cell.
// Pure CPU raster drawing; text by Font.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "render/font.h"
#include "render/image.h"

namespace graspsim {

// The viridis colour map (perceptually uniform, colour-blind safe) at t in [0, 1] (clamped).
Color Viridis(double t);

struct HeatmapSpec {
  // values(row, col): row r is the r-th y tick, drawn from the bottom up; column c is the
  // c-th x tick, drawn left to right. NaN marks a cell without data (drawn grey).
  MatX values;
  std::vector<std::string> x_labels;  // one per column, or empty for none
  std::vector<std::string> y_labels;  // one per row, or empty for none
  std::string title;
  std::string x_title;
  std::string y_title;
  std::string scale_title;            // beside the colour bar
  double value_min{std::numeric_limits<double>::quiet_NaN()};  // colour scale; NaN = data min
  double value_max{std::numeric_limits<double>::quiet_NaN()};  // NaN = data max
  // Cell (row, col) to mark; unset = the largest value (first in row-major order on ties).
  std::optional<std::pair<int, int>> best;
  bool mark_best{true};
  bool annotate{true};                // print each value in its cell
  int decimals{2};                    // of the annotations and the scale's ticks
  int width{720};                     // image size (pixels)
  int height{600};
  double font_size_px{14.0};          // ticks and annotations; titles are larger
  Color background{1.0, 1.0, 1.0, 1.0};
  Color marker_color{0.90, 0.10, 0.10, 1.0};
  int marker_width_px{4};
  std::string font_path{kDefaultFontPath};
};

// Where RenderHeatmap put things (pixels of the returned image).
struct HeatmapLayout {
  PixelRect plot;       // the cells' area
  PixelRect colorbar;   // the colour bar
  int rows{0};
  int cols{0};
  std::optional<std::pair<int, int>> best;  // the cell marked, if any

  // Rectangle of cell (row, col); row 0 is the bottom row.
  PixelRect Cell(int row, int col) const;
};

// Draws the heatmap. Throws std::invalid_argument for an empty matrix, label counts that do
// not match it, a best cell outside it or an image too small for the layout.
Image RenderHeatmap(const HeatmapSpec& spec, HeatmapLayout* layout = nullptr);

}  // namespace graspsim
