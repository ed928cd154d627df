// Draws a PlotSpec with Cairo onto an image surface (PNG) or an SVG surface, with one layout and one
// drawing routine for both, and writes its data as CSV. With plot/cairo_text.cpp and plot/overlay.cpp,
// the only files that include Cairo.
#include "plot/plot.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "plot/cairo_text.h"

namespace unfurl {

namespace {

// sizes at scale 1, px (pt in SVG)
constexpr double kTitleFontPx = 17;
constexpr double kLabelFontPx = 14;
constexpr double kTickFontPx = 12;
constexpr double kLegendFontPx = 12.5;
constexpr double kPadPx = 14;         // picture edge to the outermost text
constexpr double kTitleGapPx = 12;    // title to plot area
constexpr double kTickLengthPx = 5;   // tick marks, outward from the plot area
constexpr double kTickGapPx = 4;      // tick mark to its label
constexpr double kLabelGapPx = 8;     // tick labels to the axis label
constexpr double kLegendInsetPx = 10; // legend box from the plot area's corner
constexpr double kLegendPadPx = 8;
constexpr double kLegendClearPx = 8;   // data this near the legend's box counts as hidden by it
constexpr double kLegendSamplePx = 28;  // the length of the line drawn next to each label
constexpr double kLegendSampleGapPx = 8;
constexpr double kMinPlotAreaPx = 32;
constexpr int kMinSizePx = 64, kMaxSizePx = 8192;
constexpr double kPi = 3.14159265358979323846;

// greys of the frame
constexpr double kAxisGrey = 0.2;
constexpr double kGridGrey = 0.89;
constexpr double kTextGrey = 0.1;
constexpr double kCursorGrey = 0.35;

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

std::string PlotName(const PlotSpec& spec) {
  return spec.title.empty() ? "plot" : "plot '" + spec.title + "'";
}

std::string SeriesName(const PlotSpec& spec, std::size_t k) {
  const std::string& label = spec.series[k].label;
  return label.empty() ? "series " + std::to_string(k) : "series '" + label + "'";
}

// "nan", "inf", "-inf" or the number
std::string ValueText(double v) {
  if (std::isfinite(v)) return FormatShortest(v);
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

[[noreturn]] void Fail(const PlotSpec& spec, const std::string& what) {
  throw InputError(PlotName(spec) + ": " + what);
}

void ValidateAxis(const PlotSpec& spec, const Axis& axis, const char* name) {
  const std::string prefix = std::string(name) + " axis: ";
  if (axis.min && !std::isfinite(*axis.min)) Fail(spec, prefix + "min is " + ValueText(*axis.min));
  if (axis.max && !std::isfinite(*axis.max)) Fail(spec, prefix + "max is " + ValueText(*axis.max));
  if (axis.min && axis.max && !(*axis.min < *axis.max)) {
    Fail(spec, prefix + "range " + ValueText(*axis.min) + ".." + ValueText(*axis.max) +
                   " is empty (min must be less than max)");
  }
  if (axis.tick_count < 2) {
    Fail(spec, prefix + "tick count " + std::to_string(axis.tick_count) + " must be at least 2");
  }
}

// everything but the size the labels need, which ComputeLayout checks
void ValidateData(const PlotSpec& spec) {
  if (spec.series.empty()) Fail(spec, "no series to draw");
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    const std::string name = SeriesName(spec, k) + ": ";
    if (s.x.empty() && s.y.empty()) Fail(spec, name + "no points");
    if (s.x.size() != s.y.size()) {
      Fail(spec, name + std::to_string(s.x.size()) + " x values but " + std::to_string(s.y.size()) +
                     " y values");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i])) Fail(spec, name + "x[" + std::to_string(i) + "] is " + ValueText(s.x[i]));
      if (!std::isfinite(s.y[i])) Fail(spec, name + "y[" + std::to_string(i) + "] is " + ValueText(s.y[i]));
    }
  }
}

