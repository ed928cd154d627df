// Image comparison: tolerances per channel and per share of pixels, and the diff picture.
#include "image/diff.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

// every colour channel `value`, alpha `alpha` (opaque unless given)
Image Flat(int w, int h, std::uint8_t value, std::uint8_t alpha = 255) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? alpha : value;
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

// --- idiff's thresholds: strictly greater fails, so a difference of exactly T passes ---

TEST(DiffTest, AChannelExactlyAtTheThresholdPassesOneLevelMoreFails) {
  DiffOptions options;
  options.fail = 0.2;  // 51 levels of 255 exactly
  Image b = Flat(4, 4, 100);
  b.Pixel(1, 1)[0] = 151;
  EXPECT_TRUE(CompareImages(Flat(4, 4, 100), b, options).passed);
  EXPECT_EQ(CompareImages(Flat(4, 4, 100), b, options).failing_pixels, 0);
  b.Pixel(1, 1)[0] = 152;
  EXPECT_FALSE(CompareImages(Flat(4, 4, 100), b, options).passed);
  options.fail = 0.0;  // any difference fails, as idiff's 1e-6 does on 8-bit pictures
  b.Pixel(1, 1)[0] = 101;
  EXPECT_FALSE(CompareImages(Flat(4, 4, 100), b, options).passed);
}

// idiff: the test fails when failing > P% of the pixels, strictly
TEST(DiffTest, FailPercentIsStrict) {
  Image b = Flat(10, 10, 100);
  b.Pixel(0, 0)[0] = 0;
  b.Pixel(1, 0)[0] = 0;  // 2 of 100 pixels
  DiffOptions options;
  options.fail_percent = 2.0;
  EXPECT_TRUE(CompareImages(Flat(10, 10, 100), b, options).passed);
  options.fail_percent = 1.99;
  EXPECT_FALSE(CompareImages(Flat(10, 10, 100), b, options).passed);
}

TEST(DiffTest, AllowFailuresPassesUpToNPixelsWhateverTheirShare) {
  Image b = Flat(2, 2, 100);
  for (int x = 0; x < 2; ++x) b.Pixel(x, 0)[2] = 255;  // 2 of 4 pixels: 50 %
  DiffOptions options;
  options.allow_failures = 2;
  DiffResult r = CompareImages(Flat(2, 2, 100), b, options);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.failing_pixels, 2);
  options.allow_failures = 1;
  EXPECT_FALSE(CompareImages(Flat(2, 2, 100), b, options).passed);
  // either allowance suffices: 50 % allowed with no pixel allowed passes too
  options.allow_failures = 0;
  options.fail_percent = 50.0;
  EXPECT_TRUE(CompareImages(Flat(2, 2, 100), b, options).passed);
}

TEST(DiffTest, HardFailFailsWhateverTheAllowances) {
  Image b = Flat(10, 10, 100);
  b.Pixel(4, 4)[1] = 200;  // 100 levels: 0.392
  DiffOptions options;
  options.fail_percent = 50.0;
  options.allow_failures = 10;
  options.hard_fail = 100.0 / 255.0;  // exactly the difference: not beyond it
  EXPECT_TRUE(CompareImages(Flat(10, 10, 100), b, options).passed);
  options.hard_fail = 0.39;
  EXPECT_FALSE(CompareImages(Flat(10, 10, 100), b, options).passed);
}

TEST(DiffTest, WarningsReportButNeverFail) {
  Image b = Flat(10, 10, 100);
  b.Pixel(2, 2)[0] = 101;  // one level: within --fail's default, beyond --warn's
  DiffOptions options;
  DiffResult r = CompareImages(Flat(10, 10, 100), b, options);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.verdict, DiffVerdict::kWarn);
  EXPECT_EQ(r.warning_pixels, 1);
  EXPECT_EQ(r.failing_pixels, 0);
  options.warn_percent = 1.0;  // 1 of 100 is not more than 1 %
  EXPECT_EQ(CompareImages(Flat(10, 10, 100), b, options).verdict, DiffVerdict::kPass);
  options.warn_percent = 0.0;
  options.warn = 1.0 / 255.0;  // exactly the difference
  EXPECT_EQ(CompareImages(Flat(10, 10, 100), b, options).verdict, DiffVerdict::kPass);
  // the strictest warnings over a failing picture: still a failure, not a warning
  options.warn = 0.0;
  options.hard_warn = 0.0;
  b.Pixel(3, 3)[0] = 0;
  r = CompareImages(Flat(10, 10, 100), b, options);
  EXPECT_EQ(r.verdict, DiffVerdict::kFail);
  // and the strictest warnings alone never fail
  options.fail = 1.0;
  r = CompareImages(Flat(10, 10, 100), b, options);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.verdict, DiffVerdict::kWarn);
}

