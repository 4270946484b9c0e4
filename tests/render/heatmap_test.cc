// Heatmaps and contact sheets.
#include <gtest/gtest.h>

#include <cmath>

#include "render/contact_sheet.h"
#include "render/heatmap.h"
#include "render/png.h"
#include "render/render_scene.h"
#include "tests/render/render_test_util.h"

namespace graspsim {
namespace {

using render_test::SameColor;

// The paper's Fig. 2 grid: torque ratio 0.2..1.0 (columns) x stiffness ratio 0.1..1.0 (rows).
HeatmapSpec SweepSpec() {
  HeatmapSpec spec;
  spec.values = MatX(10, 5);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 5; ++c) {
      const double t = 0.2 * (c + 1), k = 0.1 * (r + 1);
      spec.values(r, c) = std::exp(-(std::pow(t - 0.6, 2) / 0.08 + std::pow(k - 0.3, 2) / 0.1));
    }
  }
  spec.x_labels = {"0.2", "0.4", "0.6", "0.8", "1.0"};
  for (int r = 0; r < 10; ++r) {
    char b[8];
    std::snprintf(b, sizeof(b), "%.1f", 0.1 * (r + 1));
    spec.y_labels.push_back(b);
  }
  spec.title = "Stable grasps (normalized), all objects";
  spec.x_title = "torque ratio r_d / r_p";
  spec.y_title = "stiffness ratio k_d / k_p";
  spec.scale_title = "fraction of best";
  return spec;
}

TEST(HeatmapTest, SizeLayoutAndBestCellMarker) {
  const HeatmapSpec spec = SweepSpec();
  HeatmapLayout layout;
  const Image image = RenderHeatmap(spec, &layout);
  EXPECT_EQ(image.width, spec.width);
  EXPECT_EQ(image.height, spec.height);
  EXPECT_EQ(layout.rows, 10);
  EXPECT_EQ(layout.cols, 5);
  ASSERT_TRUE(layout.best.has_value());
  EXPECT_EQ(layout.best->first, 2);   // stiffness 0.3
  EXPECT_EQ(layout.best->second, 2);  // torque 0.6
  EXPECT_GT(layout.plot.width, spec.width / 2);
  EXPECT_GT(layout.plot.height, spec.height / 2);

  // The marker: the best cell's border pixels are the marker colour, other cells' are not.
  auto border_is_marker = [&](int row, int col) {
    const PixelRect cell = layout.Cell(row, col);
    int hits = 0, total = 0;
    for (int x = cell.x + 2; x < cell.x + cell.width - 2; ++x) {
      for (int y : {cell.y + 1, cell.y + cell.height - 2}) {
        ++total;
        hits += SameColor(image.Pixel(x, y), spec.marker_color, 3);
      }
    }
    return hits == total;
  };
  EXPECT_TRUE(border_is_marker(2, 2));
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 5; ++c) {
      if (r != 2 || c != 2) {
        EXPECT_FALSE(border_is_marker(r, c)) << r << "," << c;
      }
    }
  }
  // Rows run bottom-up: row 0 is the lowest.
  EXPECT_GT(layout.Cell(0, 0).y, layout.Cell(9, 0).y);
  // Colour bar: yellow (high) at the top, purple (low) at the bottom.
  const PixelRect& bar = layout.colorbar;
  const uint8_t* top = image.Pixel(bar.x + bar.width / 2, bar.y + 1);
  const uint8_t* bottom = image.Pixel(bar.x + bar.width / 2, bar.y + bar.height - 2);
  EXPECT_GT(top[1], 200);
  EXPECT_GT(bottom[2], bottom[1]);
  // A cell's centre (away from its annotation) has its value's colour.
  const PixelRect cell = layout.Cell(9, 4);
  const double lo = spec.values.minCoeff(), hi = spec.values.maxCoeff();
  EXPECT_TRUE(SameColor(image.Pixel(cell.x + 3, cell.y + 3),
                        Viridis((spec.values(9, 4) - lo) / (hi - lo)), 2));
  const std::string dir = render_test::PictureDir();
  if (!dir.empty()) WritePng(image, dir + "/heatmap.png");
}