void Validate(const PlotSpec& spec) {
  ValidateData(spec);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    const std::string name = SeriesName(spec, k) + ": ";
    if (!(s.line_width_px > 0) || !std::isfinite(s.line_width_px)) {
      Fail(spec, name + "line width " + ValueText(s.line_width_px) + " px must be positive");
    }
    if (s.colour) {
      const Rgb& c = *s.colour;
      for (double channel : {c.r, c.g, c.b}) {
        if (!(channel >= 0 && channel <= 1)) {
          Fail(spec, name + "colour (" + ValueText(c.r) + ", " + ValueText(c.g) + ", " + ValueText(c.b) +
                         ") is outside [0, 1]");
        }
      }
    }
  }
  ValidateAxis(spec, spec.x, "x");
  ValidateAxis(spec, spec.y, "y");
  if (spec.cursor_x && !std::isfinite(*spec.cursor_x)) Fail(spec, "cursor x is " + ValueText(*spec.cursor_x));
  if (spec.width_px < kMinSizePx || spec.width_px > kMaxSizePx || spec.height_px < kMinSizePx ||
      spec.height_px > kMaxSizePx) {
    Fail(spec, "size " + std::to_string(spec.width_px) + "x" + std::to_string(spec.height_px) +
                   " px is outside " + std::to_string(kMinSizePx) + ".." + std::to_string(kMaxSizePx));
  }
  if (!(spec.scale > 0 && spec.scale <= 16)) Fail(spec, "scale " + ValueText(spec.scale) + " is outside (0, 16]");
}

[[noreturn]] void CairoFail(const PlotSpec& spec, cairo_status_t status) {
  throw SystemError(PlotName(spec), std::string("cairo: ") + cairo_status_to_string(status));
}

void CheckCairo(const PlotSpec& spec, cairo_t* cr) {
  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS) CairoFail(spec, status);
}

void SetColour(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }
void SetGrey(cairo_t* cr, double v) { cairo_set_source_rgb(cr, v, v, v); }

Rgb SeriesColour(const Series& s, std::size_t k) {
  if (s.colour) return *s.colour;
  return PaletteColour(s.colour_index >= 0 ? s.colour_index : static_cast<int>(k));
}

// an axis's ticks from the data's extent along it and the axis's fixed ends
AxisTicks TicksFor(const Axis& axis, double data_lo, double data_hi, int count_hint) {
  double lo = axis.min ? *axis.min : data_lo;
  double hi = axis.max ? *axis.max : data_hi;
  // data wholly beyond a fixed end leaves the free end at it (NiceTicks then gives it room)
  if (!axis.min) lo = std::min(lo, hi);
  if (!axis.max) hi = std::max(hi, lo);
  return NiceTicks(lo, hi, count_hint, axis.min.has_value(), axis.max.has_value());
}

std::vector<std::string> TickLabels(const AxisTicks& ticks) {
  std::vector<std::string> labels;
  for (double v : ticks.values) labels.push_back(FormatTickLabel(v, ticks.decimals));
  return labels;
}

double WidestText(cairo_t* cr, const std::vector<std::string>& texts) {
  double widest = 0;
  for (const std::string& text : texts) widest = std::max(widest, TextWidth(cr, text));
  return widest;
}

