// PNG round trips, byte stability and the messages for files that are not PNGs.
#include "image/png.h"

#include <gtest/gtest.h>

#include <png.h>

#include <cstring>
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

// A PNG of any colour type and bit depth, written with libpng itself: `rows` holds the packed
// samples as libpng expects them (16-bit samples big-endian), `trns` a tRNS chunk's palette alphas
// or transparent colour when given.
struct RawPng {
  int width = 0, height = 0, bit_depth = 8, color_type = PNG_COLOR_TYPE_RGB;
  std::vector<std::vector<std::uint8_t>> rows;
  std::vector<png_color> palette;
  std::vector<png_byte> trns_alpha;         // palette images
  bool has_trns_color = false;
  png_color_16 trns_color{};                // grey or RGB images
};

void WriteToBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

std::vector<std::uint8_t> Encode(const RawPng& raw) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng could not write the test image";
    return {};
  }
  png_set_write_fn(png, &out, WriteToBytes, nullptr);
  png_set_IHDR(png, info, raw.width, raw.height, raw.bit_depth, raw.color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!raw.palette.empty()) png_set_PLTE(png, info, raw.palette.data(), static_cast<int>(raw.palette.size()));
  if (!raw.trns_alpha.empty()) {
    png_set_tRNS(png, info, raw.trns_alpha.data(), static_cast<int>(raw.trns_alpha.size()), nullptr);
  }
  if (raw.has_trns_color) png_set_tRNS(png, info, nullptr, 0, &raw.trns_color);
  png_write_info(png, info);
  for (const std::vector<std::uint8_t>& row : raw.rows) png_write_row(png, row.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::vector<std::uint8_t> PixelAt(const Image& image, int x, int y) {
  const std::uint8_t* p = image.Pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

using Px = std::vector<std::uint8_t>;

TEST(PngTest, GreyOfOneTwoFourAndEightBitsIsExpandedToRgb) {
  // one bit: 1 0 (white, black); two bits: 3 1 (255, 85); four: 15 5 (255, 85); eight: 200 7
  const std::pair<int, std::uint8_t> cases[] = {{1, 0x80}, {2, 0xd0}, {4, 0xf5}};
  const std::uint8_t expect_second[] = {0, 85, 85};
  for (int i = 0; i < 3; ++i) {
    RawPng raw;
    raw.width = 2, raw.height = 1, raw.bit_depth = cases[i].first, raw.color_type = PNG_COLOR_TYPE_GRAY;
    raw.rows = {{cases[i].second}};
    const Image image = DecodePng(Encode(raw), "grey.png");
    ASSERT_EQ(image.width, 2);
    EXPECT_EQ(PixelAt(image, 0, 0), (Px{255, 255, 255, 255})) << "bit depth " << cases[i].first;
    const std::uint8_t v = expect_second[i];
    EXPECT_EQ(PixelAt(image, 1, 0), (Px{v, v, v, 255})) << "bit depth " << cases[i].first;
  }
  RawPng eight;
  eight.width = 2, eight.height = 1, eight.color_type = PNG_COLOR_TYPE_GRAY;
  eight.rows = {{200, 7}};
  const Image image = DecodePng(Encode(eight), "grey8.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{200, 200, 200, 255}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{7, 7, 7, 255}));
}

TEST(PngTest, GreyWithAlphaKeepsItsAlpha) {
  RawPng raw;
  raw.width = 2, raw.height = 1, raw.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  raw.rows = {{10, 20, 250, 128}};
  const Image image = DecodePng(Encode(raw), "ga.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{10, 10, 10, 20}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{250, 250, 250, 128}));
}

TEST(PngTest, PaletteWithTransparencyBecomesRgba) {
  RawPng raw;
  raw.width = 3, raw.height = 1, raw.bit_depth = 8, raw.color_type = PNG_COLOR_TYPE_PALETTE;
  raw.palette = {{255, 0, 0}, {0, 128, 255}, {7, 8, 9}};
  raw.trns_alpha = {0, 100};  // entry 2 has no alpha: opaque
  raw.rows = {{0, 1, 2}};
  const Image image = DecodePng(Encode(raw), "pal.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{255, 0, 0, 0}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{0, 128, 255, 100}));
  EXPECT_EQ(PixelAt(image, 2, 0), (Px{7, 8, 9, 255}));
}

TEST(PngTest, FourBitPaletteIsUnpacked) {
  RawPng raw;
  raw.width = 2, raw.height = 1, raw.bit_depth = 4, raw.color_type = PNG_COLOR_TYPE_PALETTE;
  raw.palette = {{1, 2, 3}, {4, 5, 6}};
  raw.rows = {{0x10}};  // entries 1 then 0
  const Image image = DecodePng(Encode(raw), "pal4.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{4, 5, 6, 255}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{1, 2, 3, 255}));
}

TEST(PngTest, RgbTransparentColourBecomesAlphaZero) {
  RawPng raw;
  raw.width = 2, raw.height = 1, raw.color_type = PNG_COLOR_TYPE_RGB;
  raw.rows = {{1, 2, 3, 9, 9, 9}};
  raw.has_trns_color = true;
  raw.trns_color.red = 1, raw.trns_color.green = 2, raw.trns_color.blue = 3;
  const Image image = DecodePng(Encode(raw), "trns.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{1, 2, 3, 0}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{9, 9, 9, 255}));
}

// 16 bits are scaled to 8 with rounding (v * 255 / 65535), not truncated: 0x10ff is 16.93 levels
// of 255 and rounds to 17 (its high byte alone would give 16)
TEST(PngTest, SixteenBitsAreRoundedToEight) {
  RawPng raw;
  raw.width = 2, raw.height = 1, raw.bit_depth = 16, raw.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  raw.rows = {{0xff, 0xff, 0x10, 0xff, 0x00, 0x00, 0xff, 0xff, 0x01, 0x00, 0x7f, 0x7f, 0x00, 0x80, 0x80, 0x00}};
  const Image image = DecodePng(Encode(raw), "rgba16.png");
  EXPECT_EQ(PixelAt(image, 0, 0), (Px{255, 17, 0, 255}));
  EXPECT_EQ(PixelAt(image, 1, 0), (Px{1, 127, 0, 128}));
  RawPng grey;
  grey.width = 1, grey.height = 1, grey.bit_depth = 16, grey.color_type = PNG_COLOR_TYPE_GRAY;
  grey.rows = {{0x10, 0xff}};
  EXPECT_EQ(PixelAt(DecodePng(Encode(grey), "grey16.png"), 0, 0), (Px{17, 17, 17, 255}));
}

TEST(PngTest, EmptyFileIsNotAPng) {
  try {
    DecodePng({}, "empty.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "empty.png: error: not a PNG file");
  }
}

}  // namespace
}  // namespace unfurl
