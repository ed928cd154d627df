// PNG round trips, byte stability and the messages for files that are not PNGs.
#include "image/png.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"

namespace unfurl {
namespace {

Image Gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.Pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>((x + y) * 3);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  return image;
}

TEST(PngTest, RoundTripKeepsEveryByte) {
  const Image image = Gradient(37, 23);
  const Image back = DecodePng(EncodePng(image), "mem.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(PngTest, EncodingIsByteStable) {
  EXPECT_EQ(EncodePng(Gradient(64, 64)), EncodePng(Gradient(64, 64)));
  PngOptions small;
  small.compression_level = 9;
  small.filter_none = false;
  EXPECT_EQ(DecodePng(EncodePng(Gradient(64, 64), small), "x").rgba, Gradient(64, 64).rgba);
}

TEST(PngTest, NotAPngIsNamed) {
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'};
  try {
    DecodePng(text, "a.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a.png: error: not a PNG file");
  }
}

TEST(PngTest, TruncatedPngIsCorrupt) {
  std::vector<std::uint8_t> bytes = EncodePng(Gradient(64, 64));
  bytes.resize(bytes.size() / 2);
  try {
    DecodePng(bytes, "half.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("half.png: error: corrupt PNG: ", 0), 0u) << e.what();
  }
}

TEST(PngTest, MissingFileIsNamed) {
  try {
    ReadPng("/nonexistent/b.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/b.png: error: cannot open image: No such file or directory");
  }
}

}  // namespace
}  // namespace unfurl
