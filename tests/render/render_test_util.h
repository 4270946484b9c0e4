// Helpers shared by the render tests.
#pragma once

#include <cstdlib>
#include <string>

#include "render/image.h"

namespace graspsim::render_test {

// Renders must not need an X server: forget DISPLAY before any context is made.
inline void Headless() { ::unsetenv("DISPLAY"); }

inline bool SameColor(const uint8_t* p, const Color& c, int tolerance = 2) {
  const double v[4] = {c.r, c.g, c.b, c.a};
  for (int k = 0; k < 4; ++k) {
    if (std::abs(p[k] - static_cast<int>(v[k] * 255.0 + 0.5)) > tolerance) return false;
  }
  return true;
}

inline int CountDifferentPixels(const Image& a, const Image& b) {
  int n = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
        a.rgba[i + 2] != b.rgba[i + 2] || a.rgba[i + 3] != b.rgba[i + 3]) {
      ++n;
    }
  }
  return n;
}

// Where the tests may write pictures to look at: $GRASPSIM_RENDER_TEST_OUT, else nowhere.
inline std::string PictureDir() {
  const char* dir = std::getenv("GRASPSIM_RENDER_TEST_OUT");
  return dir ? std::string(dir) : std::string();
}

}  // namespace graspsim::render_test