TEST(DiffTest, HardWarnWarnsOnOnePixel) {
  Image b = Flat(10, 10, 100);
  b.Pixel(0, 0)[0] = 110;  // 10 levels
  DiffOptions options;
  options.fail = 0.1;
  options.warn = 0.1;
  EXPECT_EQ(CompareImages(Flat(10, 10, 100), b, options).verdict, DiffVerdict::kPass);
  options.hard_warn = 0.03;
  EXPECT_EQ(CompareImages(Flat(10, 10, 100), b, options).verdict, DiffVerdict::kWarn);
}

// --- alpha ---

TEST(DiffTest, PremultipliedAlphaIgnoresTheColourOfTransparentPixels) {
  Image a = Flat(2, 1, 0, 0), b = Flat(2, 1, 0, 0);
  a.Pixel(0, 0)[0] = 255;  // a red and a black pixel, both fully transparent
  DiffOptions options;
  options.alpha = DiffAlpha::kChannel;  // every channel as stored: they differ
  EXPECT_FALSE(CompareImages(a, b, options).passed);
  options.alpha = DiffAlpha::kPremultiplied;  // the default: what a viewer sees, the same
  EXPECT_TRUE(CompareImages(a, b, options).passed);
  EXPECT_TRUE(CompareImages(a, b, DiffOptions{}).passed);
  EXPECT_EQ(CompareImages(a, b, options).max_error, 0.0);
  // half transparent: 255 * 128 / 65025 = 0.502 of the colour counts
  a.Pixel(1, 0)[0] = 255, a.Pixel(1, 0)[3] = 128, b.Pixel(1, 0)[3] = 128;
  EXPECT_NEAR(CompareImages(a, b, options).max_error, 255.0 * 128.0 / 65025.0, 1e-15);
  // alpha itself counts in either mode
  b.Pixel(1, 0)[0] = 255, b.Pixel(1, 0)[3] = 129;
  EXPECT_NEAR(CompareImages(a, b, options).max_error, 255.0 / 65025.0, 1e-15);
}

// --- pixelmatch's perceptual test ---

TEST(DiffTest, PerceptualThresholdOnAGreyChange) {
  // a grey change of d levels has YIQ delta 0.5053 d^2 (I and Q cancel); the threshold 0.1 allows
  // 35215 * 0.01 = 352.15: d = 26 gives 341.6, d = 27 gives 368.4
  DiffOptions options;
  options.perceptual = true;
  const Image a = Flat(5, 5, 100);
  Image b = a;
  for (int c = 0; c < 3; ++c) b.Pixel(2, 2)[c] = 126;
  EXPECT_TRUE(CompareImages(a, b, options).passed);
  for (int c = 0; c < 3; ++c) b.Pixel(2, 2)[c] = 127;
  DiffResult r = CompareImages(a, b, options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_pixels, 1);
  EXPECT_EQ(r.aa_pixels, 0);  // a lone pixel in a flat field is no edge
  options.threshold = 0.11;   // 426.1
  EXPECT_TRUE(CompareImages(a, b, options).passed);
  // translucent pixels are blended over white first: at alpha 100 the change is 27 * 100 / 255
  // levels, far below the threshold
  options.threshold = 0.1;
  Image ta = Flat(5, 5, 100, 100), tb = Flat(5, 5, 100, 100);
  for (int c = 0; c < 3; ++c) tb.Pixel(2, 2)[c] = 127;
  EXPECT_TRUE(CompareImages(ta, tb, options).passed);
}

// a vertical edge black | 128 | white, and the same edge one pixel to the right
Image Edge(int w, int h, int aa_column) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = x < aa_column ? 0 : x == aa_column ? 128 : 255;
      std::uint8_t* p = image.Pixel(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  }
  return image;
}

