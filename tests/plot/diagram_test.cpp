// Diagrams: joints drawn where the layout maps them (pixel probes), labels in the SVG, byte-stable
// PNG and SVG, a longer link moving the drawing, the CSV of points, and the input errors' messages.
#include "plot/diagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "image/png.h"

namespace unfurl {
namespace {

// a crank and a rocker on two ground pivots, like a four-bar, in mm
DiagramSpec FourBar(double crank_mm = 60) {
  DiagramSpec spec;
  spec.title = "probe";
  spec.width_px = 600;
  spec.height_px = 450;
  const Eigen::Vector2d p1(0, 0), p6(200, 0);
  const Eigen::Vector2d p4 = p1 + crank_mm * Eigen::Vector2d(std::cos(1.2), std::sin(1.2));
  const Eigen::Vector2d p5(190, 120);
  spec.lines = {{p1, p6, DiagramStroke::kDashed, ""},
                {p1, p4, DiagramStroke::kLink, "L₁"},
                {p4, p5, DiagramStroke::kLink, "L₄"},
                {p6, p5, DiagramStroke::kLink, "L₅"}};
  spec.joints = {{p1, "p₁", true, -M_PI / 2}, {p4, "p₄"}, {p5, "p₅"}, {p6, "p₆", true, -M_PI / 2}};
  spec.angles = {{p1, 0, 1.2, 25, "θ₁"}};
  spec.dimensions = {{p6, p5, -20, "L₅ = 120 mm"}};
  return spec;
}

bool Dark(const Image& image, const Eigen::Vector2d& p_px) {
  const std::uint8_t* c = image.Pixel(static_cast<int>(std::floor(p_px.x())), static_cast<int>(std::floor(p_px.y())));
  return c[0] < 100 && c[1] < 100 && c[2] < 100;
}

bool White(const Image& image, const Eigen::Vector2d& p_px) {
  const std::uint8_t* c = image.Pixel(static_cast<int>(std::floor(p_px.x())), static_cast<int>(std::floor(p_px.y())));
  return c[0] == 255 && c[1] == 255 && c[2] == 255;
}

TEST(DiagramTest, LayoutKeepsOneScaleAndFlipsY) {
  const DiagramLayout layout = ComputeDiagramLayout(FourBar());
  const Eigen::Vector2d a = layout.ToPixel({0, 0}), b = layout.ToPixel({100, 100});
  EXPECT_NEAR(b.x() - a.x(), 100 * layout.px_per_mm, 1e-9);
  EXPECT_NEAR(a.y() - b.y(), 100 * layout.px_per_mm, 1e-9);  // +y up in mm, down in pixels
  EXPECT_GT(layout.px_per_mm, 1.0);
}

// each joint is a white pin in a dark ring of radius 5 px at the pixel its point maps to
TEST(DiagramTest, JointsAreDrawnWhereTheGeometryMapsThem) {
  const DiagramSpec spec = FourBar();
  const DiagramLayout layout = ComputeDiagramLayout(spec);
  const Image image = DecodePng(RenderDiagramPng(spec), "diagram.png");
  ASSERT_EQ(image.width, 600);
  ASSERT_EQ(image.height, 450);
  for (const DiagramJoint& joint : spec.joints) {
    const Eigen::Vector2d c = layout.ToPixel(joint.p_mm);
    EXPECT_TRUE(White(image, c + Eigen::Vector2d(0.5, 0.5))) << joint.label;  // the pin's face
    int dark = 0;
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      dark += Dark(image, c + 5.0 * Eigen::Vector2d(std::cos(a), std::sin(a))) ? 1 : 0;
    }
    EXPECT_GE(dark, 6) << joint.label;  // the ring, where no label or link is lighter
  }
  // background inside the linkage, away from every line
  EXPECT_TRUE(White(image, layout.ToPixel({110, 50})));
  EXPECT_TRUE(White(image, {3, image.height - 3.0}));
}

TEST(DiagramTest, SvgHasTheTitleAndEveryLabelAsText) {
  const std::string svg = RenderDiagramSvg(FourBar());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<title>probe</title>"), std::string::npos);
  for (const char* label : {"p₁", "p₄", "p₅", "p₆", "L₁", "L₄", "L₅", "θ₁", "L₅ = 120 mm"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
  EXPECT_NE(svg.find("<desc>Labels: p₁, p₄, p₅, p₆, L₁, L₄, L₅, θ₁, L₅ = 120 mm</desc>"), std::string::npos);
}

TEST(DiagramTest, SameSpecGivesTheSameBytes) {
  EXPECT_EQ(RenderDiagramSvg(FourBar()), RenderDiagramSvg(FourBar()));
  EXPECT_EQ(RenderDiagramPng(FourBar()), RenderDiagramPng(FourBar()));
}

// a longer crank moves p4 in the picture: its ring is where the new geometry maps it, and where
// the old p4 was is now background
TEST(DiagramTest, ALongerLinkMovesTheDrawing) {
  const DiagramSpec short_crank = FourBar(60), long_crank = FourBar(100);
  EXPECT_NE(RenderDiagramSvg(short_crank), RenderDiagramSvg(long_crank));
  const Eigen::Vector2d old_p4 = ComputeDiagramLayout(short_crank).ToPixel(short_crank.joints[1].p_mm);
  const Eigen::Vector2d new_p4 = ComputeDiagramLayout(long_crank).ToPixel(long_crank.joints[1].p_mm);
  EXPECT_GT((new_p4 - old_p4).norm(), 40.0);
  const Image image = DecodePng(RenderDiagramPng(long_crank), "long.png");
  EXPECT_TRUE(Dark(image, new_p4 + Eigen::Vector2d(5, 0)) || Dark(image, new_p4 + Eigen::Vector2d(-5, 0)));
  EXPECT_TRUE(White(image, old_p4 + Eigen::Vector2d(8, 8)));
}

TEST(DiagramTest, CsvListsTheLabelledPoints) {
  EXPECT_EQ(DiagramCsv(FourBar()).rfind("label,x_mm,y_mm\np₁,0,0\np₄,21.74", 0), 0u);
}

bool BoxesOverlap(const DiagramLabelBox& a, const DiagramLabelBox& b) {
  return std::min(a.x1_px, b.x1_px) > std::max(a.x0_px, b.x0_px) && std::min(a.y1_px, b.y1_px) > std::max(a.y0_px, b.y0_px);
}

bool BoxHitsPolygon(const DiagramLabelBox& box, const std::vector<Eigen::Vector2d>& polygon) {
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const Eigen::Vector2d& p : polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return std::min(box.x1_px, hi.x()) > std::max(box.x0_px, lo.x()) && std::min(box.y1_px, hi.y()) > std::max(box.y0_px, lo.y());
}

// a joint at a slider block's centre (the six-bar's p3): its label goes outside the block, though
// no stroke crosses the block's inside; the placement lists the block and the ground symbols
TEST(DiagramTest, AJointLabelKeepsOutOfItsSliderBlock) {
  DiagramSpec spec;
  spec.title = "slider";
  spec.width_px = 400;
  spec.height_px = 300;
  DiagramSlider slider;
  slider.p_mm = Eigen::Vector2d(100, 0);
  slider.length_mm = 60;
  slider.height_mm = 40;
  slider.guide_a_mm = Eigen::Vector2d(0, -20);
  slider.guide_b_mm = Eigen::Vector2d(200, -20);
  spec.sliders = {slider};
  spec.lines = {{Eigen::Vector2d(0, 60), Eigen::Vector2d(100, 0), DiagramStroke::kLink, ""}};
  spec.joints = {{Eigen::Vector2d(100, 0), "p₃"}, {Eigen::Vector2d(0, 60), "p₂", true, M_PI}};
  const DiagramPlacement placement = PlaceDiagram(spec);
  ASSERT_EQ(placement.slider_blocks_px.size(), 1u);
  ASSERT_EQ(placement.ground_symbols_px.size(), 1u);
  ASSERT_EQ(placement.labels.size(), 2u);
  EXPECT_EQ(placement.labels[0].text, "p₃");
  EXPECT_FALSE(BoxHitsPolygon(placement.labels[0], placement.slider_blocks_px[0]));
  // the ground symbol lies on the side it was asked for: left of p2
  for (const Eigen::Vector2d& q : placement.ground_symbols_px[0]) {
    EXPECT_LE(q.x(), placement.layout.ToPixel(Eigen::Vector2d(0, 60)).x() + 1e-9);
  }
  EXPECT_FALSE(BoxesOverlap(placement.labels[0], placement.labels[1]));
}

// an axis is a dash-dot centre line: dark pixels along it with gaps
TEST(DiagramTest, AnAxisIsADashDotLine) {
  DiagramSpec spec = FourBar();
  spec.lines.push_back({Eigen::Vector2d(-50, 150), Eigen::Vector2d(250, 150), DiagramStroke::kAxis, ""});
  const DiagramLayout layout = ComputeDiagramLayout(spec);
  const Image image = DecodePng(RenderDiagramPng(spec), "axis.png");
  const double y = layout.ToPixel(Eigen::Vector2d(0, 150)).y();
  int ink = 0, gaps = 0;
  bool last = false;
  for (double x = layout.ToPixel(Eigen::Vector2d(0, 150)).x(); x < layout.ToPixel(Eigen::Vector2d(200, 150)).x(); x += 1) {
    const std::uint8_t* c = image.Pixel(static_cast<int>(x), static_cast<int>(y));
    const bool dark = c[0] < 200;
    ink += dark ? 1 : 0;
    gaps += (last && !dark) ? 1 : 0;
    last = dark;
  }
  EXPECT_GT(ink, 50);
  EXPECT_GT(gaps, 10);  // a gap every 19 px
}

TEST(DiagramTest, BadInputIsAnErrorNamingTheDiagram) {
  DiagramSpec empty;
  empty.title = "nothing";
  try {
    RenderDiagramPng(empty);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: diagram 'nothing': nothing to draw");
  }
  DiagramSpec bad = FourBar();
  bad.joints[2].p_mm.x() = NAN;
  try {
    RenderDiagramSvg(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: diagram 'probe': joint 'p₅': coordinate is not finite");
  }
  DiagramSpec tiny = FourBar();
  tiny.width_px = 10;
  EXPECT_THROW(ComputeDiagramLayout(tiny), InputError);
}

}  // namespace
}  // namespace unfurl
