// The colour bar over a rendered frame: its gradient runs from the first stop at the bottom to the
// last at the top, at the right of the picture, and the rest of the picture is left alone.
#include "plot/overlay.h"

#include <gtest/gtest.h>

#include <cstdlib>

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

}  // namespace
}  // namespace unfurl
