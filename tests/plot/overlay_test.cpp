// The overlays over a rendered frame: the colour bar's gradient runs from the first stop at the
// bottom to the last at the top, at the right; the caption is dark text on a light panel at the
// bottom-left; the scale bar at the bottom-right is as long as its label says. The rest of the
// picture is left alone.
#include "plot/overlay.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace unfurl {
namespace {

Image Grey(int w, int h) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = 90;
    image.rgba[i + 3] = 255;
  }
  return image;
}

ColorBar RedToBlue() {
  ColorBar bar;
  bar.title = "axial deviation (mm)";
  bar.lo = 0;
  bar.hi = 33;
  bar.stops = {{1, 0, 0}, {0, 0, 1}};
  return bar;
}

TEST(OverlayTest, ColorBarRunsFromTheFirstStopUpToTheLast) {
  Image image = Grey(960, 540);
  DrawColorBar(RedToBlue(), &image);
  // find the bar: the reddest and the bluest pixels of the right third
  int red_y = -1, blue_y = -1, red_x = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 2 * image.width / 3; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      if (p[0] > 240 && p[1] < 20 && p[2] < 20) red_y = y, red_x = x;
      if (p[2] > 240 && p[0] < 20 && p[1] < 20 && blue_y < 0) blue_y = y;
    }
  }
  ASSERT_GE(red_y, 0);
  ASSERT_GE(blue_y, 0);
  EXPECT_GT(red_y - blue_y, 150);  // 40 % of 540 px: red at the bottom, blue at the top
  EXPECT_GT(red_x, image.width * 3 / 4);
  // the left of the picture is untouched, and everything stays opaque
  for (int y = 0; y < image.height; y += 7) {
    for (int x = 0; x < image.width / 2; x += 7) ASSERT_EQ(image.Pixel(x, y)[0], 90);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
  // deterministic
  Image again = Grey(960, 540);
  DrawColorBar(RedToBlue(), &again);
  EXPECT_EQ(again.rgba, image.rgba);
}

TEST(OverlayTest, BadColorBarsAreRefused) {
  Image image = Grey(64, 48);
  ColorBar bar = RedToBlue();
  bar.stops.pop_back();
  try {
    DrawColorBar(bar, &image);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: colour bar 'axial deviation (mm)': needs at least 2 colours");
  }
  bar = RedToBlue();
  bar.hi = 0;
  try {
    DrawColorBar(bar, &image);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: colour bar 'axial deviation (mm)': its range must be finite and increasing");
  }
}

// the smallest box holding every pixel in which `a` and `b` differ: {x0, y0, x1, y1}, x1 < 0 if none
std::array<int, 4> ChangedBox(const Image& a, const Image& b) {
  std::array<int, 4> box = {a.width, a.height, -1, -1};
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (std::memcmp(a.Pixel(x, y), b.Pixel(x, y), 4) == 0) continue;
      box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
    }
  }
  return box;
}

bool IsDark(const std::uint8_t* p) { return p[0] < 80 && p[1] < 80 && p[2] < 80; }
bool IsLight(const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; }

TEST(OverlayTest, CaptionIsDarkTextOnALightPanelAtTheBottomLeft) {
  const Image plain = Grey(960, 540);
  Image image = plain;
  DrawCaption("Test scene\nt = 4.00 s \u00b7 50 % deployed", &image);
  const std::array<int, 4> box = ChangedBox(plain, image);
  ASSERT_GE(box[2], 0);
  // inside the bottom-left, clear of the edges by the margin
  EXPECT_GT(box[0], 5);
  EXPECT_LT(box[2], image.width * 6 / 10);
  EXPECT_GT(box[1], image.height * 85 / 100);
  EXPECT_LT(box[3], image.height - 5);
  // the box is the panel: light all round its edge, the text dark inside it
  int light = 0, dark = 0;
  for (int y = box[1]; y <= box[3]; ++y) {
    for (int x = box[0]; x <= box[2]; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      const bool edge = x == box[0] || x == box[2] || y == box[1] || y == box[3];
      if (edge) {
        ASSERT_TRUE(IsLight(p)) << x << "," << y;
      }
      light += IsLight(p);
      dark += IsDark(p);
    }
  }
  EXPECT_GT(dark, 300);
  EXPECT_GT(light, 3 * dark);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
  // deterministic
  Image again = plain;
  DrawCaption("Test scene\nt = 4.00 s \u00b7 50 % deployed", &again);
  EXPECT_EQ(again.rgba, image.rgba);
}

