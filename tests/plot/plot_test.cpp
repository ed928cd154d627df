// Plots: PNG size and pixel probes through the layout's data-to-pixel mapping, byte-stable PNG and
// SVG, the CSV behind a plot, and every input error's message.
#include "plot/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "image/png.h"

namespace unfurl {
namespace {

// a thick horizontal line at y = 5 over x in [0, 10], on axes fixed to [0, 10]
PlotSpec HorizontalLine() {
  PlotSpec spec;
  spec.title = "probe";
  spec.x.label = "x (mm)";
  spec.y.label = "θ₀ (°)";
  spec.x.min = 0, spec.x.max = 10;
  spec.y.min = 0, spec.y.max = 10;
  Series line;
  line.label = "level";
  line.x = {0, 10};
  line.y = {5, 5};
  line.line_width_px = 6;
  line.colour = Rgb{1, 0, 0};
  spec.series = {line};
  spec.legend = LegendPosition::kNone;
  spec.width_px = 400;
  spec.height_px = 300;
  return spec;
}

// a curve like the thesis's Fig. 3.3: x (mm) against theta0 (deg)
PlotSpec Curve() {
  PlotSpec spec;
  spec.title = "x against θ₀";
  spec.x.label = "θ₀ (°)";
  spec.y.label = "x (mm)";
  Series s;
  s.label = "x";
  for (int i = 0; i <= 40; ++i) {
    s.x.push_back(213.3 + 76.1 * i / 40.0);
    s.y.push_back(70 + 71 * (1 - std::cos(M_PI / 2 * i / 40.0)));
  }
  spec.series = {s};
  return spec;
}

const std::uint8_t* PixelAt(const Image& image, double x, double y) {
  return image.Pixel(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
}

TEST(PlotTest, PngDecodesToTheGivenSize) {
  PlotSpec spec = Curve();
  spec.width_px = 640;
  spec.height_px = 360;
  const Image image = DecodePng(RenderPlotPng(spec), "plot.png");
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 360);
}

TEST(PlotTest, BackgroundIsOpaqueWhite) {
  const Image image = DecodePng(RenderPlotPng(Curve()), "plot.png");
  for (const auto& xy : {std::pair<int, int>{1, 1}, {image.width - 2, image.height - 2}, {image.width - 2, 1}}) {
    const std::uint8_t* p = image.Pixel(xy.first, xy.second);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 255);
    EXPECT_EQ(p[2], 255);
    EXPECT_EQ(p[3], 255);
  }
}

TEST(PlotTest, LayoutMapsTheAxesOntoThePlotArea) {
  const PlotLayout layout = ComputePlotLayout(HorizontalLine());
  EXPECT_EQ(layout.width_px, 400);
  EXPECT_EQ(layout.height_px, 300);
  EXPECT_DOUBLE_EQ(layout.XToPixel(0), layout.left_px);
  EXPECT_DOUBLE_EQ(layout.XToPixel(10), layout.right_px);
  EXPECT_DOUBLE_EQ(layout.YToPixel(0), layout.bottom_px);
  EXPECT_DOUBLE_EQ(layout.YToPixel(10), layout.top_px);
  // margins leave room for the labels, and the area is most of the picture
  EXPECT_GT(layout.left_px, 30);
  EXPECT_GT(layout.top_px, 20);
  EXPECT_LT(layout.right_px, 400);
  EXPECT_LT(layout.bottom_px, 300 - 30);
  EXPECT_GT(layout.right_px - layout.left_px, 250);
  EXPECT_EQ(layout.left_px, std::floor(layout.left_px));
}

TEST(PlotTest, ThickHorizontalSeriesLandsOnItsRow) {
  const PlotSpec spec = HorizontalLine();
  const PlotLayout layout = ComputePlotLayout(spec);
  const Image image = DecodePng(RenderPlotPng(spec), "plot.png");
  const double row = layout.YToPixel(5);
  for (double x : {1.0, 5.5, 9.0}) {
    // 6 px wide: the rows within 2 px of the line's centre are wholly red
    for (double dy : {-2.0, 0.0, 2.0}) {
      const std::uint8_t* p = PixelAt(image, layout.XToPixel(x), row + dy);
      EXPECT_EQ(p[0], 255) << x << " " << dy;
      EXPECT_EQ(p[1], 0) << x << " " << dy;
      EXPECT_EQ(p[2], 0) << x << " " << dy;
    }
    // 6 px away it is the background or the light grid, not red
    for (double dy : {-6.0, 6.0}) {
      const std::uint8_t* p = PixelAt(image, layout.XToPixel(x), row + dy);
      EXPECT_EQ(p[0], p[1]) << x << " " << dy;
    }
  }
}

TEST(PlotTest, PaletteColoursSeriesInTurn) {
  PlotSpec spec = HorizontalLine();
  spec.series[0].colour.reset();
  Series second = spec.series[0];
  second.y = {8, 8};
  spec.series.push_back(second);
  const PlotLayout layout = ComputePlotLayout(spec);
  const Image image = DecodePng(RenderPlotPng(spec), "plot.png");
  for (int k = 0; k < 2; ++k) {
    const Rgb want = PaletteColour(k);
    const std::uint8_t* p = PixelAt(image, layout.XToPixel(5), layout.YToPixel(k == 0 ? 5 : 8));
    EXPECT_NEAR(p[0], want.r * 255, 1) << k;
    EXPECT_NEAR(p[1], want.g * 255, 1) << k;
    EXPECT_NEAR(p[2], want.b * 255, 1) << k;
  }
  // Okabe-Ito's blue first, and the palette wraps
  EXPECT_NEAR(PaletteColour(0).b, 178 / 255.0, 1e-12);
  EXPECT_EQ(PaletteColour(8).b, PaletteColour(0).b);
  EXPECT_EQ(PaletteColour(-1).r, PaletteColour(7).r);
}

TEST(PlotTest, CursorDrawsALineAndADotOnTheSeries) {
  PlotSpec spec = HorizontalLine();
  spec.series[0].line_width_px = 1;
  spec.cursor_x = 2.5;
  const PlotLayout layout = ComputePlotLayout(spec);
  const Image image = DecodePng(RenderPlotPng(spec), "plot.png");
  const double px = layout.XToPixel(2.5);
  // the dot, radius 3.5 px, red around the crossing
  const std::uint8_t* dot = PixelAt(image, px + 2, layout.YToPixel(5) - 2);
  EXPECT_EQ(dot[0], 255);
  EXPECT_LT(dot[1], 10);
  // the line, grey, well away from the series
  const std::uint8_t* line = PixelAt(image, px, layout.YToPixel(8.5));
  EXPECT_LT(line[0], 200);
  EXPECT_EQ(line[0], line[2]);
}

TEST(PlotTest, DotAtEndMarksTheLastPointOnly) {
  PlotSpec spec = HorizontalLine();
  spec.series[0].line_width_px = 1;
  spec.series[0].x = {0, 4};
  spec.series[0].y = {5, 5};
  const PlotLayout layout = ComputePlotLayout(spec);
  // the dot, radius 3.5 px, is red 2 px above the line's end; no dot: the background there
  auto above_end = [&](const PlotSpec& s) {
    const Image image = DecodePng(RenderPlotPng(s), "plot.png");
    return std::vector<std::uint8_t>(PixelAt(image, layout.XToPixel(4), layout.YToPixel(5) - 2),
                                     PixelAt(image, layout.XToPixel(4), layout.YToPixel(5) - 2) + 3);
  };
  const std::vector<std::uint8_t> plain = above_end(spec);
  EXPECT_GT(plain[1], 200);  // not red: the 1 px line is not there
  spec.series[0].dot_at_end = true;
  const std::vector<std::uint8_t> dotted = above_end(spec);
  EXPECT_EQ(dotted[0], 255);
  EXPECT_LT(dotted[1], 10);
  // and not at the first point
  const Image image = DecodePng(RenderPlotPng(spec), "plot.png");
  EXPECT_GT(PixelAt(image, layout.XToPixel(0) + 1, layout.YToPixel(5) - 2)[1], 200);
}

TEST(PlotTest, LegendAppearsOnlyForLabelledSeries) {
  PlotSpec spec = Curve();
  spec.legend = LegendPosition::kNone;
  const std::vector<std::uint8_t> none = RenderPlotPng(spec);
  spec.legend = LegendPosition::kAuto;
  EXPECT_NE(RenderPlotPng(spec), none);
  spec.series[0].label.clear();
  EXPECT_EQ(RenderPlotPng(spec), none);
}

// a line that rises at the right edge of the plot, just beside the top-right corner's legend box
// (as Fig. 3.3's d2theta0/dt2 does at the drive's end), counts as under it: the legend goes top left
TEST(PlotTest, LegendKeepsClearOfALineGrazingItsCorner) {
  PlotSpec spec;
  spec.title = "spike";
  spec.x.label = "t (s)";
  spec.y.label = "a (mm/s²)";
  spec.x.min = 0, spec.x.max = 10;
  spec.y.min = 0, spec.y.max = 10;
  Series s;
  s.label = "spike at the end";
  s.x = {0, 9.0, 9.95, 10};
  s.y = {1, 1, 10, 0};
  spec.series = {s};
  spec.width_px = 600;
  spec.height_px = 400;
  const PlotLayout layout = ComputePlotLayout(spec);
  const Image with = DecodePng(RenderPlotPng(spec), "with.png");
  spec.legend = LegendPosition::kNone;
  const Image without = DecodePng(RenderPlotPng(spec), "without.png");
  auto differs = [&](double x0, double x1) {
    int n = 0;
    for (double y = layout.top_px + 12; y < layout.top_px + 30; y += 1) {
      for (double x = x0; x < x1; x += 1) n += PixelAt(with, x, y)[0] != PixelAt(without, x, y)[0] ? 1 : 0;
    }
    return n;
  };
  EXPECT_GT(differs(layout.left_px + 12, layout.left_px + 80), 20);   // the legend, top left
  EXPECT_EQ(differs(layout.right_px - 120, layout.right_px - 14), 0);  // not top right
}

TEST(PlotTest, PngBytesAreDeterministic) {
  PlotSpec spec = Curve();
  spec.cursor_x = 250;
  EXPECT_EQ(RenderPlotPng(spec), RenderPlotPng(spec));
}

TEST(PlotTest, SvgIsDeterministicAndNamesItsTitle) {
  PlotSpec spec = Curve();
  spec.title = "x against θ₀ <six-bar> & co";
  const std::string a = RenderPlotSvg(spec);
  const std::string b = RenderPlotSvg(spec);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.rfind("<?xml", 0), 0u);
  EXPECT_NE(a.find("width=\"960pt\" height=\"600pt\""), std::string::npos);
  EXPECT_NE(a.find("<title>x against θ₀ &lt;six-bar&gt; &amp; co</title>"), std::string::npos);
  EXPECT_NE(a.find("glyph"), std::string::npos);
  EXPECT_NE(a.find("</svg>"), std::string::npos);
}

