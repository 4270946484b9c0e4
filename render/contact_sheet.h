// Contact sheets: several pictures tiled into one grid, each with a caption below it.
#pragma once

#include <string>
#include <vector>

#include "render/font.h"
#include "render/image.h"

namespace graspsim {

struct ContactSheetOptions {
  int columns{0};              // 0 = ceil(sqrt(number of tiles))
  int tile_width{0};           // > 0: tiles are scaled (aspect kept) to this width (pixels)
  int padding_px{12};          // around and between tiles
  double caption_size_px{15.0};
  std::string title;           // above the grid, if not empty
  double title_size_px{20.0};
  Color background{1.0, 1.0, 1.0, 1.0};
  Color text_color{0.0, 0.0, 0.0, 1.0};
  std::string font_path{kDefaultFontPath};
};

// Tiles `images` row by row into a grid of equal cells (the largest tile's size), each tile
// centred in its cell with its caption (may be empty or have '\n') centred below it.
// `captions` is empty or has one entry per image; `tile_rects`, if given, receives where each
// tile went. Throws std::invalid_argument for no images, a caption count mismatch or an
// empty image.
Image ContactSheet(const std::vector<Image>& images, const std::vector<std::string>& captions,
                   const ContactSheetOptions& options = {},
                   std::vector<PixelRect>* tile_rects = nullptr);

// Area-averaging resize to width x height (both >= 1), for thumbnails.
Image Resize(const Image& image, int width, int height);

}  // namespace graspsim
