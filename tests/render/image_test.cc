// Images, raster helpers and PNG files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "render/contact_sheet.h"
#include "render/image.h"
#include "render/png.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("graspsim_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image RandomImage(int w, int h, unsigned seed) {
  Image im(w, h);
  std::mt19937 rng(seed);
  for (auto& b : im.rgba) b = static_cast<uint8_t>(rng() & 0xFF);
  return im;
}

TEST(ImageTest, FillAndAccess) {
  const Image im(3, 2, Rgb8(10, 20, 30, 40));
  ASSERT_EQ(im.rgba.size(), 3u * 2u * 4u);
  EXPECT_EQ(im.Pixel(2, 1)[0], 10);
  EXPECT_EQ(im.Pixel(2, 1)[3], 40);
  EXPECT_NEAR(im.At(0, 0).g, 20 / 255.0, 1e-12);
  EXPECT_THROW(im.At(3, 0), std::out_of_range);
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
}

TEST(ImageTest, DownsampleIsTheBlockMean) {
  Image im(4, 2, Rgb8(0, 0, 0));
  // Left 2x2 block: two white, two black pixels -> mid grey; right block stays black.
  for (int y = 0; y < 2; ++y) std::fill_n(im.Pixel(0, y), 4, 255);
  const Image small = Downsample(im, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.Pixel(0, 0)[0], 128);
  EXPECT_EQ(small.Pixel(0, 0)[3], 255);
  EXPECT_EQ(small.Pixel(1, 0)[0], 0);
  EXPECT_THROW(Downsample(Image(5, 4), 2), std::invalid_argument);
  EXPECT_EQ(Downsample(im, 1).rgba, im.rgba);
}

TEST(ImageTest, DownsampleIgnoresTransparentSamplesColour) {
  Image im2(2, 2, Color{1, 0, 0, 1});
  std::fill_n(im2.Pixel(1, 0), 4, 0);  // transparent black
  std::fill_n(im2.Pixel(1, 1), 4, 0);
  const Image half = Downsample(im2, 2);
  EXPECT_EQ(half.Pixel(0, 0)[0], 255);  // still pure red, half transparent
  EXPECT_EQ(half.Pixel(0, 0)[3], 128);
}

TEST(ImageTest, BlendAndRectangles) {
  Image im(10, 10, Color{1, 1, 1, 1});
  BlendPixel(1, 1, Color{0, 0, 0, 1}, 0.5, &im);
  EXPECT_NEAR(im.Pixel(1, 1)[0], 128, 1);
  EXPECT_EQ(im.Pixel(1, 1)[3], 255);
  BlendPixel(-1, 20, Color{0, 0, 0, 1}, 1.0, &im);  // ignored
  FillRect({2, 3, 4, 2}, Color{0, 0, 1, 1}, &im);
  EXPECT_EQ(im.Pixel(2, 3)[2], 255);
  EXPECT_EQ(im.Pixel(2, 3)[0], 0);
  EXPECT_EQ(im.Pixel(6, 3)[0], 255);  // right of the rectangle
  StrokeRect({0, 0, 10, 10}, 1, Color{1, 0, 0, 1}, &im);
  EXPECT_EQ(im.Pixel(0, 5)[1], 0);
  EXPECT_EQ(im.Pixel(9, 9)[1], 0);
  EXPECT_EQ(im.Pixel(5, 8)[1], 255);
}

TEST(ImageTest, DrawLineCoversItsPixels) {
  Image im(20, 20, Color{1, 1, 1, 1});
  DrawLine(2, 10.5, 18, 10.5, 1.0, Color{0, 0, 0, 1}, &im);
  EXPECT_EQ(im.Pixel(10, 10)[0], 0);
  EXPECT_EQ(im.Pixel(10, 5)[0], 255);
}

TEST(ImageTest, ResizeHalvesAndKeepsFlatColour) {
  const Image im(40, 30, Rgb8(50, 100, 150));
  const Image r = Resize(im, 13, 7);
  ASSERT_EQ(r.width, 13);
  ASSERT_EQ(r.height, 7);
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      EXPECT_EQ(r.Pixel(x, y)[1], 100);
      EXPECT_EQ(r.Pixel(x, y)[3], 255);
    }
  }
}

TEST(PngTest, WrittenAndReadBackHasTheSamePixels) {
  const fs::path dir = TempDir("png");
  const Image im = RandomImage(37, 23, 7);  // odd sizes, random alpha
  const std::string path = (dir / "random.png").string();
  WritePng(im, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, im.width);
  EXPECT_EQ(back.height, im.height);
  EXPECT_EQ(back.rgba, im.rgba);
  // Whole or not at all: only the final file is left behind.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "random.png");
  }
  EXPECT_EQ(files, 1);
  // Overwriting replaces the file.
  const Image other = RandomImage(5, 4, 8);
  WritePng(other, path);
  EXPECT_EQ(ReadPng(path).rgba, other.rgba);
  fs::remove_all(dir);
}

TEST(PngTest, MissingDirectoriesAreCreated) {
  const fs::path dir = TempDir("pngdirs");
  const std::string path = (dir / "a" / "b" / "picture.png").string();
  const Image im = RandomImage(6, 5, 9);
  WritePng(im, path);
  EXPECT_EQ(ReadPng(path).rgba, im.rgba);
  fs::remove_all(dir);
}

TEST(PngTest, FailuresNameThePath) {
  // A regular file where a directory should be: unwritable even for root.
  const fs::path dir = TempDir("notpng");
  std::ofstream(dir / "file") << "a file, not a directory";
  const std::string under_file = (dir / "file" / "picture.png").string();
  try {
    WritePng(Image(4, 4, Color{1, 0, 0, 1}), under_file);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(under_file), std::string::npos) << e.what();
  }
  EXPECT_THROW(WritePng(Image(), "/tmp/empty.png"), std::runtime_error);

  const std::string text = (dir / "text.png").string();
  std::ofstream(text) << "not a png";
  try {
    ReadPng(text);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadPng((dir / "missing.png").string()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