TEST(OverlayTest, LongCaptionsAreCutShortOfTheScaleBar) {
  const Image plain = Grey(480, 270);
  Image image = plain;
  DrawCaption(std::string(200, 'W'), &image);
  const std::array<int, 4> box = ChangedBox(plain, image);
  ASSERT_GE(box[2], 0);
  EXPECT_LT(box[2], image.width * 6 / 10);
  // a short line after a long one keeps all its text: the panel is two lines tall
  Image two = plain;
  DrawCaption(std::string(200, 'W') + "\nt = 4.00 s", &two);
  const std::array<int, 4> two_box = ChangedBox(plain, two);
  EXPECT_GT(two_box[3] - two_box[1], 1.8 * (box[3] - box[1]) - 12);  // less the panel's padding
  Image empty = plain;
  DrawCaption("", &empty);
  EXPECT_EQ(empty.rgba, plain.rgba);
}

TEST(OverlayTest, NiceLengthPicksOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(NiceLength(140), 100);
  EXPECT_EQ(NiceLength(150), 200);
  EXPECT_EQ(NiceLength(400), 500);
  EXPECT_EQ(NiceLength(1000), 1000);
  EXPECT_EQ(NiceLength(7500), 10000);
  EXPECT_EQ(NiceLength(0.031), 0.02);
  // over many decades: a mantissa of 1, 2 or 5, within a factor sqrt(2.5) of the length asked for
  for (double length = 1e-3; length < 1e6; length *= 1.37) {
    const double nice = NiceLength(length);
    const double mantissa = nice / std::pow(10.0, std::floor(std::log10(nice) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << length << " -> " << nice;
    EXPECT_LE(std::abs(std::log(nice / length)), 0.5 * std::log(2.5) + 1e-12) << length;
  }
}

TEST(OverlayTest, ScaleBarIsAsLongAsItsLabelSays) {
  for (const double mm_per_pixel : {0.37, 3.7, 5.2, 12.3}) {
    const Image plain = Grey(960, 540);
    Image image = plain;
    DrawScaleBar(mm_per_pixel, &image);
    const double length_mm = ScaleBarLengthMm(mm_per_pixel, image.width);
    // the bar: the longest run of dark pixels in a row
    int best_run = 0, best_x = -1, best_y = -1;
    for (int y = 0; y < image.height; ++y) {
      int run = 0;
      for (int x = 0; x < image.width; ++x) {
        run = IsDark(image.Pixel(x, y)) ? run + 1 : 0;
        if (run > best_run) best_run = run, best_x = x - run + 1, best_y = y;
      }
    }
    EXPECT_NEAR(best_run, length_mm / mm_per_pixel, 1.0) << mm_per_pixel;
    EXPECT_GT(best_x, image.width / 2);
    EXPECT_GT(best_y, image.height * 85 / 100);
    // only the bottom-right changes
    const std::array<int, 4> box = ChangedBox(plain, image);
    EXPECT_GT(box[0], image.width / 2);
    EXPECT_GT(box[1], image.height * 80 / 100);
    EXPECT_LT(box[2], image.width - 5);
    // deterministic
    Image again = plain;
    DrawScaleBar(mm_per_pixel, &again);
    EXPECT_EQ(again.rgba, image.rgba);
  }
}

TEST(OverlayTest, BadScalesAreRefused) {
  Image image = Grey(64, 48);
  try {
    DrawScaleBar(0.0, &image);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: scale bar: mm per pixel must be finite and positive, got 0");
  }
  try {
    NiceLength(-2);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: scale bar: a nice length needs a finite positive length, got -2");
  }
}

}  // namespace
}  // namespace unfurl
