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

// Draws a scale bar at the bottom-right of `image`: a dark horizontal bar ScaleBarLengthMm long at
// `mm_per_pixel` (a whole number of pixels, rounded), end ticks, and its length above it ("500 mm"),
// on a translucent white panel. The caller chooses the depth at which `mm_per_pixel` holds; in a
// perspective picture the bar is true only there. Deterministic. Throws InputError for an
// `mm_per_pixel` that is not finite and positive, SystemError when Cairo fails.
void DrawScaleBar(double mm_per_pixel, Image* image);

}  // namespace unfurl