TEST(PlotTest, CsvWithSharedXHasOneXColumn) {
  PlotSpec spec;
  spec.title = "t";
  spec.x.label = "t (s)";
  spec.y.label = "angle (°)";
  Series a;
  a.label = "θ₀ (°)";
  a.x = {0, 0.1, 0.2};
  a.y = {213.3, 0.1 + 0.2, -1};
  Series b = a;
  b.label = "rocker, rib (°)";
  b.y = {103.3, 104, 105};
  spec.series = {a, b};
  EXPECT_EQ(SeriesCsv(spec),
            "t (s),θ₀ (°),\"rocker, rib (°)\"\n"
            "0,213.3,103.3\n"
            "0.1,0.30000000000000004,104\n"
            "0.2,-1,105\n");
  // a lone unlabelled series takes the y axis's label
  spec.series = {a};
  spec.series[0].label.clear();
  EXPECT_EQ(SeriesCsv(spec).substr(0, 17), "t (s),angle (°)\n");
}

TEST(PlotTest, CsvWithDifferentXHasTwoColumnsASeries) {
  PlotSpec spec;
  spec.x.label = "x";
  spec.y.label = "y \"q\"";
  Series a;
  a.label = "a";
  a.x = {1, 2};
  a.y = {3, 4};
  Series b;
  b.x = {5};
  b.y = {6};
  spec.series = {a, b};
  EXPECT_EQ(SeriesCsv(spec),
            "a: x,\"a: y \"\"q\"\"\",series 1: x,\"series 1: y \"\"q\"\"\"\n"
            "1,3,5,6\n"
            "2,4,,\n");
}