TEST(HeatmapTest, ExplicitBestNoMarkerAndMissingData) {
  HeatmapSpec spec = SweepSpec();
  spec.values(0, 0) = std::nan("");
  spec.best = std::make_pair(7, 1);
  HeatmapLayout layout;
  const Image image = RenderHeatmap(spec, &layout);
  ASSERT_TRUE(layout.best.has_value());
  EXPECT_EQ(*layout.best, std::make_pair(7, 1));
  const PixelRect nan_cell = layout.Cell(0, 0);
  EXPECT_TRUE(SameColor(image.Pixel(nan_cell.x + 3, nan_cell.y + 3), Color{0.85, 0.85, 0.85, 1}, 2));
  spec.mark_best = false;
  RenderHeatmap(spec, &layout);
  EXPECT_FALSE(layout.best.has_value());
}

TEST(HeatmapTest, RejectsInconsistentSpecs) {
  HeatmapSpec spec = SweepSpec();
  spec.x_labels.pop_back();
  EXPECT_THROW(RenderHeatmap(spec), std::invalid_argument);
  spec = SweepSpec();
  spec.best = std::make_pair(10, 0);
  EXPECT_THROW(RenderHeatmap(spec), std::invalid_argument);
  spec = SweepSpec();
  spec.width = 60;
  EXPECT_THROW(RenderHeatmap(spec), std::invalid_argument);
  EXPECT_THROW(RenderHeatmap(HeatmapSpec()), std::invalid_argument);
}

TEST(HeatmapTest, ViridisEnds) {
  const uint8_t low[4] = {68, 1, 84, 255};
  EXPECT_TRUE(SameColor(low, Viridis(0.0), 0));
  const Color hi = Viridis(1.0);
  EXPECT_NEAR(hi.r, 253 / 255.0, 1e-9);
  EXPECT_NEAR(Viridis(2.0).g, hi.g, 1e-12);  // clamped
}

TEST(ContactSheetTest, TilesAndCaptions) {
  std::vector<Image> images;
  std::vector<std::string> captions;
  for (int i = 0; i < 5; ++i) {
    images.emplace_back(100 + 10 * i, 80, FingerColor(i));
    captions.push_back("grasp " + std::to_string(i));
  }
  ContactSheetOptions options;
  options.columns = 3;
  options.title = "mug: best grasps";
  std::vector<PixelRect> rects;
  const Image sheet = ContactSheet(images, captions, options, &rects);
  ASSERT_EQ(rects.size(), 5u);
  const int cell_w = 140;  // widest tile
  EXPECT_EQ(sheet.width, options.padding_px + 3 * (cell_w + options.padding_px));
  EXPECT_GT(sheet.height, 2 * 80 + 2 * 15);
  for (int i = 0; i < 5; ++i) {
    const PixelRect& r = rects[i];
    EXPECT_EQ(r.width, images[i].width);
    EXPECT_TRUE(SameColor(sheet.Pixel(r.x + r.width / 2, r.y + r.height / 2), FingerColor(i), 1));
    // Its caption darkens some pixels right below it.
    int dark = 0;
    for (int y = r.y + r.height; y < r.y + r.height + 30 && y < sheet.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) dark += sheet.Pixel(x, y)[0] < 100;
    }
    EXPECT_GT(dark, 20) << i;
  }
  EXPECT_GT(rects[3].y, rects[0].y + 80);  // second row
  EXPECT_THROW(ContactSheet({}, {}), std::invalid_argument);
  EXPECT_THROW(ContactSheet(images, {"one"}), std::invalid_argument);
  // Scaled tiles.
  options.tile_width = 50;
  const Image small = ContactSheet(images, {}, options, &rects);
  EXPECT_EQ(rects[0].width, 50);
  EXPECT_EQ(rects[0].height, 40);
  const std::string dir = render_test::PictureDir();
  if (!dir.empty()) WritePng(sheet, dir + "/contact_sheet.png");
}

}  // namespace
}  // namespace graspsim
