// PNG files for Images (8-bit RGBA).
#pragma once

#include <string>

#include "render/image.h"

namespace graspsim {

// Writes `image` as an 8-bit RGBA PNG, whole or not at all: encoded in memory, then written by
// WriteFileAtomic (core/atomic_file.h), which creates the parent directories. Throws
// std::runtime_error naming the path on failure (not writable, empty image...).
void WritePng(const Image& image, const std::string& path);

// Reads a PNG of any colour type, converted to 8-bit RGBA.
// Throws std::runtime_error naming the path if it cannot be read or is not a PNG.
Image ReadPng(const std::string& path);

}  // namespace graspsim