void ExpectInputError(const PlotSpec& spec, const std::string& message) {
  for (const auto& call : std::vector<std::function<void()>>{
           [&] { RenderPlotPng(spec); }, [&] { RenderPlotSvg(spec); }, [&] { ComputePlotLayout(spec); }}) {
    try {
      call();
      ADD_FAILURE() << "no error; wanted " << message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "error: " + message);
    }
  }
}

TEST(PlotErrorsTest, DataErrorsNameThePlotAndTheSeries) {
  PlotSpec spec = Curve();
  spec.series.clear();
  ExpectInputError(spec, "plot 'x against θ₀': no series to draw");
  EXPECT_THROW(SeriesCsv(spec), InputError);

  spec = Curve();
  spec.series[0].x.clear();
  spec.series[0].y.clear();
  ExpectInputError(spec, "plot 'x against θ₀': series 'x': no points");

  spec = Curve();
  spec.series[0].y.pop_back();
  ExpectInputError(spec, "plot 'x against θ₀': series 'x': 41 x values but 40 y values");
  try {
    SeriesCsv(spec);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "error: plot 'x against θ₀': series 'x': 41 x values but 40 y values");
  }

  spec = Curve();
  spec.series.push_back(spec.series[0]);
  spec.series[1].label.clear();
  spec.series[1].y[3] = std::nan("");
  ExpectInputError(spec, "plot 'x against θ₀': series 1: y[3] is nan");
  spec.series[1].y[3] = 0;
  spec.series[1].x[0] = -INFINITY;
  ExpectInputError(spec, "plot 'x against θ₀': series 1: x[0] is -inf");

  spec = Curve();
  spec.title.clear();
  spec.series[0].line_width_px = 0;
  ExpectInputError(spec, "plot: series 'x': line width 0 px must be positive");
  spec.series[0].line_width_px = 1;
  spec.series[0].colour = Rgb{1.5, 0, 0};
  ExpectInputError(spec, "plot: series 'x': colour (1.5, 0, 0) is outside [0, 1]");
}