PlotLayout ComputeLayout(cairo_t* cr, const PlotSpec& spec) {
  const double s = spec.scale;
  PlotLayout layout;
  layout.width_px = spec.width_px;
  layout.height_px = spec.height_px;

  // the data's extent
  double x_lo = spec.series[0].x[0], x_hi = x_lo, y_lo = spec.series[0].y[0], y_hi = y_lo;
  for (const Series& series : spec.series) {
    for (double v : series.x) x_lo = std::min(x_lo, v), x_hi = std::max(x_hi, v);
    for (double v : series.y) y_lo = std::min(y_lo, v), y_hi = std::max(y_hi, v);
  }

  // the text around the plot area: its extents set the margins
  SetFont(cr, kLabelFontPx * s, false);
  const FontLine label_line = LineOf(cr);
  SetFont(cr, kTitleFontPx * s, true);
  const FontLine title_line = LineOf(cr);
  SetFont(cr, kTickFontPx * s, false);
  const FontLine tick_line = LineOf(cr);
  const double pad = kPadPx * s;
  const double ticks_out = (kTickLengthPx + kTickGapPx) * s;

  // top and bottom do not depend on the ticks; the top y tick label is centred on the top edge
  double top = spec.title.empty() ? pad : pad + title_line.height() + kTitleGapPx * s;
  top = std::max(top, pad + tick_line.height() / 2);
  const double bottom_margin =
      pad + (spec.x.label.empty() ? 0 : label_line.height() + kLabelGapPx * s) + tick_line.height() + ticks_out;
  layout.top_px = std::ceil(top);
  layout.bottom_px = std::floor(spec.height_px - bottom_margin);
  const double area_h = layout.bottom_px - layout.top_px;

  // y ticks: fewer than the hint where their labels would come closer than 1.6 lines
  for (int hint = spec.y.tick_count;; --hint) {
    layout.y_ticks = TicksFor(spec.y, y_lo, y_hi, hint);
    const double spacing = area_h * layout.y_ticks.step / (layout.y_ticks.hi - layout.y_ticks.lo);
    if (spacing >= 1.6 * tick_line.height() || hint <= 2) break;
  }
  const double y_label_width = WidestText(cr, TickLabels(layout.y_ticks));
  const double left_of_ticks =
      pad + (spec.y.label.empty() ? 0 : label_line.height() + kLabelGapPx * s) + y_label_width + ticks_out;

  // x ticks likewise, where their labels would come closer than one em; the first and last labels,
  // centred on the ends, must fit in the picture
  const double em = kTickFontPx * s;
  for (int hint = spec.x.tick_count;; --hint) {
    layout.x_ticks = TicksFor(spec.x, x_lo, x_hi, hint);
    const std::vector<std::string> labels = TickLabels(layout.x_ticks);
    const double first_half = labels.empty() ? 0 : TextWidth(cr, labels.front()) / 2;
    const double last_half = labels.empty() ? 0 : TextWidth(cr, labels.back()) / 2;
    layout.left_px = std::ceil(std::max(left_of_ticks, pad + first_half));
    layout.right_px = std::floor(spec.width_px - std::max(pad + last_half, 1.5 * pad));
    const double spacing =
        (layout.right_px - layout.left_px) * layout.x_ticks.step / (layout.x_ticks.hi - layout.x_ticks.lo);
    if (spacing >= WidestText(cr, labels) + em || hint <= 2) break;
  }

  const double area_w = layout.right_px - layout.left_px;
  if (area_w < kMinPlotAreaPx || area_h < kMinPlotAreaPx) {
    Fail(spec, std::to_string(spec.width_px) + "x" + std::to_string(spec.height_px) +
                   " px is too small for its labels (plot area " + FormatShortest(std::max(area_w, 0.0)) + "x" +
                   FormatShortest(std::max(area_h, 0.0)) + " px, at least " +
                   FormatShortest(kMinPlotAreaPx) + " wanted)");
  }
  return layout;
}

// a context on a throwaway surface, to measure text when nothing is drawn
CairoPtr MeasuringContext(const PlotSpec& spec) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  CairoPtr cr(cairo_create(surface.get()));
  CheckCairo(spec, cr.get());
  return cr;
}

// the legend's box in pixels
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool Contains(double px, double py) const { return px >= x && px <= x + w && py >= y && py <= y + h; }
};

// how much of the data a box would hide: points sampled along every segment about every 4 px
std::size_t DataUnder(const PlotSpec& spec, const PlotLayout& layout, const Box& box) {
  std::size_t count = 0;
  for (const Series& series : spec.series) {
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      const double x1 = layout.XToPixel(series.x[i]), y1 = layout.YToPixel(series.y[i]);
      if (i == 0) {
        count += box.Contains(x1, y1);
        continue;
      }
      const double x0 = layout.XToPixel(series.x[i - 1]), y0 = layout.YToPixel(series.y[i - 1]);
      const double length = std::hypot(x1 - x0, y1 - y0);
      const int steps = std::clamp(static_cast<int>(length / 4), 1, 1000);
      for (int j = 1; j <= steps; ++j) {
        const double t = static_cast<double>(j) / steps;
        count += box.Contains(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
      }
    }
  }
  return count;
}

