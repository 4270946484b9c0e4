// Text drawn onto Images with FreeType (antialiased, hinted glyphs). The FreeType types stay
// in font.cc.
#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace graspsim {

// The font every picture uses unless told otherwise (Debian package fonts-dejavu-core).
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

enum class HAlign { kLeft, kCenter, kRight };
// kTop/kBottom: the line box's ascender/descender; kMiddle: the middle of the line box
// (of all lines for multi-line text); kBaseline: the first line's baseline.
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

struct TextStyle {
  double size_px{14.0};            // pixel size of the em square
  Color color{0.0, 0.0, 0.0, 1.0};
  HAlign halign{HAlign::kLeft};
  VAlign valign{VAlign::kBaseline};
  bool vertical{false};            // rotated 90 deg counter-clockwise (reads bottom to top)
  double line_spacing{1.0};        // multiple of the font's line height, for '\n'
};

// Layout box of a text: the widest line's advance and the lines' total height (pixels).
struct TextExtent {
  int width{0};
  int height{0};
  int ascent{0};   // baseline of the first line below the box's top
};

// A TrueType/OpenType face. Methods are const but not thread-safe: use one Font per thread.
class Font {
 public:
  // Opens the face. Throws std::runtime_error naming the path if FreeType cannot load it.
  explicit Font(const std::string& path = kDefaultFontPath);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  const std::string& path() const;

  // Layout box of UTF-8 `text` ('\n' separates lines) at `size_px`, unrotated.
  TextExtent Measure(const std::string& text, double size_px, double line_spacing = 1.0) const;

  // The layout box `Draw` would cover, without drawing.
  PixelRect Bounds(const std::string& text, double x, double y, const TextStyle& style) const;

  // Draws UTF-8 `text` anchored at pixel (x, y) per the style's alignment; returns the
  // rectangle of the layout box (before clipping to the image).
  PixelRect Draw(const std::string& text, double x, double y, const TextStyle& style,
                 Image* image) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