TEST(DiffTest, PerceptualIgnoresAShiftedAntiAliasedEdgeUnlessAskedNotTo) {
  const Image a = Edge(12, 6, 5), b = Edge(12, 6, 6);
  DiffOptions numeric;
  EXPECT_EQ(CompareImages(a, b, numeric).failing_pixels, 12);  // columns 5 and 6
  DiffOptions options;
  options.perceptual = true;
  DiffResult r = CompareImages(a, b, options);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.failing_pixels, 0);
  EXPECT_EQ(r.aa_pixels, 12);
  options.include_aa = true;
  r = CompareImages(a, b, options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_pixels, 12);
  EXPECT_EQ(r.aa_pixels, 0);
  // a hard edge moved (no grey column) is not anti-aliasing: it fails
  Image hard_a = Edge(12, 6, 5), hard_b = Edge(12, 6, 6);
  for (int y = 0; y < 6; ++y) {
    for (int c = 0; c < 3; ++c) hard_a.Pixel(5, y)[c] = 0, hard_b.Pixel(6, y)[c] = 0;
  }
  options.include_aa = false;
  EXPECT_FALSE(CompareImages(hard_a, hard_b, options).passed);
}

// --hard-fail in perceptual mode looks at the pixels the test counts: an anti-aliased edge shifted
// by a pixel (0.502 at most) passes a hard limit of 0.3 when ignored, fails it when included
TEST(DiffTest, PerceptualHardFailSparesIgnoredAntiAliasing) {
  DiffOptions options;
  options.perceptual = true;
  options.fail_percent = 100.0;
  options.hard_fail = 0.3;
  EXPECT_TRUE(CompareImages(Edge(12, 6, 5), Edge(12, 6, 6), options).passed);
  options.include_aa = true;
  EXPECT_FALSE(CompareImages(Edge(12, 6, 5), Edge(12, 6, 6), options).passed);
}

TEST(DiffTest, PerceptualBlendsTransparentPixelsOverWhite) {
  // pixelmatch blends over white: a transparent black is white, the same as opaque white
  Image a = Flat(3, 3, 255), b = Flat(3, 3, 255);
  for (int c = 0; c < 3; ++c) b.Pixel(1, 1)[c] = 0;
  b.Pixel(1, 1)[3] = 0;
  DiffOptions options;
  options.perceptual = true;
  EXPECT_TRUE(CompareImages(a, b, options).passed);
}

TEST(DiffTest, DiffImageColoursWarningsAndAntiAliasing) {
  Image b = Flat(4, 4, 100);
  b.Pixel(1, 1)[0] = 101;  // a warning only
  const Image d = MakeDiffImage(Flat(4, 4, 100), b, DiffOptions{});
  EXPECT_EQ(d.Pixel(1, 1)[0], 255);
  EXPECT_EQ(d.Pixel(1, 1)[1], 140);
  DiffOptions options;
  options.perceptual = true;
  const Image e = MakeDiffImage(Edge(12, 6, 5), Edge(12, 6, 6), options);
  EXPECT_EQ(e.Pixel(5, 2)[1], 230);  // yellow: anti-aliased, not counted
  EXPECT_EQ(e.Pixel(5, 2)[2], 0);
}

TEST(DiffTest, SummaryNamesWarningsAndThePerceptualCounts) {
  Image b = Flat(10, 10, 100);
  b.Pixel(2, 2)[0] = 101;
  const DiffOptions options;
  EXPECT_EQ(CompareImages(Flat(10, 10, 100), b, options).Summary(options),
            "0 of 100 pixels (0.0000%) differ by more than 0.0039; max 0.0039 at (2, 2), mean 0.000039; 1 "
            "(1.0000%) by more than the warning threshold 1e-06");
  DiffOptions perceptual;
  perceptual.perceptual = true;
  EXPECT_EQ(CompareImages(Edge(12, 6, 5), Edge(12, 6, 6), perceptual).Summary(perceptual),
            "0 of 72 pixels (0.0000%) differ perceptually (YIQ threshold 0.100), 12 anti-aliased ignored; max "
            "0.5020 at (5, 0), mean 0.083333");
}

}  // namespace
}  // namespace unfurl
