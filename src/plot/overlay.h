// Overlays drawn with Cairo onto a rendered frame: the colour bar of the reflector coloured by its
// deviation. Numbers and colours in, pixels changed in place; no mechanism, no GL.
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

}  // namespace unfurl
