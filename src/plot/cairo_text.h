// Text with Cairo as plots and overlays draw it: DejaVu Sans, grey anti-aliasing, no hinting, so
// that glyph metrics are the same on every surface and machine. Internal to the plot stage.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

inline constexpr char kFontFamily[] = "DejaVu Sans";

// The family fontconfig matches for kFontFamily: kFontFamily itself when it is installed, the
// substitute when not, "" when the machine has no font at all. SetFont warns once a process
// when it is not kFontFamily.
std::string FontFallback();

// selects the font at `size` (user units) on `cr`
void SetFont(cairo_t* cr, double size, bool bold);

// the current font's line: ascent above the baseline, descent below
struct FontLine {
  double ascent = 0, descent = 0;
  double height() const { return ascent + descent; }
};
FontLine LineOf(cairo_t* cr);

// the advance of `text` (UTF-8) in the current font
double TextWidth(cairo_t* cr, const std::string& text);

// Cairo names each drawn surface of an SVG "surface<N>" from a counter global to the process, so a
// second render would differ from the first: numbers them in order of appearance instead
std::string RenumberSvgSurfaceIds(const std::string& svg);

// cairo write callbacks (cairo_surface_write_to_png_stream, cairo_svg_surface_create_for_stream)
// appending to a std::vector<std::uint8_t> or a std::string passed as the closure
cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length);
cairo_status_t AppendChars(void* closure, const unsigned char* data, unsigned int length);

// text made safe inside XML (an SVG's <title> or <desc>)
std::string XmlEscape(const std::string& text);

}  // namespace unfurl
