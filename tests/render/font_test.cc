// Text layout and drawing with FreeType.
#include <gtest/gtest.h>

#include "render/font.h"
#include "tests/render/render_test_util.h"

namespace graspsim {
namespace {

TEST(FontTest, MeasureGrowsWithTextAndSize) {
  const Font font;
  const TextExtent a = font.Measure("mug", 14);
  const TextExtent b = font.Measure("mug mug", 14);
  const TextExtent c = font.Measure("mug", 28);
  EXPECT_GT(a.width, 10);
  EXPECT_GT(b.width, 2 * a.width);
  EXPECT_NEAR(c.width, 2 * a.width, 3);
  EXPECT_GT(c.height, a.height);
  EXPECT_GT(a.ascent, 0);
  EXPECT_LT(a.ascent, a.height);
  const TextExtent two_lines = font.Measure("mug\nglass", 14);
  EXPECT_GT(two_lines.height, a.height + 10);
  EXPECT_EQ(font.Measure("", 14).width, 0);
}

TEST(FontTest, DrawStaysInsideItsLayoutBox) {
  const Font font;
  for (bool vertical : {false, true}) {
    Image image(200, 200, Color{1, 1, 1, 1});
    TextStyle style;
    style.size_px = 18;
    style.halign = HAlign::kCenter;
    style.valign = VAlign::kMiddle;
    style.vertical = vertical;
    const PixelRect bounds = font.Bounds("Torque ratio", 100, 100, style);
    const PixelRect box = font.Draw("Torque ratio", 100, 100, style, &image);
    EXPECT_EQ(box.x, bounds.x);
    EXPECT_EQ(box.width, bounds.width);
    if (vertical) {
      EXPECT_GT(box.height, box.width);
    } else {
      EXPECT_GT(box.width, box.height);
    }
    EXPECT_NEAR(box.x + 0.5 * box.width, 100, 1.0);
    EXPECT_NEAR(box.y + 0.5 * box.height, 100, 1.0);
    int inked = 0;
    for (int y = 0; y < 200; ++y) {
      for (int x = 0; x < 200; ++x) {
        if (image.Pixel(x, y)[0] == 255) continue;
        ++inked;
        EXPECT_TRUE(x >= box.x - 1 && x <= box.x + box.width && y >= box.y - 1 &&
                    y <= box.y + box.height)
            << x << "," << y << " vertical " << vertical;
      }
    }
    EXPECT_GT(inked, 100);
  }
}

TEST(FontTest, NonAsciiTextDraws) {
  const Font font;
  Image image(120, 40, Color{1, 1, 1, 1});
  TextStyle style;
  style.valign = VAlign::kTop;
  font.Draw("\xce\xbc = 1.0, 30\xc2\xb0", 2, 2, style, &image);  // "mu = 1.0, 30 deg"
  int inked = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) inked += image.rgba[i] < 128;
  EXPECT_GT(inked, 30);
  // Malformed UTF-8 does not crash.
  EXPECT_NO_THROW(font.Measure("bad \xff\xfe tail \xe2\x82", 14));
}

TEST(FontTest, MissingFontNamesThePath) {
  try {
    Font font("/nonexistent/Font.ttf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/Font.ttf"), std::string::npos);
  }
}

}  // namespace
}  // namespace graspsim
