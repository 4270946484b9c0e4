#include "render/png.h"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace graspsim {
namespace {

// A temporary name in the same directory as `path`, so that rename() stays on one file system.
std::string TemporaryPath(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.Empty() ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw std::runtime_error(path + ": cannot write an empty or inconsistent image (" +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", " + std::to_string(image.rgba.size()) + " bytes)");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  const std::string tmp = TemporaryPath(path);
  const int ok = png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(),
                                         image.width * 4, nullptr);
  if (!ok) {
    const std::string message = png.message;
    png_image_free(&png);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write PNG: " + message);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write PNG: rename failed: " + reason);
  }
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
