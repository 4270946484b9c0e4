#include "render/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace graspsim {
namespace {

// A text style of the given size, colour and alignment (rotated when `vertical`).
TextStyle Style(double size_px, const Color& color, HAlign h, VAlign v, bool vertical = false) {
  TextStyle s;
  s.size_px = size_px;
  s.color = color;
  s.halign = h;
  s.valign = v;
  s.vertical = vertical;
  return s;
}

std::string FormatValue(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", std::clamp(decimals, 0, 10), v);
  return buffer;
}

double Luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

int MaxWidth(const Font& font, const std::vector<std::string>& labels, double size) {
  int w = 0;
  for (const auto& s : labels) w = std::max(w, font.Measure(s, size).width);
  return w;
}

}  // namespace

Color Viridis(double t) {
  // matplotlib's viridis sampled at t = 0, 0.1, ..., 1, interpolated linearly.
  static const int kStops[11][3] = {{68, 1, 84},    {72, 36, 117},  {65, 68, 135},
                                    {53, 95, 141},  {42, 120, 142}, {33, 145, 140},
                                    {34, 168, 132}, {68, 191, 112}, {122, 209, 81},
                                    {189, 223, 38}, {253, 231, 37}};
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * 10.0;
  const int i = std::min(static_cast<int>(t), 9);
  const double f = t - i;
  const Color a = Rgb8(kStops[i][0], kStops[i][1], kStops[i][2]);
  const Color b = Rgb8(kStops[i + 1][0], kStops[i + 1][1], kStops[i + 1][2]);
  return Mix(a, b, f);
}

PixelRect HeatmapLayout::Cell(int row, int col) const {
  const int cw = cols > 0 ? plot.width / cols : 0;
  const int ch = rows > 0 ? plot.height / rows : 0;
  return {plot.x + col * cw, plot.y + (rows - 1 - row) * ch, cw, ch};
}

