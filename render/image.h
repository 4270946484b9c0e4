// RGBA images (8 bits per channel, top row first), colours, and the CPU raster operations
// the overlays, plots and contact sheets are drawn with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace graspsim {

// A colour with components in [0, 1]; a = 1 is opaque.
struct Color {
  double r{0.0};
  double g{0.0};
  double b{0.0};
  double a{1.0};
};

// Colour from 8-bit components (0..255).
Color Rgb8(int r, int g, int b, int a = 255);
// Same colour with a different alpha.
Color WithAlpha(const Color& c, double a);
// Linear interpolation from `a` (t = 0) to `b` (t = 1), alpha included.
Color Mix(const Color& a, const Color& b, double t);

struct Image {
  int width{0};
  int height{0};
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first

  Image() = default;
  // An image of the given size filled with `fill`. Throws std::invalid_argument for sizes < 0.
  Image(int width, int height, const Color& fill = Color{0.0, 0.0, 0.0, 0.0});

  bool Empty() const { return width == 0 || height == 0; }
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // Pointer to pixel (x, y)'s four bytes; (0, 0) is the top-left pixel. No bounds check.
  uint8_t* Pixel(int x, int y) { return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
  const uint8_t* Pixel(int x, int y) const {
    return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x);
  }
  // Pixel (x, y) as a colour. Throws std::out_of_range outside the image.
  Color At(int x, int y) const;
};

// An axis-aligned pixel rectangle: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x{0};
  int y{0};
  int width{0};
  int height{0};

  bool Empty() const { return width <= 0 || height <= 0; }
  bool Contains(int px, int py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
};

// Box filter: each output pixel is the mean of a factor x factor block (alpha-weighted colour).
// The input's size must be a multiple of `factor` (>= 1); throws std::invalid_argument if not.
Image Downsample(const Image& image, int factor);

// "Over" compositing of `color` (its alpha times `coverage` in [0, 1]) onto pixel (x, y);
// pixels outside the image are ignored.
void BlendPixel(int x, int y, const Color& color, double coverage, Image* image);
// Fills a rectangle (clipped to the image) blending `color` over the pixels.
void FillRect(const PixelRect& rect, const Color& color, Image* image);
// Draws the outline of a rectangle `thickness` pixels wide, inside the rectangle.
void StrokeRect(const PixelRect& rect, int thickness, const Color& color, Image* image);
// Anti-aliased line of `width` pixels between two points given in pixel coordinates
// (pixel (i, j) covers [i, i + 1) x [j, j + 1)).
void DrawLine(double x0, double y0, double x1, double y1, double width, const Color& color,
              Image* image);
// Copies `src` onto `dst` with its top-left corner at (x, y), compositing by src's alpha.
void Blit(const Image& src, int x, int y, Image* dst);

}  // namespace graspsim
