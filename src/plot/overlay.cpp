// The colour bar overlay (overlay.h): the frame is copied into a Cairo image surface, drawn on,
// and copied back.
#include "plot/overlay.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "plot/cairo_text.h"
#include "plot/nice_ticks.h"

namespace unfurl {

namespace {

// RGBA (non-premultiplied) to and from Cairo's native-endian premultiplied ARGB32; the rendered
// frames are opaque, so premultiplying changes nothing
void ToCairo(const Image& image, unsigned char* data, int stride) {
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      const std::uint32_t a = p[3];
      auto pre = [&](std::uint8_t c) { return static_cast<std::uint32_t>((c * a + 127) / 255); };
      row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
  }
}

void FromCairo(const unsigned char* data, int stride, Image* image) {
  for (int y = 0; y < image->height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image->width; ++x) {
      const std::uint32_t v = row[x];
      const std::uint32_t a = v >> 24;
      auto un = [&](std::uint32_t c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
      };
      std::uint8_t* p = image->Pixel(x, y);
      p[0] = un((v >> 16) & 0xff);
      p[1] = un((v >> 8) & 0xff);
      p[2] = un(v & 0xff);
      p[3] = static_cast<std::uint8_t>(a);
    }
  }
}

void Validate(const ColorBar& bar) {
  if (bar.stops.size() < 2) throw InputError("colour bar '" + bar.title + "': needs at least 2 colours");
  if (!(std::isfinite(bar.lo) && std::isfinite(bar.hi) && bar.hi > bar.lo)) {
    throw InputError("colour bar '" + bar.title + "': its range must be finite and increasing");
  }
}

// The bar's layout in a picture `height` px tall, from the font's metrics on `cr`.
struct BarLayout {
  double font = 0, bar_h = 0, bar_w = 0, pad = 0, tick = 0;
  double panel_w = 0, panel_h = 0, right_margin = 0;
  AxisTicks ticks;
  std::vector<std::string> labels;
};

BarLayout LayOut(cairo_t* cr, const ColorBar& bar, double height) {
  // sizes from the picture's height: a bar 40 % of it tall, text 2.4 % (13 px at 540), 9 px or more
  BarLayout l;
  l.font = std::max(9.0, 0.024 * height);
  l.bar_h = 0.40 * height;
  l.bar_w = std::max(8.0, 0.022 * height);
  SetFont(cr, l.font, false);
  const FontLine line = LineOf(cr);
  l.ticks = NiceTicks(bar.lo, bar.hi, 5, true, true);
  double label_w = 0;
  for (const double v : l.ticks.values) {
    l.labels.push_back(FormatTickLabel(v, l.ticks.decimals));
    label_w = std::max(label_w, TextWidth(cr, l.labels.back()));
  }
  l.pad = 0.6 * l.font;
  l.tick = 0.4 * l.font;
  l.panel_w = std::max(l.bar_w + l.tick + l.pad + label_w, TextWidth(cr, bar.title)) + 2 * l.pad;
  l.panel_h = line.height() + l.pad + l.bar_h + line.height() + 2 * l.pad;
  l.right_margin = 1.2 * l.font;
  return l;
}

}  // namespace

double ColorBarReservePx(const ColorBar& bar, int image_height) {
  Validate(bar);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  const BarLayout l = LayOut(cr, bar, image_height);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return l.panel_w + 2 * l.right_margin;
}

void DrawColorBar(const ColorBar& bar, Image* image) {
  Validate(bar);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image->width, image->height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    throw SystemError("colour bar", std::string("cairo: ") + cairo_status_to_string(status));
  }
  cairo_surface_flush(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  ToCairo(*image, cairo_image_surface_get_data(surface), stride);
  cairo_surface_mark_dirty(surface);
  cairo_t* cr = cairo_create(surface);

  const double h = image->height;
  const BarLayout l = LayOut(cr, bar, h);
  const FontLine line = LineOf(cr);
  const double font = l.font, pad = l.pad, tick = l.tick, bar_w = l.bar_w, bar_h = l.bar_h;
  const double panel_w = l.panel_w, panel_h = l.panel_h;
  const AxisTicks& ticks = l.ticks;
  const std::vector<std::string>& labels = l.labels;
  const double panel_x = std::round(image->width - panel_w - l.right_margin);
  const double panel_y = std::round(0.5 * (h - panel_h));

  // the panel, so the bar reads on any background
  cairo_set_source_rgba(cr, 1, 1, 1, 0.82);
  cairo_rectangle(cr, panel_x, panel_y, panel_w, panel_h);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_move_to(cr, panel_x + pad, panel_y + pad + line.ascent);
  cairo_show_text(cr, bar.title.c_str());

  // the gradient, bottom lo to top hi, and its frame
  const double bx = panel_x + pad, by = panel_y + pad + line.height() + pad + 0.5 * line.height();
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, by + bar_h, 0, by);
  for (std::size_t i = 0; i < bar.stops.size(); ++i) {
    const Rgb& c = bar.stops[i];
    cairo_pattern_add_color_stop_rgb(gradient, static_cast<double>(i) / (bar.stops.size() - 1), c.r, c.g, c.b);
  }
  cairo_rectangle(cr, bx, by, bar_w, bar_h);
  cairo_set_source(cr, gradient);
  cairo_fill(cr);
  cairo_pattern_destroy(gradient);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, bx + 0.5, by + 0.5, bar_w - 1, bar_h - 1);
  cairo_stroke(cr);

  // ticks and their labels
  for (std::size_t i = 0; i < ticks.values.size(); ++i) {
    const double y = std::round(by + bar_h - (ticks.values[i] - bar.lo) / (bar.hi - bar.lo) * bar_h) + 0.5;
    cairo_move_to(cr, bx + bar_w, y);
    cairo_line_to(cr, bx + bar_w + tick, y);
    cairo_stroke(cr);
    cairo_move_to(cr, bx + bar_w + tick + 0.3 * font, y + 0.5 * (line.ascent - line.descent));
    cairo_show_text(cr, labels[i].c_str());
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  if (status == CAIRO_STATUS_SUCCESS) FromCairo(cairo_image_surface_get_data(surface), stride, image);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw SystemError("colour bar", std::string("cairo: ") + cairo_status_to_string(status));
  }
}

}  // namespace unfurl
