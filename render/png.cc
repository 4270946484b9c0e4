#include "render/png.h"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"

namespace graspsim {
namespace {

// The PNG file of `image` (8-bit RGBA), in memory. Throws std::runtime_error naming `path`.
std::string EncodePng(const Image& image, const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);  // enough whatever the compression
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(),
                                 image.width * 4, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot write PNG: " + message);
  }
  bytes.resize(size);
  return bytes;
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.Empty() ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw std::runtime_error(path + ": cannot write an empty or inconsistent image (" +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", " + std::to_string(image.rgba.size()) + " bytes)");
  }
  WriteFileAtomic(path, EncodePng(image, path));
}

Image ReadPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot read PNG: " + message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), image.width * 4, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot read PNG: " + message);
  }
  return image;
}

}  // namespace graspsim