TEST(PlotErrorsTest, AxisSizeAndCursorErrors) {
  PlotSpec spec = Curve();
  spec.x.min = 5;
  spec.x.max = 5;
  ExpectInputError(spec, "plot 'x against θ₀': x axis: range 5..5 is empty (min must be less than max)");
  spec = Curve();
  spec.y.max = INFINITY;
  ExpectInputError(spec, "plot 'x against θ₀': y axis: max is inf");
  spec = Curve();
  spec.y.tick_count = 1;
  ExpectInputError(spec, "plot 'x against θ₀': y axis: tick count 1 must be at least 2");
  spec = Curve();
  spec.cursor_x = std::nan("");
  ExpectInputError(spec, "plot 'x against θ₀': cursor x is nan");
  spec = Curve();
  spec.width_px = 10;
  ExpectInputError(spec, "plot 'x against θ₀': size 10x600 px is outside 64..8192");
  spec = Curve();
  spec.scale = 0;
  ExpectInputError(spec, "plot 'x against θ₀': scale 0 is outside (0, 16]");
  spec = Curve();
  spec.width_px = 64;
  spec.height_px = 64;
  spec.scale = 2;
  try {
    RenderPlotPng(spec);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string want = "error: plot 'x against θ₀': 64x64 px is too small for its labels (plot area ";
    EXPECT_EQ(std::string(e.what()).rfind(want, 0), 0u) << e.what();
  }
}

TEST(PlotTest, FixedEndBeyondTheDataStillDraws) {
  // every y above a fixed max: the free min is put at the max and widened below it
  PlotSpec spec = Curve();
  spec.y.max = 50;
  const PlotLayout layout = ComputePlotLayout(spec);
  EXPECT_EQ(layout.y_ticks.hi, 50);
  EXPECT_LT(layout.y_ticks.lo, 50);
  EXPECT_EQ(DecodePng(RenderPlotPng(spec), "p").width, 960);
}

}  // namespace
}  // namespace unfurl