void StrokeSeriesLine(cairo_t* cr, const Series& series, const Rgb& colour, double s) {
  const double width = series.line_width_px * s;
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (series.dashed) {
    const double dashes[] = {std::max(3 * width, 6 * s), std::max(2 * width, 4 * s)};
    cairo_set_dash(cr, dashes, 2, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  }
  SetColour(cr, colour);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// the pixel centre of the column or row holding coordinate v, so 1 px lines are crisp
double Crisp(double v) { return std::floor(v) + 0.5; }

void DrawLegend(cairo_t* cr, const PlotSpec& spec, const PlotLayout& layout) {
  if (spec.legend == LegendPosition::kNone) return;
  std::vector<std::size_t> entries;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    if (!spec.series[k].label.empty()) entries.push_back(k);
  }
  if (entries.empty()) return;

  const double s = spec.scale;
  SetFont(cr, kLegendFontPx * s, false);
  const FontLine line = LineOf(cr);
  double text_w = 0;
  for (std::size_t k : entries) text_w = std::max(text_w, TextWidth(cr, spec.series[k].label));
  const double row_h = 1.3 * line.height();
  const double pad = kLegendPadPx * s, inset = kLegendInsetPx * s;
  Box box;
  box.w = std::round(2 * pad + (kLegendSamplePx + kLegendSampleGapPx) * s + text_w);
  box.h = std::round(2 * pad + entries.size() * row_h - (row_h - line.height()));

  // the corner that hides the least data; ties go to top right, top left, bottom right, bottom left
  const double xs[] = {layout.right_px - inset - box.w, layout.left_px + inset};
  const double ys[] = {layout.top_px + inset, layout.bottom_px - inset - box.h};
  std::size_t best = SIZE_MAX;
  for (int corner = 0; corner < 4; ++corner) {
    Box candidate = box;
    candidate.x = xs[corner % 2];
    candidate.y = ys[corner / 2];
    // a line that grazes the box's edge reads as under it too: count a few pixels round it
    Box reach = candidate;
    reach.x -= kLegendClearPx * s, reach.y -= kLegendClearPx * s;
    reach.w += 2 * kLegendClearPx * s, reach.h += 2 * kLegendClearPx * s;
    const std::size_t hidden = DataUnder(spec, layout, reach);
    if (hidden < best) {
      best = hidden;
      box.x = candidate.x;
      box.y = candidate.y;
    }
  }

  // a white, nearly opaque box with a thin border
  cairo_rectangle(cr, Crisp(box.x), Crisp(box.y), box.w, box.h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.92);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1 * s);
  SetGrey(cr, 0.72);
  cairo_stroke(cr);

  // one row an entry: a stretch of the series' line, then its label
  for (std::size_t row = 0; row < entries.size(); ++row) {
    const std::size_t k = entries[row];
    const Series& series = spec.series[k];
    const double top = box.y + pad + row * row_h;
    const double mid = top + line.height() / 2;
    const double x0 = box.x + pad;
    cairo_move_to(cr, x0, mid);
    cairo_line_to(cr, x0 + kLegendSamplePx * s, mid);
    StrokeSeriesLine(cr, series, SeriesColour(series, k), s);
    SetGrey(cr, kTextGrey);
    cairo_move_to(cr, x0 + (kLegendSamplePx + kLegendSampleGapPx) * s, top + line.ascent);
    cairo_show_text(cr, series.label.c_str());
  }
}

