// Tests of app/composite.cpp: column meanings, column patterns, a composite's layout, its errors and
// what Compose draws where (src/app is a program, so its source is compiled in; no GL).
#include "app/composite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"

namespace unfurl {
namespace {

// x = 10 t, theta0 = 200 + 5 t, rope0/rope1 in N, over t = 0..8 s
DataTable Table() {
  DataTable table;
  table.columns = {"t_s", "x_mm", "theta0_deg", "x_dot_mm_s", "rope0_N", "rope1_N"};
  table.digits = {6, 6, 6, 6, 6, 6};
  for (int i = 0; i <= 16; ++i) {
    const double t = 0.5 * i;
    table.rows.push_back({t, 10 * t, 200 + 5 * t, 4 - std::abs(t - 4), 0.5 * t, 0.25 * t});
  }
  return table;
}

CompositeDesc Desc(const std::string& layout, std::vector<CompositePlotDesc> plots) {
  CompositeDesc desc;
  desc.name.value = "c";
  desc.view.value = "iso";
  desc.layout.value = layout;
  desc.plot_share.value = 0.4;
  desc.loc = SourceLoc{"s.toml", 20, 1};
  desc.plots = std::move(plots);
  return desc;
}

CompositePlotDesc Plot(const std::string& x, std::vector<std::string> y, int line) {
  CompositePlotDesc plot;
  plot.x = {x, SourceLoc{"s.toml", line, 5}};
  plot.y = {std::move(y), SourceLoc{"s.toml", line + 1, 5}};
  plot.loc = SourceLoc{"s.toml", line - 1, 1};
  return plot;
}

std::string ErrorOf(const CompositeDesc& desc, int width = 960, int height = 540) {
  const DataTable table = Table();
  try {
    CompositeFrame frame(desc, table, "title", width, height);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CompositeTest, ColumnsSayWhatTheyHoldAndInWhatUnit) {
  auto meaning = [](const std::string& c) {
    const ColumnMeaning m = MeaningOfColumn(c);
    return m.quantity + " | " + m.unit;
  };
  EXPECT_EQ(meaning("t_s"), "t | s");
  EXPECT_EQ(meaning("theta1_deg"), "\xCE\xB8\xE2\x82\x81 | \xC2\xB0");              // θ₁ | °
  EXPECT_EQ(meaning("theta0_dot_deg_s"), "d\xCE\xB8\xE2\x82\x80/dt | \xC2\xB0/s");  // dθ₀/dt | °/s
  EXPECT_EQ(meaning("x_ddot_mm_s2"), "\xE1\xBA\x8D | mm/s\xC2\xB2");                // ẍ | mm/s²
  EXPECT_EQ(meaning("p12_y_mm"), "p\xE2\x82\x81\xE2\x82\x82 y | mm");                // p₁₂ y
  EXPECT_EQ(meaning("rope3_N"), "rope 3 tension | N");
  EXPECT_EQ(meaning("spring0_Nmm"), "spring 0 torque | N\xC2\xB7mm");
  EXPECT_EQ(meaning("ring_slider2_mm_s"), "ring slider 2 | mm/s");
  EXPECT_EQ(meaning("latched4"), "rib 4 latched | ");
  EXPECT_EQ(meaning("ring_out_of_step_deg"), "ring out of step | \xC2\xB0");
}

TEST(CompositeTest, PatternsExpandInTableOrderAndUnknownNamesAreErrors) {
  const DataTable table = Table();
  const SourceLoc loc{"s.toml", 7, 5};
  EXPECT_EQ(ExpandColumns({"rope*_N"}, table, loc, "p"), (std::vector<std::string>{"rope0_N", "rope1_N"}));
  EXPECT_EQ(ExpandColumns({"x_mm", "rope1_N"}, table, loc, "p"), (std::vector<std::string>{"x_mm", "rope1_N"}));
  try {
    ExpandColumns({"theta9_deg"}, table, loc, "composite 'c': plot 1: y");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.toml:7:5: error: composite 'c': plot 1: y: no column 'theta9_deg' in this scene's data; did you "
              "mean 'theta0_deg'?; `unfurl solve` prints the columns in its first line");
  }
  try {
    ExpandColumns({"rib*_deg"}, table, loc, "p");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column matches 'rib*_deg'"), std::string::npos) << e.what();
  }
}

TEST(CompositeTest, BadPlotsAreNamedWithTheirLine) {
  EXPECT_EQ(ErrorOf(Desc("right", {Plot("t_s", {"x_mm"}, 10), Plot("x_speed", {"theta0_deg"}, 13)})),
            "s.toml:13:5: error: composite 'c': plot 2: x: no column 'x_speed' in this scene's data; `unfurl solve` "
            "prints the columns in its first line");
  EXPECT_EQ(ErrorOf(Desc("right", {Plot("t_s", {"x_mm", "theta0_deg"}, 10)})),
            "s.toml:11:5: error: composite 'c': plot 1: y mixes units: 'x_mm' is in mm, 'theta0_deg' in \xC2\xB0; "
            "give each unit its own [[composite.plot]]");
  // a bad column is an error at any size; a size too small for the plots is CompositeTooSmall
  EXPECT_EQ(ErrorOf(Desc("right", {Plot("t_s", {"x_mm"}, 10), Plot("t_s", {"x_speed"}, 13)}), 160, 90).rfind(
                "s.toml:14:5: error: composite 'c': plot 2: y: no column 'x_speed'", 0),
            0u);
  const DataTable table = Table();
  try {
    CompositeFrame(Desc("below", {Plot("t_s", {"x_mm"}, 10), Plot("t_s", {"rope0_N"}, 13)}), table, "T", 240, 135);
    ADD_FAILURE() << "no error";
  } catch (const CompositeTooSmall& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.toml:20:1: error: composite 'c': not drawn at 240x135: plot 1's 120x45 px panel is too small for its "
              "labels");
  }
  EXPECT_EQ(ErrorOf(Desc("right", {Plot("t_s", {"x_mm"}, 10)}), 480, 270), "no error");
  EXPECT_EQ(ErrorOf(Desc("below", {Plot("t_s", {"x_mm"}, 10), Plot("t_s", {"rope*_N"}, 13)})), "no error");
}

TEST(CompositeTest, LayoutsGiveTheViewTheRest) {
  const DataTable table = Table();
  const CompositeFrame right(Desc("right", {Plot("t_s", {"x_mm"}, 10), Plot("t_s", {"rope0_N"}, 13)}), table, "T", 1000, 600);
  EXPECT_EQ(right.ViewWidth(), 600);  // 40 % of the width to the plots
  EXPECT_EQ(right.ViewHeight(), 600 - 39);  // under the 6.5 % title strip
  const CompositeFrame below(Desc("below", {Plot("t_s", {"x_mm"}, 10)}), table, "T", 1000, 600);
  EXPECT_EQ(below.ViewWidth(), 1000);
  EXPECT_EQ(below.ViewHeight(), 561 - 224);  // 40 % of the height under the strip to the plots
}

TEST(CompositeTest, AgainstTimeTheCursorFollowsAgainstAColumnTheLineGrows) {
  const DataTable table = Table();
  const CompositeFrame frame(Desc("right", {Plot("t_s", {"x_mm"}, 10), Plot("x_mm", {"x_dot_mm_s"}, 13)}),
                             table, "T", 960, 540);
  const PlotSpec timed = frame.PlotAt(0, 2.25);
  ASSERT_TRUE(timed.cursor_x.has_value());
  EXPECT_EQ(*timed.cursor_x, 2.25);
  ASSERT_EQ(timed.series.size(), 1u);
  EXPECT_EQ(timed.series[0].x.size(), 17u);  // the whole line
  EXPECT_EQ(timed.x.label, "t (s)");
  EXPECT_EQ(timed.y.label, "x (mm)");
  const CompositeFrame grows(Desc("right", {Plot("x_mm", {"rope0_N", "rope1_N"}, 10)}), table, "T", 960, 540);
  const PlotSpec at = grows.PlotAt(0, 2.25);
  EXPECT_FALSE(at.cursor_x.has_value());
  ASSERT_EQ(at.series.size(), 4u);  // two faded whole lines, then the two lines so far
  EXPECT_TRUE(at.series[0].label.empty());
  EXPECT_EQ(at.series[0].x.size(), 17u);
  EXPECT_EQ(at.series[2].label, "rope 0 tension");
  // t = 0, 0.5, 1, 1.5, 2, then the point at 2.25, interpolated
  ASSERT_EQ(at.series[2].x.size(), 6u);
  EXPECT_DOUBLE_EQ(at.series[2].x.back(), 22.5);
  EXPECT_DOUBLE_EQ(at.series[2].y.back(), 1.125);
  EXPECT_DOUBLE_EQ(at.series[3].y.back(), 0.5625);
  EXPECT_TRUE(at.series[2].dot_at_end);  // "now" on each line drawn so far
  EXPECT_FALSE(at.series[0].dot_at_end);
  EXPECT_EQ(at.y.label, "rope tension (N)");
}

TEST(CompositeTest, ComposePutsTheViewInPlaceAndMovesOnlyThePlots) {
  const DataTable table = Table();
  const CompositeFrame frame(Desc("right", {Plot("t_s", {"x_mm"}, 10)}), table, "T", 960, 540);
  Image view(frame.ViewWidth(), frame.ViewHeight());
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      std::uint8_t* p = view.Pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = 77;
      p[3] = 255;
    }
  }
  Image early, late, again;
  frame.Compose(view, 1.0, "t = 1.00 s", &early);
  frame.Compose(view, 7.0, "t = 1.00 s", &late);
  frame.Compose(view, 1.0, "t = 1.00 s", &again);
  ASSERT_EQ(early.width, 960);
  ASSERT_EQ(early.height, 540);
  EXPECT_EQ(early.rgba, again.rgba);  // deterministic
  const int strip = 540 - frame.ViewHeight();
  for (int y = 0; y < view.height; y += 7) {
    for (int x = 0; x < view.width; x += 5) {
      ASSERT_EQ(std::memcmp(early.Pixel(x, strip + y), view.Pixel(x, y), 4), 0) << x << "," << y;
    }
  }
  // the view and the strip are the same at both times; the plot's panel is not
  long long view_diff = 0, plot_diff = 0;
  for (int y = 0; y < 540; ++y) {
    for (int x = 0; x < 960; ++x) {
      const bool differs = std::memcmp(early.Pixel(x, y), late.Pixel(x, y), 4) != 0;
      (x < frame.ViewWidth() ? view_diff : plot_diff) += differs;
    }
  }
  EXPECT_EQ(view_diff, 0);
  EXPECT_GT(plot_diff, 100);
}

}  // namespace
}  // namespace unfurl
