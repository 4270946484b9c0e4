#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace graspsim {
namespace {

uint8_t ToByte(double v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

}  // namespace

Color Rgb8(int r, int g, int b, int a) {
  return Color{r / 255.0, g / 255.0, b / 255.0, a / 255.0};
}

Color WithAlpha(const Color& c, double a) { return Color{c.r, c.g, c.b, a}; }

Color Mix(const Color& a, const Color& b, double t) {
  return Color{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
               a.a + (b.a - a.a) * t};
}

Image::Image(int w, int h, const Color& fill) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(w) + "x" +
                                std::to_string(h));
  }
  rgba.resize(static_cast<size_t>(w) * h * 4);
  const uint8_t px[4] = {ToByte(fill.r), ToByte(fill.g), ToByte(fill.b), ToByte(fill.a)};
  for (size_t i = 0; i < rgba.size(); i += 4) std::copy(px, px + 4, rgba.begin() + i);
}

Color Image::At(int x, int y) const {
  if (!Contains(x, y)) {
    throw std::out_of_range("Image::At(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width) + "x" + std::to_string(height));
  }
  const uint8_t* p = Pixel(x, y);
  return Rgb8(p[0], p[1], p[2], p[3]);
}

Image Downsample(const Image& image, int factor) {
  if (factor < 1 || image.width % factor != 0 || image.height % factor != 0) {
    throw std::invalid_argument("Downsample: " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " is not a multiple of factor " +
                                std::to_string(factor));
  }
  if (factor == 1) return image;
  Image out;
  out.width = image.width / factor;
  out.height = image.height / factor;
  out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      // Alpha-weighted means, so transparent samples do not darken the edges.
      int sum_a = 0, sum_r = 0, sum_g = 0, sum_b = 0;
      for (int dy = 0; dy < factor; ++dy) {
        const uint8_t* p = image.Pixel(x * factor, y * factor + dy);
        for (int dx = 0; dx < factor; ++dx, p += 4) {
          sum_r += p[0] * p[3];
          sum_g += p[1] * p[3];
          sum_b += p[2] * p[3];
          sum_a += p[3];
        }
      }
      uint8_t* q = out.Pixel(x, y);
      if (sum_a == 0) {
        q[0] = q[1] = q[2] = q[3] = 0;
        continue;
      }
      q[0] = static_cast<uint8_t>((sum_r + sum_a / 2) / sum_a);
      q[1] = static_cast<uint8_t>((sum_g + sum_a / 2) / sum_a);
      q[2] = static_cast<uint8_t>((sum_b + sum_a / 2) / sum_a);
      q[3] = static_cast<uint8_t>((sum_a + n / 2) / n);
    }
  }
  return out;
}

void BlendPixel(int x, int y, const Color& color, double coverage, Image* image) {
  if (!image->Contains(x, y)) return;
  const double a = std::clamp(color.a * coverage, 0.0, 1.0);
  if (a <= 0.0) return;
  uint8_t* p = image->Pixel(x, y);
  const double dst_a = p[3] / 255.0;
  const double out_a = a + dst_a * (1.0 - a);
  const double src[3] = {color.r, color.g, color.b};
  for (int c = 0; c < 3; ++c) {
    const double dst = p[c] / 255.0;
    const double v = (src[c] * a + dst * dst_a * (1.0 - a)) / out_a;
    p[c] = ToByte(v);
  }
  p[3] = ToByte(out_a);
}

void FillRect(const PixelRect& rect, const Color& color, Image* image) {
  const int x0 = std::max(rect.x, 0), y0 = std::max(rect.y, 0);
  const int x1 = std::min(rect.x + rect.width, image->width);
  const int y1 = std::min(rect.y + rect.height, image->height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) BlendPixel(x, y, color, 1.0, image);
  }
}

void StrokeRect(const PixelRect& rect, int thickness, const Color& color, Image* image) {
  const int t = std::min({thickness, rect.width / 2 + 1, rect.height / 2 + 1});
  if (t <= 0 || rect.Empty()) return;
  FillRect({rect.x, rect.y, rect.width, t}, color, image);
  FillRect({rect.x, rect.y + rect.height - t, rect.width, t}, color, image);
  FillRect({rect.x, rect.y + t, t, rect.height - 2 * t}, color, image);
  FillRect({rect.x + rect.width - t, rect.y + t, t, rect.height - 2 * t}, color, image);
}

void DrawLine(double x0, double y0, double x1, double y1, double width, const Color& color,
              Image* image) {
  // Coverage from the distance of each pixel centre to the segment (a capsule of radius w/2),
  // with a one-pixel linear ramp at the edge.
  const double r = 0.5 * width;
  const int xmin = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - r - 1)));
  const int xmax = std::min(image->width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + r + 1)));
  const int ymin = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - r - 1)));
  const int ymax = std::min(image->height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + r + 1)));
  const double dx = x1 - x0, dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  for (int y = ymin; y <= ymax; ++y) {
    for (int x = xmin; x <= xmax; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      double t = len2 > 0.0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double d = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
      const double coverage = std::clamp(r + 0.5 - d, 0.0, 1.0);
      if (coverage > 0.0) BlendPixel(x, y, color, coverage, image);
    }
  }
}

void Blit(const Image& src, int x, int y, Image* dst) {
  for (int sy = 0; sy < src.height; ++sy) {
    for (int sx = 0; sx < src.width; ++sx) {
      if (!dst->Contains(x + sx, y + sy)) continue;
      const uint8_t* p = src.Pixel(sx, sy);
      if (p[3] == 255) {
        std::copy(p, p + 4, dst->Pixel(x + sx, y + sy));
      } else if (p[3] > 0) {
        BlendPixel(x + sx, y + sy, Rgb8(p[0], p[1], p[2], p[3]), 1.0, dst);
      }
    }
  }
}

}  // namespace graspsim
