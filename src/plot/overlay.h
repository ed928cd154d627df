// Overlays drawn with Cairo onto a rendered frame: the colour bar of the reflector coloured by its
// deviation, a caption and a scale bar. Numbers and text in, pixels changed in place; no camera,
// no mechanism, no GL.
#pragma once

#include <string>
#include <vector>

#include "core/image.h"
#include "plot/plot.h"

namespace unfurl {

struct ColorBar {
  std::string title;     // e.g. "axial deviation (mm)"
  double lo = 0, hi = 1;  // the values at the bar's bottom and top
  std::vector<Rgb> stops;  // sRGB colours evenly spaced from lo (first) to hi (last), >= 2
};

// Draws `bar` at the right edge of `image`: a vertical gradient with a frame, ticks at nice
// values and the title above, on a translucent white panel, sized from the image's height.
// Deterministic. Throws InputError for fewer than 2 stops or a range that is not finite and
// increasing, SystemError when Cairo fails.
void DrawColorBar(const ColorBar& bar, Image* image);

// How much of a picture `image_height` px tall the bar takes from its right edge, px: so that a
// camera can frame the picture's subject in the rest. Same validation as DrawColorBar.
double ColorBarReservePx(const ColorBar& bar, int image_height);

// Draws `text` (UTF-8, lines split at '\n') at the bottom-left of `image` on a translucent white
// panel, in dark DejaVu Sans sized from the image's height as the colour bar's text is. A line that
// would take the panel past 60 % of the width is cut and ends in an ellipsis, leaving room for the
// scale bar. An empty text draws nothing. Deterministic. Throws SystemError when Cairo fails.
void DrawCaption(const std::string& text, Image* image);

// The 1, 2 or 5 times 10^k nearest to `length` (> 0, finite) on a log scale: 140 gives 100,
// 150 gives 200, 400 gives 500.
double NiceLength(double length);

// The length the scale bar of a picture `image_width` px wide stands for, mm: the nice length
// nearest a fifth of the picture's width. `mm_per_pixel` > 0 and finite.
double ScaleBarLengthMm(double mm_per_pixel, int image_width);

// A rectangle in a picture, px from its top-left corner.
struct OverlayBox {
  double x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return w <= 0 || h <= 0; }
};

// Where DrawCaption and DrawScaleBar put their panels in a picture `width` x `height` px (the
// same text and mm_per_pixel): for other overlays to keep clear of them.
OverlayBox CaptionBox(const std::string& text, int width, int height);
OverlayBox ScaleBarBox(double mm_per_pixel, int width, int height);

// Draws a scale bar at the bottom-right of `image`: a dark horizontal bar ScaleBarLengthMm long at
// `mm_per_pixel` (a whole number of pixels, rounded), end ticks, and its length above it ("500 mm"),
// on a translucent white panel. The caller chooses the depth at which `mm_per_pixel` holds; in a
// perspective picture the bar is true only there. Deterministic. Throws InputError for an
// `mm_per_pixel` that is not finite and positive, SystemError when Cairo fails.
void DrawScaleBar(double mm_per_pixel, Image* image);

// Pictures less tall than this (thumbnails) get no labels, legend, caption or scale bar: at the
// overlays' smallest text (9 px) they would cover the antenna they name.
inline constexpr int kMinLabelledHeightPx = 200;

// One part label: its text and where its anchor lands in the picture, px.
struct Label {
  std::string text;
  double anchor_x = 0, anchor_y = 0;
};

// Where labels may go: per pixel row, the span [lo, hi] px the drawing covers (lo > hi: none), and
// how much of each side's height, px, other overlays take at the top and bottom (a legend, a
// caption, a scale bar), and the x past which nothing may go on the right (a colour bar).
struct LabelArea {
  std::vector<std::pair<double, double>> rows;
  double top_left = 0, bottom_left = 0, top_right = 0, bottom_right = 0;
  double right_limit = 1e300;
};

// A label laid out: its box (the text inside, padded), and its leader from the anchor to the
// middle of the box's side that faces the drawing.
struct PlacedLabel {
  Label label;
  OverlayBox box;
  bool left = true;  // in the column at the picture's left
  double leader_x = 0, leader_y = 0;  // where the leader meets the box
};

// Lays out `labels` in a picture `width` x `height` px: each goes to the side of the drawing its
// anchor is nearer (the left or right of the drawn rows' middle; the other side where another
// overlay takes its anchor's height on its own side and not on the other), its box in a column outside the
// drawing's extent over the column's rows (or at the picture's margin where the drawing leaves
// no room), the boxes of a column right- (left-) aligned on one edge and stacked in the anchors'
// order from top to bottom without overlapping, each as near its anchor's height as that allows.
// Leaders run from anchors inside the columns' edges to those edges, so none crosses another
// label's box. Text sized as the other overlays'. Deterministic.
std::vector<PlacedLabel> LayOutLabels(const std::vector<Label>& labels, const LabelArea& area, int width, int height);

// Draws laid-out labels: a dot at each anchor, a thin dark leader on a white halo, and the text on
// a translucent white box with a thin frame. Throws SystemError when Cairo fails.
void DrawLabels(const std::vector<PlacedLabel>& labels, Image* image);

// One legend entry: a colour swatch (sRGB 0..1) and its name.
struct LegendEntry {
  std::string text;
  Rgb color;
};

// Where DrawLegend puts its panel at the top-left of a picture `width` x `height` px; empty for
// no entries.
OverlayBox LegendBox(const std::string& title, const std::vector<LegendEntry>& entries, int width, int height);

// Draws a legend at the top-left of `image`: `title` (none when empty) above one row per entry, a
// square swatch of its colour with a thin dark frame and its name, on a translucent white panel;
// text cut with an ellipsis past 40 % of the width. No entries draw nothing. Deterministic.
// Throws SystemError when Cairo fails.
void DrawLegend(const std::string& title, const std::vector<LegendEntry>& entries, Image* image);

}  // namespace unfurl