void Draw(cairo_t* cr, const PlotSpec& spec, const PlotLayout& layout) {
  const double s = spec.scale;
  const double l = layout.left_px, t = layout.top_px, r = layout.right_px, b = layout.bottom_px;

  // white paper
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // light grid at the ticks
  cairo_set_line_width(cr, 1 * s);
  SetGrey(cr, kGridGrey);
  for (double v : layout.x_ticks.values) {
    const double px = Crisp(layout.XToPixel(v));
    cairo_move_to(cr, px, t);
    cairo_line_to(cr, px, b);
  }
  for (double v : layout.y_ticks.values) {
    const double py = Crisp(layout.YToPixel(v));
    cairo_move_to(cr, l, py);
    cairo_line_to(cr, r, py);
  }
  cairo_stroke(cr);

  // the series, clipped to the plot area, in order (later ones on top)
  // (the clip reaches out by half the widest line, so a line along an edge shows whole)
  double widest_line = 0;
  for (const Series& series : spec.series) widest_line = std::max(widest_line, series.line_width_px * s);
  cairo_save(cr);
  cairo_rectangle(cr, l - widest_line / 2, t - widest_line / 2, r - l + widest_line, b - t + widest_line);
  cairo_clip(cr);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& series = spec.series[k];
    cairo_new_path(cr);
    cairo_move_to(cr, layout.XToPixel(series.x[0]), layout.YToPixel(series.y[0]));
    for (std::size_t i = 1; i < series.x.size(); ++i) {
      cairo_line_to(cr, layout.XToPixel(series.x[i]), layout.YToPixel(series.y[i]));
    }
    // a lone point is drawn as a dot (a zero-length line with round caps)
    if (series.x.size() == 1) cairo_close_path(cr);
    StrokeSeriesLine(cr, series, SeriesColour(series, k), s);
  }

  // a dot like the cursor's: white-rimmed, in the series' colour
  auto dot = [&](const Series& series, std::size_t k, double px, double py) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, px, py, (2.5 + series.line_width_px) * s, 0, 2 * kPi);
    SetColour(cr, SeriesColour(series, k));
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 1.25 * s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_stroke(cr);
  };
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& series = spec.series[k];
    if (series.dot_at_end) dot(series, k, layout.XToPixel(series.x.back()), layout.YToPixel(series.y.back()));
  }
  // the cursor: a vertical line, and a dot where each series crosses it
  if (spec.cursor_x) {
    const double c = *spec.cursor_x;
    const double px = layout.XToPixel(c);
    cairo_set_line_width(cr, 1.25 * s);
    SetGrey(cr, kCursorGrey);
    cairo_move_to(cr, px, t);
    cairo_line_to(cr, px, b);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const Series& series = spec.series[k];
      for (std::size_t i = 0; i < series.x.size(); ++i) {
        double y = 0;
        bool crosses = false;
        if (series.x[i] == c) {
          y = series.y[i], crosses = true;
        } else if (i + 1 < series.x.size() && (series.x[i] - c) * (series.x[i + 1] - c) < 0) {
          const double f = (c - series.x[i]) / (series.x[i + 1] - series.x[i]);
          y = series.y[i] + f * (series.y[i + 1] - series.y[i]), crosses = true;
        }
        if (crosses) dot(series, k, px, layout.YToPixel(y));
      }
    }
  }
  cairo_restore(cr);

  // the frame, just outside the plot area, and the tick marks outward from it
  const double frame_w = 1 * s;
  cairo_set_line_width(cr, frame_w);
  SetGrey(cr, kAxisGrey);
  cairo_rectangle(cr, l - frame_w / 2, t - frame_w / 2, r - l + frame_w, b - t + frame_w);
  cairo_stroke(cr);
  const double tick = kTickLengthPx * s;
  for (double v : layout.x_ticks.values) {
    const double px = Crisp(layout.XToPixel(v));
    cairo_move_to(cr, px, b + frame_w);
    cairo_line_to(cr, px, b + frame_w + tick);
  }
  for (double v : layout.y_ticks.values) {
    const double py = Crisp(layout.YToPixel(v));
    cairo_move_to(cr, l - frame_w, py);
    cairo_line_to(cr, l - frame_w - tick, py);
  }
  cairo_stroke(cr);

  // tick labels: x centred under their ticks, y right-aligned and centred on theirs
  SetFont(cr, kTickFontPx * s, false);
  SetGrey(cr, kTextGrey);
  const FontLine tick_line = LineOf(cr);
  const double ticks_out = (kTickLengthPx + kTickGapPx) * s;
  for (double v : layout.x_ticks.values) {
    const std::string text = FormatTickLabel(v, layout.x_ticks.decimals);
    cairo_move_to(cr, layout.XToPixel(v) - TextWidth(cr, text) / 2, b + ticks_out + tick_line.ascent);
    cairo_show_text(cr, text.c_str());
  }
  for (double v : layout.y_ticks.values) {
    const std::string text = FormatTickLabel(v, layout.y_ticks.decimals);
    cairo_move_to(cr, l - ticks_out - TextWidth(cr, text),
                  layout.YToPixel(v) + (tick_line.ascent - tick_line.descent) / 2);
    cairo_show_text(cr, text.c_str());
  }

  // axis labels: x centred under the plot area, y turned to read upward, centred beside it
  const double pad = kPadPx * s;
  SetFont(cr, kLabelFontPx * s, false);
  const FontLine label_line = LineOf(cr);
  if (!spec.x.label.empty()) {
    cairo_move_to(cr, (l + r) / 2 - TextWidth(cr, spec.x.label) / 2, spec.height_px - pad - label_line.descent);
    cairo_show_text(cr, spec.x.label.c_str());
  }
  if (!spec.y.label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, pad + label_line.ascent, (t + b) / 2 + TextWidth(cr, spec.y.label) / 2);
    cairo_rotate(cr, -kPi / 2);
    cairo_move_to(cr, 0, 0);
    cairo_show_text(cr, spec.y.label.c_str());
    cairo_restore(cr);
  }

  // the title, bold, centred over the plot area
  if (!spec.title.empty()) {
    SetFont(cr, kTitleFontPx * s, true);
    const FontLine title_line = LineOf(cr);
    cairo_move_to(cr, (l + r) / 2 - TextWidth(cr, spec.title) / 2, pad + title_line.ascent);
    cairo_show_text(cr, spec.title.c_str());
  }

  DrawLegend(cr, spec, layout);
  CheckCairo(spec, cr);
}


}  // namespace

