#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace graspsim {
namespace {

// Code points of a UTF-8 string; a malformed sequence yields U+FFFD and resynchronizes.
std::vector<char32_t> DecodeUtf8(const std::string& s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      cp = c & 0x1F;
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      cp = c & 0x0F;
      extra = 2;
    } else if ((c & 0xF8) == 0xF0) {
      cp = c & 0x07;
      extra = 3;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool ok = i + extra < s.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) {
        ok = false;
      } else {
        cp = (cp << 6) | (cc & 0x3F);
      }
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

std::vector<std::vector<char32_t>> SplitLines(const std::vector<char32_t>& text) {
  std::vector<std::vector<char32_t>> lines(1);
  for (char32_t c : text) {
    if (c == U'\n') {
      lines.emplace_back();
    } else {
      lines.back().push_back(c);
    }
  }
  return lines;
}

int CeilPixels(FT_Pos v) { return static_cast<int>((v + 63) >> 6); }

}  // namespace

struct Font::Impl {
  std::string path;
  FT_Library library{nullptr};
  FT_Face face{nullptr};
  FT_F26Dot6 size{-1};  // current char size, 26.6

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  void SetSize(double size_px) {
    const FT_F26Dot6 s = std::max<FT_F26Dot6>(64, std::lround(size_px * 64.0));
    if (s == size) return;
    if (FT_Set_Char_Size(face, 0, s, 72, 72) != 0) {
      throw std::runtime_error(path + ": cannot set font size " + std::to_string(size_px));
    }
    size = s;
  }

  int Ascent() const { return CeilPixels(face->size->metrics.ascender); }
  int Descent() const { return CeilPixels(-face->size->metrics.descender); }
  int LineHeight(double spacing) const {
    return static_cast<int>(std::lround(spacing * face->size->metrics.height / 64.0));
  }

  // Advance width of one line in pixels, kerning included.
  int LineWidth(const std::vector<char32_t>& line) {
    FT_Pos pen = 0;
    FT_UInt previous = 0;
    for (char32_t c : line) {
      const FT_UInt index = FT_Get_Char_Index(face, c);
      pen += Kerning(previous, index);
      if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT) == 0) {
        pen += face->glyph->advance.x;
      }
      previous = index;
    }
    return CeilPixels(pen);
  }

  FT_Pos Kerning(FT_UInt previous, FT_UInt index) const {
    if (!previous || !FT_HAS_KERNING(face)) return 0;
    FT_Vector delta{0, 0};
    FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &delta);
    return delta.x;
  }

  TextExtent Measure(const std::vector<std::vector<char32_t>>& lines, double spacing) {
    TextExtent e;
    for (const auto& line : lines) e.width = std::max(e.width, LineWidth(line));
    e.ascent = Ascent();
    e.height = Ascent() + Descent() + LineHeight(spacing) * static_cast<int>(lines.size() - 1);
    return e;
  }
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  if (FT_Init_FreeType(&impl_->library) != 0) {
    throw std::runtime_error(path + ": cannot initialize FreeType");
  }
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face) != 0) {
    throw std::runtime_error(path + ": cannot load font (is fonts-dejavu-core installed?)");
  }
  impl_->SetSize(14.0);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const std::string& Font::path() const { return impl_->path; }

TextExtent Font::Measure(const std::string& text, double size_px, double line_spacing) const {
  impl_->SetSize(size_px);
  return impl_->Measure(SplitLines(DecodeUtf8(text)), line_spacing);
}

namespace {

// Image position of the text frame's origin (top-left of the layout box, u along the reading
// direction, v down the lines) and the layout box in the image.
void PlaceText(const TextExtent& extent, double x, double y, const TextStyle& style, int* x0,
               int* y0, PixelRect* box) {
  double au = 0.0, av = 0.0;
  switch (style.halign) {
    case HAlign::kLeft: au = 0.0; break;
    case HAlign::kCenter: au = 0.5 * extent.width; break;
    case HAlign::kRight: au = extent.width; break;
  }
  switch (style.valign) {
    case VAlign::kTop: av = 0.0; break;
    case VAlign::kMiddle: av = 0.5 * extent.height; break;
    case VAlign::kBaseline: av = extent.ascent; break;
    case VAlign::kBottom: av = extent.height; break;
  }
  if (!style.vertical) {
    *x0 = static_cast<int>(std::lround(x - au));
    *y0 = static_cast<int>(std::lround(y - av));
    *box = {*x0, *y0, extent.width, extent.height};
  } else {
    // (u, v) -> (x0 + v, y0 - u): the reading direction points up the image.
    *x0 = static_cast<int>(std::lround(x - av));
    *y0 = static_cast<int>(std::lround(y + au));
    *box = {*x0, *y0 - extent.width, extent.height, extent.width};
  }
}

}  // namespace

PixelRect Font::Bounds(const std::string& text, double x, double y,
                       const TextStyle& style) const {
  const TextExtent extent = Measure(text, style.size_px, style.line_spacing);
  int x0, y0;
  PixelRect box;
  PlaceText(extent, x, y, style, &x0, &y0, &box);
  return box;
}

PixelRect Font::Draw(const std::string& text, double x, double y, const TextStyle& style,
                     Image* image) const {
  Impl& im = *impl_;
  im.SetSize(style.size_px);
  const auto lines = SplitLines(DecodeUtf8(text));
  const TextExtent extent = im.Measure(lines, style.line_spacing);
  int x0, y0;
  PixelRect box;
  PlaceText(extent, x, y, style, &x0, &y0, &box);
  auto plot = [&](int u, int v, double coverage) {
    if (!style.vertical) {
      BlendPixel(x0 + u, y0 + v, style.color, coverage, image);
    } else {
      BlendPixel(x0 + v, y0 - 1 - u, style.color, coverage, image);
    }
  };

  const int line_height = im.LineHeight(style.line_spacing);
  for (size_t l = 0; l < lines.size(); ++l) {
    int line_offset = 0;  // keep each line aligned like the block
    if (style.halign != HAlign::kLeft) {
      const int w = im.LineWidth(lines[l]);
      line_offset = style.halign == HAlign::kCenter ? (extent.width - w) / 2 : extent.width - w;
    }
    const int baseline = extent.ascent + static_cast<int>(l) * line_height;
    FT_Pos pen = 0;
    FT_UInt previous = 0;
    for (char32_t c : lines[l]) {
      const FT_UInt index = FT_Get_Char_Index(im.face, c);
      pen += im.Kerning(previous, index);
      previous = index;
      if (FT_Load_Glyph(im.face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) continue;
      const FT_GlyphSlot g = im.face->glyph;
      const FT_Bitmap& bm = g->bitmap;
      const int left = line_offset + static_cast<int>(pen >> 6) + g->bitmap_left;
      const int top = baseline - g->bitmap_top;
      if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
        for (unsigned r = 0; r < bm.rows; ++r) {
          const unsigned char* row = bm.buffer + static_cast<long>(r) * bm.pitch;
          for (unsigned k = 0; k < bm.width; ++k) {
            if (row[k]) plot(left + static_cast<int>(k), top + static_cast<int>(r), row[k] / 255.0);
          }
        }
      }
      pen += g->advance.x;
    }
  }
  return box;
}

}  // namespace graspsim