Image RenderHeatmap(const HeatmapSpec& spec, HeatmapLayout* layout_out) {
  const int rows = static_cast<int>(spec.values.rows());
  const int cols = static_cast<int>(spec.values.cols());
  if (rows == 0 || cols == 0) throw std::invalid_argument("RenderHeatmap: empty value matrix");
  if (!spec.x_labels.empty() && static_cast<int>(spec.x_labels.size()) != cols) {
    throw std::invalid_argument("RenderHeatmap: " + std::to_string(spec.x_labels.size()) +
                                " x labels for " + std::to_string(cols) + " columns");
  }
  if (!spec.y_labels.empty() && static_cast<int>(spec.y_labels.size()) != rows) {
    throw std::invalid_argument("RenderHeatmap: " + std::to_string(spec.y_labels.size()) +
                                " y labels for " + std::to_string(rows) + " rows");
  }
  if (spec.best && (spec.best->first < 0 || spec.best->first >= rows || spec.best->second < 0 ||
                    spec.best->second >= cols)) {
    throw std::invalid_argument("RenderHeatmap: best cell outside the matrix");
  }

  // Colour scale and best cell.
  double lo = spec.value_min, hi = spec.value_max;
  std::optional<std::pair<int, int>> best = spec.best;
  double best_value = -std::numeric_limits<double>::infinity();
  double data_lo = std::numeric_limits<double>::infinity(), data_hi = -data_lo;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double v = spec.values(r, c);
      if (!std::isfinite(v)) continue;
      data_lo = std::min(data_lo, v);
      data_hi = std::max(data_hi, v);
      if (!spec.best && v > best_value) {
        best_value = v;
        best = std::make_pair(r, c);
      }
    }
  }
  if (std::isnan(lo)) lo = std::isfinite(data_lo) ? data_lo : 0.0;
  if (std::isnan(hi)) hi = std::isfinite(data_hi) ? data_hi : 1.0;
  if (!spec.mark_best) best.reset();
  auto scale = [&](double v) { return hi > lo ? (v - lo) / (hi - lo) : 0.5; };

  const Font font(spec.font_path);
  const double fs = spec.font_size_px, title_fs = 1.35 * fs, axis_fs = 1.1 * fs;
  const int pad = 12, gap = 6, bar_gap = 18, bar_width = 18;
  const int title_h = spec.title.empty() ? 0 : font.Measure(spec.title, title_fs).height + pad;
  const int axis_h = font.Measure("Ag", axis_fs).height;
  const int tick_h = font.Measure("Ag", fs).height;
  const int y_tick_w = MaxWidth(font, spec.y_labels, fs);
  std::vector<std::string> bar_labels;
  const int kBarTicks = 5;
  for (int k = 0; k < kBarTicks; ++k) {
    bar_labels.push_back(FormatValue(lo + (hi - lo) * k / (kBarTicks - 1), spec.decimals));
  }
  const int bar_label_w = MaxWidth(font, bar_labels, fs);

  const int left = pad + (spec.y_title.empty() ? 0 : axis_h + pad) +
                   (spec.y_labels.empty() ? 0 : y_tick_w + gap);
  const int right = bar_gap + bar_width + gap + bar_label_w +
                    (spec.scale_title.empty() ? 0 : gap + axis_h) + pad;
  const int top = pad + title_h;
  const int bottom = pad + (spec.x_labels.empty() ? 0 : tick_h + gap) +
                     (spec.x_title.empty() ? 0 : axis_h + gap);
  const int avail_w = spec.width - left - right, avail_h = spec.height - top - bottom;
  const int cell_w = avail_w / cols, cell_h = avail_h / rows;
  if (cell_w < 4 || cell_h < 4) {
    throw std::invalid_argument("RenderHeatmap: " + std::to_string(spec.width) + "x" +
                                std::to_string(spec.height) + " is too small for " +
                                std::to_string(rows) + "x" + std::to_string(cols) + " cells");
  }
  HeatmapLayout layout;
  layout.rows = rows;
  layout.cols = cols;
  layout.plot = {left + (avail_w - cell_w * cols) / 2, top + (avail_h - cell_h * rows) / 2,
                 cell_w * cols, cell_h * rows};
  layout.colorbar = {layout.plot.x + layout.plot.width + bar_gap, layout.plot.y, bar_width,
                     layout.plot.height};
  layout.best = best;
  const PixelRect& plot = layout.plot;

  Image image(spec.width, spec.height, spec.background);
  const Color ink{0.1, 0.1, 0.1, 1.0};
  const Color no_data{0.85, 0.85, 0.85, 1.0};

  // Cells, separated by one background-coloured pixel, and their values.
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const PixelRect cell = layout.Cell(r, c);
      const double v = spec.values(r, c);
      const Color fill = std::isfinite(v) ? Viridis(scale(v)) : no_data;
      FillRect({cell.x, cell.y, cell.width - 1, cell.height - 1}, fill, &image);
      if (spec.annotate) {
        TextStyle style;
        style.size_px = std::min(fs, 0.45 * cell_h);
        style.halign = HAlign::kCenter;
        style.valign = VAlign::kMiddle;
        style.color = Luminance(fill) < 0.5 ? Color{1, 1, 1, 1} : ink;
        const std::string text = std::isfinite(v) ? FormatValue(v, spec.decimals) : "-";
        if (font.Measure(text, style.size_px).width < cell.width - 2) {
          font.Draw(text, cell.x + 0.5 * cell.width, cell.y + 0.5 * cell.height, style, &image);
        }
      }
    }
  }
  if (best) StrokeRect(layout.Cell(best->first, best->second), spec.marker_width_px,
                       spec.marker_color, &image);

  // Ticks and titles.
  TextStyle tick;
  tick.size_px = fs;
  tick.color = ink;
  for (int c = 0; c < static_cast<int>(spec.x_labels.size()); ++c) {
    const PixelRect cell = layout.Cell(0, c);
    TextStyle s = tick;
    s.halign = HAlign::kCenter;
    s.valign = VAlign::kTop;
    font.Draw(spec.x_labels[c], cell.x + 0.5 * cell.width, plot.y + plot.height + gap, s, &image);
  }
  for (int r = 0; r < static_cast<int>(spec.y_labels.size()); ++r) {
    const PixelRect cell = layout.Cell(r, 0);
    TextStyle s = tick;
    s.halign = HAlign::kRight;
    s.valign = VAlign::kMiddle;
    font.Draw(spec.y_labels[r], plot.x - gap, cell.y + 0.5 * cell.height, s, &image);
  }
  if (!spec.title.empty()) {
    const TextStyle s = Style(title_fs, ink, HAlign::kCenter, VAlign::kTop);
    font.Draw(spec.title, plot.x + 0.5 * plot.width, pad, s, &image);
  }
  if (!spec.x_title.empty()) {
    const TextStyle s = Style(axis_fs, ink, HAlign::kCenter, VAlign::kBottom);
    font.Draw(spec.x_title, plot.x + 0.5 * plot.width, spec.height - pad, s, &image);
  }
  if (!spec.y_title.empty()) {
    const TextStyle s = Style(axis_fs, ink, HAlign::kCenter, VAlign::kTop, true);
    font.Draw(spec.y_title, pad, plot.y + 0.5 * plot.height, s, &image);
  }

  // Colour bar: top = high values.
  const PixelRect& bar = layout.colorbar;
  for (int y = 0; y < bar.height; ++y) {
    const double t = 1.0 - (y + 0.5) / bar.height;
    FillRect({bar.x, bar.y + y, bar.width, 1}, Viridis(t), &image);
  }
  StrokeRect({bar.x - 1, bar.y - 1, bar.width + 2, bar.height + 2}, 1, ink, &image);
  for (int k = 0; k < kBarTicks; ++k) {
    const double t = static_cast<double>(k) / (kBarTicks - 1);
    const int y = bar.y + static_cast<int>(std::lround((1.0 - t) * (bar.height - 1)));
    FillRect({bar.x + bar.width, y, 4, 1}, ink, &image);
    TextStyle s = tick;
    s.valign = VAlign::kMiddle;
    font.Draw(bar_labels[k], bar.x + bar.width + gap, y + 0.5, s, &image);
  }
  if (!spec.scale_title.empty()) {
    const TextStyle s = Style(axis_fs, ink, HAlign::kCenter, VAlign::kTop, true);
    font.Draw(spec.scale_title, bar.x + bar.width + gap + bar_label_w + gap,
              bar.y + 0.5 * bar.height, s, &image);
  }
  if (layout_out) *layout_out = layout;
  return image;
}

}  // namespace graspsim