Rgb PaletteColour(int index) {
  // Okabe & Ito (2008), 0..255
  static constexpr std::array<std::array<int, 3>, 8> kPalette = {{
      {0, 114, 178},    // blue
      {213, 94, 0},     // vermillion
      {0, 158, 115},    // bluish green
      {204, 121, 167},  // reddish purple
      {230, 159, 0},    // orange
      {86, 180, 233},   // sky blue
      {0, 0, 0},        // black
      {240, 228, 66},   // yellow
  }};
  const int n = static_cast<int>(kPalette.size());
  const std::array<int, 3>& c = kPalette[static_cast<std::size_t>(((index % n) + n) % n)];
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
}

PlotLayout ComputePlotLayout(const PlotSpec& spec) {
  Validate(spec);
  CairoPtr cr = MeasuringContext(spec);
  return ComputeLayout(cr.get(), spec);
}

std::vector<std::uint8_t> RenderPlotPng(const PlotSpec& spec) {
  Validate(spec);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, spec.width_px, spec.height_px));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    CairoFail(spec, cairo_surface_status(surface.get()));
  }
  CairoPtr cr(cairo_create(surface.get()));
  CheckCairo(spec, cr.get());
  Draw(cr.get(), spec, ComputeLayout(cr.get(), spec));
  cairo_surface_flush(surface.get());

  std::vector<std::uint8_t> bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), AppendBytes, &bytes);
  if (status != CAIRO_STATUS_SUCCESS) CairoFail(spec, status);
  return bytes;
}

std::string RenderPlotSvg(const PlotSpec& spec) {
  Validate(spec);
  std::string svg;
  {
    SurfacePtr surface(
        cairo_svg_surface_create_for_stream(AppendChars, &svg, spec.width_px, spec.height_px));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      CairoFail(spec, cairo_surface_status(surface.get()));
    }
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
    CairoPtr cr(cairo_create(surface.get()));
    CheckCairo(spec, cr.get());
    Draw(cr.get(), spec, ComputeLayout(cr.get(), spec));
    cr.reset();
    // finishing writes the document out
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      CairoFail(spec, cairo_surface_status(surface.get()));
    }
  }
  svg = RenumberSvgSurfaceIds(svg);

  // the title as text too, for search and screen readers: Cairo draws text as glyph outlines
  const std::size_t svg_tag = svg.find("<svg");
  const std::size_t tag_end = svg_tag == std::string::npos ? svg_tag : svg.find('>', svg_tag);
  if (tag_end != std::string::npos && !spec.title.empty()) {
    svg.insert(tag_end + 1, "\n<title>" + XmlEscape(spec.title) + "</title>");
  }
  return svg;
}

std::string SeriesCsv(const PlotSpec& spec) {
  ValidateData(spec);
  auto field = [](const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  auto label_of = [&](std::size_t k) {
    if (!spec.series[k].column.empty()) return spec.series[k].column;
    if (!spec.series[k].label.empty()) return spec.series[k].label;
    if (spec.series.size() == 1 && !spec.y.label.empty()) return spec.y.label;
    return "series " + std::to_string(k);
  };
  const std::string x_name = !spec.x.column.empty() ? spec.x.column : spec.x.label.empty() ? "x" : spec.x.label;
  const std::string y_name = spec.y.label.empty() ? "y" : spec.y.label;

  bool shared_x = true;
  for (const Series& series : spec.series) shared_x = shared_x && series.x == spec.series[0].x;

  std::string csv;
  if (shared_x) {
    // one x column, then a column a series
    csv += field(x_name);
    for (std::size_t k = 0; k < spec.series.size(); ++k) csv += "," + field(label_of(k));
    csv += "\n";
    for (std::size_t i = 0; i < spec.series[0].x.size(); ++i) {
      csv += FormatShortest(spec.series[0].x[i]);
      for (const Series& series : spec.series) csv += "," + FormatShortest(series.y[i]);
      csv += "\n";
    }
    return csv;
  }

  // x and y columns for each series, rows as long as the longest
  std::size_t rows = 0;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const bool named = !spec.x.column.empty() && !spec.series[k].column.empty();
    csv += (k ? "," : "") + field(named ? x_name + "_" + label_of(k) : label_of(k) + ": " + x_name) + "," +
           field(named ? label_of(k) : label_of(k) + ": " + y_name);
    rows = std::max(rows, spec.series[k].x.size());
  }
  csv += "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const Series& series = spec.series[k];
      if (k) csv += ",";
      if (i < series.x.size()) csv += FormatShortest(series.x[i]) + "," + FormatShortest(series.y[i]);
      else csv += ",";
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace unfurl
