// Line plots as plain data in, file bytes out (PNG, SVG, CSV): the kinematics figures of the
// thesis, such as Fig. 3.3's x against theta0. Writes no files; the app writes them through src/output.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plot/nice_ticks.h"

namespace unfurl {

// An sRGB colour, each channel in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
};

// The palette series take in turn: Okabe and Ito's colours, told apart with any colour vision,
// ordered for lines on white (their yellow last). `index` wraps around.
Rgb PaletteColour(int index);

// One line through the points (x[i], y[i]), drawn in order.
struct Series {
  std::string label;  // in the legend, UTF-8 ("x", "θ₀"); may be empty
  // the CSV column's name, ASCII with its unit as `solve` names columns ("theta0_deg", "rope3_N");
  // empty: the label
  std::string column;
  std::vector<double> x, y;
  int colour_index = -1;      // palette entry; -1: the series' position in PlotSpec::series
  std::optional<Rgb> colour;  // overrides colour_index
  double line_width_px = 2.0;
  bool dashed = false;
  // a dot on the last point, as the cursor's: "now" on a line drawn as far as an animation has gone
  bool dot_at_end = false;
};

struct Axis {
  // with its unit, UTF-8: "x (mm)", "θ₀ (°)", "ẋ (mm/s)". Text is drawn glyph by glyph in DejaVu
  // Sans with no shaping, so use precomposed characters (ẋ U+1E8B, ẍ U+1E8D, subscripts U+2080..):
  // a combining mark (θ̇, θ + U+0307) is not placed over its letter
  std::string label;
  // the CSV column of an x axis, as Series::column ("t_s", "x_mm"); empty: the label
  std::string column;
  // the range shown; an end left empty is the data's, widened to a whole tick step
  std::optional<double> min, max;
  int tick_count = 8;  // about how many ticks (>= 2); the steps are 1, 2 or 5 times 10^k
};

enum class LegendPosition {
  kAuto,  // inside the plot, in the corner the lines cross least; none if no series has a label
  kNone,
};

struct PlotSpec {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  LegendPosition legend = LegendPosition::kAuto;
  // a vertical line at this x with a dot where each series crosses it (an animation's "now")
  std::optional<double> cursor_x;
  int width_px = 960, height_px = 600;  // the PNG's size; the SVG has the same size in pt
  double scale = 1.0;  // multiplies font sizes, line widths and margins: 2 for a print-size figure
};

// Where the plot area lies in the picture and how data maps onto it.
// Pixel coordinates: origin at the top-left corner of the picture, y down, pixel (i, j) covering
// [i, i + 1) x [j, j + 1); the plot area's edges are whole pixels.
struct PlotLayout {
  int width_px = 0, height_px = 0;
  double left_px = 0, top_px = 0, right_px = 0, bottom_px = 0;  // the plot area
  AxisTicks x_ticks, y_ticks;                                   // the axes' ranges and ticks

  double XToPixel(double x) const {
    return left_px + (x - x_ticks.lo) / (x_ticks.hi - x_ticks.lo) * (right_px - left_px);
  }
  double YToPixel(double y) const {
    return bottom_px - (y - y_ticks.lo) / (y_ticks.hi - y_ticks.lo) * (bottom_px - top_px);
  }
};

// The layout RenderPlotPng and RenderPlotSvg draw: ranges and ticks from the data and the axes,
// margins from the extents of the title, labels and tick labels. Throws as RenderPlotPng.
PlotLayout ComputePlotLayout(const PlotSpec& spec);

// The plot as PNG bytes, 8-bit RGBA, width_px x height_px, white background; no time stamp, so the
// same spec gives the same bytes.
// Throws InputError "plot '<title>': series '<label>': <what>" for a series with no points, x and y
// of different lengths or a value that is not finite, and "plot '<title>': <what>" for no series, a
// size outside 64..8192 px, a scale outside (0, 16], a fixed range with min >= max, a fixed range or
// cursor that is not finite, or a size too small for the labels. Throws SystemError
// "plot '<title>': error: cairo: <cairo's text>" if Cairo fails (memory).
std::vector<std::uint8_t> RenderPlotPng(const PlotSpec& spec);

// The plot as an SVG 1.1 document, width_px x height_px pt, text drawn as glyph outlines and the
// title also in the document's <title>. Deterministic. Throws as RenderPlotPng.
std::string RenderPlotSvg(const PlotSpec& spec);

// The data behind the plot as CSV, UTF-8, "\n" line ends, numbers as FormatShortest writes them.
// Each header names a column by its `column` where it has one (x: Axis::column), else by its label.
// When every series has the same x: the header is the x axis's name then each series' (the y axis's
// label for an unnamed lone series, "series <k>" otherwise), one row a point. Otherwise two columns a
// series: with columns "<x column>_<series column>" and "<series column>", else "<label>: <x axis
// label>" and "<label>: <y axis label>"; shorter series leave empty cells. Fields with a comma, quote
// or line break are quoted. Throws InputError as RenderPlotPng.
std::string SeriesCsv(const PlotSpec& spec);

}  // namespace unfurl
