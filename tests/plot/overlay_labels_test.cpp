// Part labels and the legend (plot/overlay.cpp): labels stack outside the drawing without
// overlapping, no leader crosses another label's box, a dot marks each anchor; the legend's
// swatches are in its box in their own colours.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/overlay.h"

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

// a drawing that is a disc of radius r about (cx, cy)
LabelArea Disc(int height, double cx, double cy, double r) {
  LabelArea area;
  for (int y = 0; y < height; ++y) {
    const double dy = y + 0.5 - cy;
    if (std::abs(dy) >= r) {
      area.rows.emplace_back(1e300, -1e300);
    } else {
      const double half = std::sqrt(r * r - dy * dy);
      area.rows.emplace_back(cx - half, cx + half);
    }
  }
  return area;
}

bool Overlap(const OverlayBox& a, const OverlayBox& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// whether the segment p-q passes through the inside of `box` (Liang-Barsky clipping)
bool Crosses(double px, double py, double qx, double qy, const OverlayBox& box) {
  double t0 = 0, t1 = 1;
  const double dx = qx - px, dy = qy - py;
  const double p[] = {-dx, dx, -dy, dy};
  const double q[] = {px - box.x, box.x + box.w - px, py - box.y, box.y + box.h - py};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
  }
  return t0 < t1;
}

std::vector<Label> SixLabels() {
  // bunched anchors on both sides, two at the same height
  return {{"feed horn", 470, 120}, {"rib", 400, 260}, {"gold-plated Mo knit", 380, 262},
          {"hub", 520, 300},       {"slider", 560, 310}, {"rope", 590, 400}};
}

TEST(OverlayLabelsTest, LabelsStackOutsideTheDrawingAndLeadersCrossNoOtherBox) {
  const int w = 960, h = 540;
  const LabelArea area = Disc(h, 480, 270, 230);
  const std::vector<PlacedLabel> placed = LayOutLabels(SixLabels(), area, w, h);
  ASSERT_EQ(placed.size(), 6u);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const PlacedLabel& a = placed[i];
    EXPECT_GE(a.box.x, 0) << a.label.text;
    EXPECT_LE(a.box.x + a.box.w, w) << a.label.text;
    EXPECT_GE(a.box.y, 0) << a.label.text;
    EXPECT_LE(a.box.y + a.box.h, h) << a.label.text;
    EXPECT_EQ(a.left, a.label.anchor_x < 480) << a.label.text;
    // outside the disc over the box's rows: there is room either side
    for (int y = static_cast<int>(a.box.y); y < static_cast<int>(a.box.y + a.box.h); ++y) {
      const auto& [lo, hi] = area.rows[static_cast<std::size_t>(y)];
      if (lo > hi) continue;
      EXPECT_TRUE(a.box.x + a.box.w <= lo || a.box.x >= hi) << a.label.text << " row " << y;
    }
    for (std::size_t j = 0; j < placed.size(); ++j) {
      if (i == j) continue;
      EXPECT_FALSE(Overlap(a.box, placed[j].box)) << a.label.text << " / " << placed[j].label.text;
      EXPECT_FALSE(Crosses(a.label.anchor_x, a.label.anchor_y, a.leader_x, a.leader_y, placed[j].box))
          << a.label.text << "'s leader crosses " << placed[j].label.text;
    }
  }
}

TEST(OverlayLabelsTest, ColumnsKeepClearOfOtherOverlays) {
  const int w = 960, h = 540;
  LabelArea area = Disc(h, 480, 270, 230);
  area.top_left = 200;
  area.bottom_right = 150;
  for (const PlacedLabel& p : LayOutLabels(SixLabels(), area, w, h)) {
    if (p.left) {
      EXPECT_GE(p.box.y, 200) << p.label.text;
    } else {
      EXPECT_LE(p.box.y + p.box.h, h - 150) << p.label.text;
    }
  }
}

TEST(OverlayLabelsTest, ADotMarksEachAnchor) {
  Image image = Grey(960, 540);
  const std::vector<PlacedLabel> placed = LayOutLabels({{"hub", 480, 270}}, Disc(540, 480, 270, 100), 960, 540);
  DrawLabels(placed, &image);
  const std::uint8_t* dot = image.Pixel(480, 270);
  EXPECT_LT(dot[0], 60);  // dark, on the grey 90
  // the box is light, the text on it dark
  const OverlayBox& box = placed[0].box;
  const std::uint8_t* corner = image.Pixel(static_cast<int>(box.x + 2), static_cast<int>(box.y + 2));
  EXPECT_GT(corner[0], 200);
  // far from the label, untouched
  EXPECT_EQ(image.Pixel(900, 20)[0], 90);
}

TEST(OverlayLabelsTest, LegendSwatchesAreInItsBoxInTheirColours) {
  Image image = Grey(960, 540);
  const std::vector<LegendEntry> entries = {{"anodised red", {0.9, 0.1, 0.1}},
                                            {"anodised blue", {0.1, 0.2, 0.9}},
                                            {"green", {0.1, 0.8, 0.2}}};
  const OverlayBox box = LegendBox("Materials", entries, 960, 540);
  ASSERT_FALSE(box.empty());
  EXPECT_LT(box.x, 30);
  EXPECT_LT(box.y, 30);
  DrawLegend("Materials", entries, &image);
  for (const LegendEntry& e : entries) {
    int inside = 0, outside = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.Pixel(x, y);
        if (std::abs(p[0] - e.color.r * 255) > 2 || std::abs(p[1] - e.color.g * 255) > 2 ||
            std::abs(p[2] - e.color.b * 255) > 2) {
          continue;
        }
        const bool in = x >= box.x && x < box.x + box.w && y >= box.y && y < box.y + box.h;
        (in ? inside : outside)++;
      }
    }
    EXPECT_GE(inside, 25) << e.text;  // a swatch of at least 5 x 5 px
    EXPECT_EQ(outside, 0) << e.text;
  }
  // no entries: nothing drawn
  Image plain = Grey(64, 64);
  DrawLegend("Materials", {}, &plain);
  EXPECT_EQ(plain.rgba, Grey(64, 64).rgba);
  EXPECT_TRUE(LegendBox("Materials", {}, 64, 64).empty());
  // a thumbnail gets neither labels nor legend
  Image thumb = Grey(240, 135);
  DrawLegend("Materials", entries, &thumb);
  EXPECT_EQ(thumb.rgba, Grey(240, 135).rgba);
  EXPECT_TRUE(LayOutLabels({{"hub", 120, 60}}, LabelArea{}, 240, 135).empty());
}

}  // namespace
}  // namespace unfurl
