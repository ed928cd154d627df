// Image comparison: tolerances per channel and per share of pixels, and the diff picture.
#include "image/diff.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

Image Flat(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::uint8_t& c : image.rgba) c = value;
  return image;
}

TEST(DiffTest, IdenticalImagesPass) {
  const DiffResult r = CompareImages(Flat(10, 10, 100), Flat(10, 10, 100), DiffOptions{});
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.failing_pixels, 0);
  EXPECT_EQ(r.max_error, 0.0);
}

TEST(DiffTest, OneLevelIsWithinTheDefaultTolerance) {
  EXPECT_TRUE(CompareImages(Flat(10, 10, 100), Flat(10, 10, 101), DiffOptions{}).passed);
  EXPECT_FALSE(CompareImages(Flat(10, 10, 100), Flat(10, 10, 102), DiffOptions{}).passed);
}

TEST(DiffTest, FailPercentAllowsAFewPixels) {
  Image b = Flat(10, 10, 100);
  b.Pixel(3, 4)[1] = 200;  // one pixel of a hundred, green channel
  DiffOptions options;
  DiffResult r = CompareImages(Flat(10, 10, 100), b, options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_pixels, 1);
  EXPECT_EQ(r.worst_x, 3);
  EXPECT_EQ(r.worst_y, 4);
  EXPECT_NEAR(r.max_error, 100.0 / 255.0, 1e-12);
  EXPECT_EQ(r.Summary(options.fail),
            "1 of 100 pixels (1.0000%) differ by more than 0.0039; max 0.3922 at (3, 4), mean 0.003922");
  options.fail_percent = 1.0;
  EXPECT_TRUE(CompareImages(Flat(10, 10, 100), b, options).passed);
  options.fail_percent = 0.5;
  EXPECT_FALSE(CompareImages(Flat(10, 10, 100), b, options).passed);
}

TEST(DiffTest, AlphaCounts) {
  Image b = Flat(4, 4, 100);
  b.Pixel(0, 0)[3] = 0;
  EXPECT_FALSE(CompareImages(Flat(4, 4, 100), b, DiffOptions{}).passed);
}

TEST(DiffTest, DifferentSizesNeverPass) {
  const DiffResult r = CompareImages(Flat(4, 4, 0), Flat(4, 5, 0), DiffOptions{});
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.same_size);
}

TEST(DiffTest, DiffImageMarksFailingPixelsRed) {
  Image b = Flat(4, 4, 100);
  b.Pixel(2, 1)[0] = 0;
  const Image d = MakeDiffImage(Flat(4, 4, 100), b, DiffOptions{});
  EXPECT_EQ(d.Pixel(2, 1)[0], 255);
  EXPECT_EQ(d.Pixel(2, 1)[1], 0);
  EXPECT_EQ(d.Pixel(0, 0)[0], d.Pixel(0, 0)[1]);  // grey elsewhere
}

}  // namespace
}  // namespace unfurl
