// Tests of app/contact_sheet.cpp: which frames a row shows, the box filter, the sheet's layout
// (contact_sheet.cpp compiled in; no GL).
#include "app/contact_sheet.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace unfurl {
namespace {

Image Filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.Pixel(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
    }
  }
  return image;
}

TEST(ContactSheetTest, RowsShowEveryFrameUpToEightElseEightEvenlySpaced) {
  EXPECT_EQ(ContactFrames(1), std::vector<int>{0});
  EXPECT_EQ(ContactFrames(3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ContactFrames(24), (std::vector<int>{0, 3, 7, 10, 13, 16, 20, 23}));
  EXPECT_EQ(ContactFrames(8).size(), 8u);
}

TEST(ContactSheetTest, BoxScaleAveragesTheAreaEachPixelCovers) {
  // a 4x2 picture, left half black and right half white, to 2x1 and to 3x1
  Image image = Filled(4, 2, 0, 0, 0);
  for (int y = 0; y < 2; ++y) {
    for (int x = 2; x < 4; ++x) image.Pixel(x, y)[0] = 255;
  }
  const Image two = BoxScale(image, 2, 1);
  EXPECT_EQ(two.Pixel(0, 0)[0], 0);
  EXPECT_EQ(two.Pixel(1, 0)[0], 255);
  const Image three = BoxScale(image, 3, 1);
  // the middle pixel covers x in [4/3, 8/3): 2/3 black and 2/3 white, half and half
  EXPECT_NEAR(three.Pixel(1, 0)[0], 127.5, 0.6);
  EXPECT_EQ(three.Pixel(0, 0)[0], 0);
  EXPECT_EQ(three.Pixel(2, 0)[0], 255);
  EXPECT_EQ(three.Pixel(1, 0)[3], 255);
}

TEST(ContactSheetTest, ThumbnailsSitInRowsWithTheirColours) {
  std::vector<ContactRow> rows(2);
  rows[0].title = "iso";
  rows[0].cells.push_back({Filled(400, 200, 200, 30, 30), "frame 0"});
  rows[0].cells.push_back({Filled(400, 200, 30, 200, 30), "frame 1"});
  rows[1].title = "composite";
  rows[1].cells.push_back({Filled(400, 300, 30, 30, 200), "frame 0"});
  const Image sheet = MakeContactSheet(rows);
  // two columns of 200 px with a 10 px gap, 16 px margins; rows of 100 and 150 px thumbnails
  EXPECT_EQ(sheet.width, 16 + 200 + 10 + 200 + 16);
  EXPECT_EQ(sheet.height, 16 + (24 + 100 + 18) + 10 + (24 + 150 + 18) + 16);
  auto near = [](const std::uint8_t* p, int r, int g, int b) {
    return std::abs(p[0] - r) <= 1 && std::abs(p[1] - g) <= 1 && std::abs(p[2] - b) <= 1;
  };
  EXPECT_TRUE(near(sheet.Pixel(16 + 100, 16 + 24 + 50), 200, 30, 30));
  EXPECT_TRUE(near(sheet.Pixel(16 + 210 + 100, 16 + 24 + 50), 30, 200, 30));
  EXPECT_TRUE(near(sheet.Pixel(16 + 100, 16 + 142 + 10 + 24 + 75), 30, 30, 200));
  // the second row has one cell: white where its second would be
  EXPECT_TRUE(near(sheet.Pixel(16 + 210 + 100, 16 + 142 + 10 + 24 + 75), 255, 255, 255));
  EXPECT_EQ(MakeContactSheet(rows).rgba, sheet.rgba);  // deterministic
}

}  // namespace
}  // namespace unfurl
