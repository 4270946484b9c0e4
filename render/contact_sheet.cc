#include "render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace graspsim {

Image Resize(const Image& image, int width, int height) {
  if (width < 1 || height < 1 || image.Empty()) {
    throw std::invalid_argument("Resize: empty image or target size");
  }
  Image out(width, height);
  const double sx = static_cast<double>(image.width) / width;
  const double sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      // Mean over the source area [x0, x1) x [y0, y1), alpha-weighted.
      double acc[4] = {0, 0, 0, 0}, area = 0.0;
      for (int j = static_cast<int>(y0); j < std::min(image.height, static_cast<int>(std::ceil(y1))); ++j) {
        const double wy = std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j));
        for (int i = static_cast<int>(x0); i < std::min(image.width, static_cast<int>(std::ceil(x1))); ++i) {
          const double w = wy * (std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i)));
          if (w <= 0.0) continue;
          const uint8_t* p = image.Pixel(i, j);
          const double a = p[3] * w;
          acc[0] += p[0] * a;
          acc[1] += p[1] * a;
          acc[2] += p[2] * a;
          acc[3] += a;
          area += w;
        }
      }
      uint8_t* q = out.Pixel(x, y);
      if (acc[3] > 0.0) {
        for (int c = 0; c < 3; ++c) {
          q[c] = static_cast<uint8_t>(std::clamp(std::lround(acc[c] / acc[3]), 0L, 255L));
        }
        q[3] = static_cast<uint8_t>(std::clamp(std::lround(acc[3] / area), 0L, 255L));
      }
    }
  }
  return out;
}

Image ContactSheet(const std::vector<Image>& images, const std::vector<std::string>& captions,
                   const ContactSheetOptions& options, std::vector<PixelRect>* tile_rects) {
  if (images.empty()) throw std::invalid_argument("ContactSheet: no images");
  if (!captions.empty() && captions.size() != images.size()) {
    throw std::invalid_argument("ContactSheet: " + std::to_string(captions.size()) +
                                " captions for " + std::to_string(images.size()) + " images");
  }
  std::vector<Image> scaled;
  const std::vector<Image>* tiles = &images;
  for (const Image& im : images) {
    if (im.Empty()) throw std::invalid_argument("ContactSheet: empty image");
  }
  if (options.tile_width > 0) {
    scaled.reserve(images.size());
    for (const Image& im : images) {
      const int h = std::max(1, static_cast<int>(std::lround(
                                    static_cast<double>(im.height) * options.tile_width / im.width)));
      scaled.push_back(im.width == options.tile_width && im.height == h
                           ? im
                           : Resize(im, options.tile_width, h));
    }
    tiles = &scaled;
  }
  const int n = static_cast<int>(tiles->size());
  const int cols = options.columns > 0
                       ? std::min(options.columns, n)
                       : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  int cell_w = 0, cell_h = 0;
  for (const Image& im : *tiles) {
    cell_w = std::max(cell_w, im.width);
    cell_h = std::max(cell_h, im.height);
  }

  const bool any_caption =
      std::any_of(captions.begin(), captions.end(), [](const std::string& s) { return !s.empty(); });
  const bool any_text = any_caption || !options.title.empty();
  std::optional<Font> font;
  if (any_text) font.emplace(options.font_path);
  int caption_h = 0;
  if (any_caption) {
    for (const std::string& c : captions) {
      caption_h = std::max(caption_h, font->Measure(c, options.caption_size_px).height);
    }
  }
  const int pad = options.padding_px;
  const int caption_gap = any_caption ? pad / 2 : 0;
  const int title_h =
      options.title.empty() ? 0 : font->Measure(options.title, options.title_size_px).height + pad;
  const int width = pad + cols * (cell_w + pad);
  const int height = pad + title_h + rows * (cell_h + caption_gap + caption_h + pad);
  Image sheet(width, height, options.background);

  if (!options.title.empty()) {
    TextStyle s;
    s.size_px = options.title_size_px;
    s.color = options.text_color;
    s.halign = HAlign::kCenter;
    s.valign = VAlign::kTop;
    font->Draw(options.title, 0.5 * width, pad, s, &sheet);
  }
  if (tile_rects) tile_rects->clear();
  for (int i = 0; i < n; ++i) {
    const Image& tile = (*tiles)[i];
    const int cx = pad + (i % cols) * (cell_w + pad);
    const int cy = pad + title_h + (i / cols) * (cell_h + caption_gap + caption_h + pad);
    const PixelRect rect{cx + (cell_w - tile.width) / 2, cy + (cell_h - tile.height) / 2,
                         tile.width, tile.height};
    Blit(tile, rect.x, rect.y, &sheet);
    if (tile_rects) tile_rects->push_back(rect);
    if (any_caption && !captions[i].empty()) {
      TextStyle s;
      s.size_px = options.caption_size_px;
      s.color = options.text_color;
      s.halign = HAlign::kCenter;
      s.valign = VAlign::kTop;
      font->Draw(captions[i], cx + 0.5 * cell_w, cy + cell_h + caption_gap, s, &sheet);
    }
  }
  return sheet;
}

}  // namespace graspsim
