// The overlays (overlay.h): the frame is copied into a Cairo image surface, drawn on, and copied
// back.
#include "plot/overlay.h"

#include <cairo.h>

#include <algorithm>
#include <utility>
#include <cmath>

#include "core/error.h"
#include "plot/cairo_check.h"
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
      // opaque (every rendered frame): premultiplying is the identity, spare the divisions
      if (a == 255) {
        row[x] = 0xff000000u | (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
        continue;
      }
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
      std::uint8_t* p = image->Pixel(x, y);
      // opaque: un-premultiplying is the identity (the same bytes as below, without the divisions)
      if (a == 255) {
        p[0] = static_cast<std::uint8_t>(v >> 16);
        p[1] = static_cast<std::uint8_t>(v >> 8);
        p[2] = static_cast<std::uint8_t>(v);
        p[3] = 255;
        continue;
      }
      auto un = [&](std::uint32_t c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
      };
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

// the overlays' text size, padding and margin from the edge of the picture
struct TextLayout {
  double font = 0, pad = 0, margin = 0;
};

// selects the overlays' font on `cr` for a picture `height` px tall: 2.4 % of it (13 px at 540),
// 9 px or more
TextLayout TextLayoutFor(cairo_t* cr, double height) {
  TextLayout t;
  t.font = std::max(9.0, 0.024 * height);
  t.pad = 0.6 * t.font;
  t.margin = 1.2 * t.font;
  SetFont(cr, t.font, false);
  return t;
}

// The bar's layout in a picture `height` px tall, from the font's metrics on `cr`.
struct BarLayout {
  double font = 0, bar_h = 0, bar_w = 0, pad = 0, tick = 0;
  double panel_w = 0, panel_h = 0, right_margin = 0;
  AxisTicks ticks;
  std::vector<std::string> labels;
};

BarLayout LayOut(cairo_t* cr, const ColorBar& bar, double height) {
  // sizes from the picture's height: a bar 40 % of it tall, text as TextLayoutFor sizes it
  BarLayout l;
  const TextLayout t = TextLayoutFor(cr, height);
  l.font = t.font;
  l.bar_h = 0.40 * height;
  l.bar_w = std::max(8.0, 0.022 * height);
  const FontLine line = LineOf(cr);
  l.ticks = NiceTicks(bar.lo, bar.hi, 5, true, true);
  double label_w = 0;
  for (const double v : l.ticks.values) {
    l.labels.push_back(FormatTickLabel(v, l.ticks.decimals));
    label_w = std::max(label_w, TextWidth(cr, l.labels.back()));
  }
  l.pad = t.pad;
  l.tick = 0.4 * l.font;
  l.panel_w = std::max(l.bar_w + l.tick + l.pad + label_w, TextWidth(cr, bar.title)) + 2 * l.pad;
  l.panel_h = line.height() + l.pad + l.bar_h + line.height() + 2 * l.pad;
  l.right_margin = t.margin;
  return l;
}

// a translucent white panel, so that what is drawn on it reads on any background; leaves the
// source at the overlays' dark grey
void Panel(cairo_t* cr, double x, double y, double w, double h) {
  cairo_set_source_rgba(cr, 1, 1, 1, 0.82);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
}

// `text` cut at a character boundary and ended with an ellipsis so that it is at most `max_w`
// wide in the current font; `text` itself when it fits
std::string Elide(cairo_t* cr, const std::string& text, double max_w) {
  if (TextWidth(cr, text) <= max_w) return text;
  constexpr char kEllipsis[] = "\xe2\x80\xa6";  // U+2026
  std::string cut = text;
  while (!cut.empty()) {
    // drop the last UTF-8 character: its continuation bytes, then its lead byte
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xc0) == 0x80) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
    while (!cut.empty() && cut.back() == ' ') cut.pop_back();
    if (TextWidth(cr, cut + kEllipsis) <= max_w) break;
  }
  return cut + kEllipsis;
}

// copies `image` into a Cairo surface, calls `draw` on it and copies the result back; `what`
// names the overlay in a SystemError when Cairo fails
template <typename Draw>
void DrawOnto(Image* image, const char* what, const Draw& draw) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image->width, image->height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    throw SystemError(what, std::string("cairo: ") + cairo_status_to_string(status));
  }
  cairo_surface_flush(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  ToCairo(*image, cairo_image_surface_get_data(surface), stride);
  cairo_surface_mark_dirty(surface);
  cairo_t* cr = cairo_create(surface);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    CheckCairoContext(cr, what);
  }
  draw(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  if (status == CAIRO_STATUS_SUCCESS) FromCairo(cairo_image_surface_get_data(surface), stride, image);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw SystemError(what, std::string("cairo: ") + cairo_status_to_string(status));
}

// the colour bar on `cr`, over a picture `width` x `height` px
void DrawColorBarOn(cairo_t* cr, const ColorBar& bar, int width, int height) {
  const double h = height;
  const BarLayout l = LayOut(cr, bar, h);
  const FontLine line = LineOf(cr);
  const double font = l.font, pad = l.pad, tick = l.tick, bar_w = l.bar_w, bar_h = l.bar_h;
  const double panel_w = l.panel_w, panel_h = l.panel_h;
  const AxisTicks& ticks = l.ticks;
  const std::vector<std::string>& labels = l.labels;
  const double panel_x = std::round(width - panel_w - l.right_margin);
  const double panel_y = std::round(0.5 * (h - panel_h));

  Panel(cr, panel_x, panel_y, panel_w, panel_h);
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
}

// calls `measure` on a 1 x 1 surface's context, for layouts drawn later
template <typename Measure>
auto Measure1x1(const Measure& measure) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    CheckCairoContext(cr, "overlay");
  }
  auto result = measure(cr);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return result;
}

// the legend's layout: its panel, the swatch's side and each entry's text as drawn
struct LegendLayout {
  OverlayBox panel;
  double swatch = 0, row = 0, gap = 0;
  std::string title;
  std::vector<std::string> lines;
};

LegendLayout LayOutLegend(cairo_t* cr, const std::string& title, const std::vector<LegendEntry>& entries, int width,
                          int height) {
  LegendLayout l;
  if (entries.empty() || height < kMinLabelledHeightPx) return l;
  const TextLayout t = TextLayoutFor(cr, height);
  const FontLine line = LineOf(cr);
  l.row = std::ceil(1.25 * line.height());
  l.swatch = std::round(0.9 * line.height());
  l.gap = std::round(0.5 * t.font);
  const double max_text = 0.4 * width - l.swatch - l.gap - 2 * t.pad;
  double text_w = 0;
  for (const LegendEntry& e : entries) {
    l.lines.push_back(Elide(cr, e.text, max_text));
    text_w = std::max(text_w, l.swatch + l.gap + TextWidth(cr, l.lines.back()));
  }
  double title_h = 0;
  if (!title.empty()) {
    SetFont(cr, t.font, true);
    l.title = Elide(cr, title, 0.4 * width - 2 * t.pad);
    text_w = std::max(text_w, TextWidth(cr, l.title));
    SetFont(cr, t.font, false);
    title_h = l.row;
  }
  l.panel.x = std::round(t.margin);
  l.panel.y = std::round(t.margin);
  l.panel.w = std::ceil(text_w + 2 * t.pad);
  l.panel.h = std::ceil(title_h + entries.size() * l.row + 2 * t.pad - (l.row - line.height()));
  return l;
}

}  // namespace

OverlayBox CaptionBox(const std::string& text, int width, int height) {
  if (text.empty()) return {};
  return Measure1x1([&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, height);
    const FontLine line = LineOf(cr);
    const std::size_t lines = 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    OverlayBox box;
    box.h = std::ceil(lines * line.height() + 2 * t.pad);
    box.x = std::round(t.margin);
    box.y = std::round(height - t.margin - box.h);
    box.w = 0.6 * width - t.margin;  // at most
    return box;
  });
}

OverlayBox ScaleBarBox(double mm_per_pixel, int width, int height) {
  const double length_mm = ScaleBarLengthMm(mm_per_pixel, width);
  return Measure1x1([&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, height);
    const FontLine line = LineOf(cr);
    const std::string label = FormatShortest(length_mm) + " mm";
    const double bar_px = std::max(1.0, std::round(length_mm / mm_per_pixel));
    const double bar_t = std::max(2.0, std::round(0.3 * t.font));
    const double tick_ext = std::round(0.35 * t.font);
    const double gap = std::round(0.3 * t.font);
    OverlayBox box;
    box.w = std::ceil(std::max(bar_px, TextWidth(cr, label)) + 2 * t.pad);
    box.h = std::ceil(line.height() + gap + 2 * tick_ext + bar_t + 2 * t.pad);
    box.x = std::round(width - t.margin - box.w);
    box.y = std::round(height - t.margin - box.h);
    return box;
  });
}

std::vector<PlacedLabel> LayOutLabels(const std::vector<Label>& labels, const LabelArea& area, int width, int height) {
  if (height < kMinLabelledHeightPx) return {};
  return Measure1x1([&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, height);
    const FontLine line = LineOf(cr);
    const double pad = std::round(0.35 * t.font), gap = std::round(0.3 * t.font);
    const double clear = std::round(1.0 * t.font);  // between the drawing and a column
    const double margin = std::round(0.5 * t.margin);
    // the drawing's middle decides each label's side
    double x_lo = 1e300, x_hi = -1e300;
    for (const auto& [lo, hi] : area.rows) {
      if (lo <= hi) x_lo = std::min(x_lo, lo), x_hi = std::max(x_hi, hi);
    }
    const double middle = x_lo <= x_hi ? 0.5 * (x_lo + x_hi) : 0.5 * width;
    std::vector<PlacedLabel> placed;
    for (const Label& label : labels) {
      PlacedLabel p;
      p.label = label;
      p.label.text = Elide(cr, label.text, 0.3 * width);
      p.left = label.anchor_x < middle;
      // an anchor in the height another overlay takes on its side goes to the other side when
      // that one is free there, rather than far down its own
      const bool top_blocked_left = label.anchor_y < area.top_left, top_blocked_right = label.anchor_y < area.top_right;
      const bool low_blocked_left = label.anchor_y > height - area.bottom_left;
      const bool low_blocked_right = label.anchor_y > height - area.bottom_right;
      if (p.left && (top_blocked_left || low_blocked_left) && !top_blocked_right && !low_blocked_right) p.left = false;
      else if (!p.left && (top_blocked_right || low_blocked_right) && !top_blocked_left && !low_blocked_left) p.left = true;
      p.box.w = std::ceil(TextWidth(cr, p.label.text) + 2 * pad);
      p.box.h = std::ceil(line.height() + 2 * pad);
      placed.push_back(p);
    }
    for (const bool left : {true, false}) {
      std::vector<PlacedLabel*> column;
      for (PlacedLabel& p : placed) {
        if (p.left == left) column.push_back(&p);
      }
      if (column.empty()) continue;
      std::stable_sort(column.begin(), column.end(),
                       [](const PlacedLabel* a, const PlacedLabel* b) { return a->label.anchor_y < b->label.anchor_y; });
      // stack: each as near its anchor's height as the one above allows, then pushed up from the
      // bottom where the column overflows
      const double y_lo = margin + (left ? area.top_left : area.top_right);
      const double y_hi = height - margin - (left ? area.bottom_left : area.bottom_right);
      double below = y_lo;
      for (PlacedLabel* p : column) {
        p->box.y = std::round(std::max(p->label.anchor_y - 0.5 * p->box.h, below));
        below = p->box.y + p->box.h + gap;
      }
      double above = y_hi;
      for (auto it = column.rbegin(); it != column.rend(); ++it) {
        PlacedLabel* p = *it;
        p->box.y = std::round(std::max(y_lo, std::min(p->box.y, above - p->box.h)));
        above = p->box.y - gap;
      }
      // the column's edge: clear of the drawing over every row its boxes and anchors span
      double row_lo = 1e300, row_hi = -1e300, widest = 0;
      for (const PlacedLabel* p : column) {
        row_lo = std::min({row_lo, p->box.y, p->label.anchor_y});
        row_hi = std::max({row_hi, p->box.y + p->box.h, p->label.anchor_y});
        widest = std::max(widest, p->box.w);
      }
      double edge = left ? 1e300 : -1e300;
      for (int r = std::max(0, static_cast<int>(row_lo)); r < std::min<int>(static_cast<int>(area.rows.size()), static_cast<int>(row_hi) + 1); ++r) {
        const auto& [lo, hi] = area.rows[static_cast<std::size_t>(r)];
        if (lo > hi) continue;
        edge = left ? std::min(edge, lo - clear) : std::max(edge, hi + clear);
      }
      // where the drawing leaves no room, at the margin; never past the anchors
      for (const PlacedLabel* p : column) {
        edge = left ? std::min(edge, p->label.anchor_x - clear) : std::max(edge, p->label.anchor_x + clear);
      }
      const double right_end = std::min(static_cast<double>(width), area.right_limit) - margin;
      edge = left ? std::max(edge, margin + widest) : std::min(edge, right_end - widest);
      edge = std::round(edge);
      for (PlacedLabel* p : column) {
        p->box.x = left ? edge - p->box.w : edge;
        p->leader_x = edge;
        p->leader_y = p->box.y + 0.5 * p->box.h;
      }
      // two leaders that cross trade their boxes' heights (of one height, so the stack holds)
      auto crossing = [](const PlacedLabel* a, const PlacedLabel* b) {
        auto side = [](double ax, double ay, double bx, double by, double cx, double cy) {
          return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
        };
        const double d1 = side(a->label.anchor_x, a->label.anchor_y, a->leader_x, a->leader_y, b->label.anchor_x, b->label.anchor_y);
        const double d2 = side(a->label.anchor_x, a->label.anchor_y, a->leader_x, a->leader_y, b->leader_x, b->leader_y);
        const double d3 = side(b->label.anchor_x, b->label.anchor_y, b->leader_x, b->leader_y, a->label.anchor_x, a->label.anchor_y);
        const double d4 = side(b->label.anchor_x, b->label.anchor_y, b->leader_x, b->leader_y, a->leader_x, a->leader_y);
        return d1 * d2 < 0 && d3 * d4 < 0;
      };
      for (int pass = 0; pass < 8; ++pass) {
        bool swapped = false;
        for (std::size_t i = 0; i < column.size(); ++i) {
          for (std::size_t j = i + 1; j < column.size(); ++j) {
            PlacedLabel* a = column[i];
            PlacedLabel* b = column[j];
            if (a->box.h != b->box.h || !crossing(a, b)) continue;
            std::swap(a->box.y, b->box.y);
            std::swap(a->leader_y, b->leader_y);
            swapped = true;
          }
        }
        if (!swapped) break;
      }
    }
    return placed;
  });
}

void DrawLabels(const std::vector<PlacedLabel>& labels, Image* image) {
  if (labels.empty()) return;
  DrawOnto(image, "labels", [&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, image->height);
    const FontLine line = LineOf(cr);
    const double dot = std::max(1.5, 0.2 * t.font);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    // leaders and dots first, on a white halo, so that no box is crossed by another's leader
    for (const PlacedLabel& p : labels) {
      cairo_move_to(cr, p.label.anchor_x, p.label.anchor_y);
      cairo_line_to(cr, p.leader_x, p.leader_y);
      cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
      cairo_set_line_width(cr, std::max(2.5, 0.25 * t.font));
      cairo_stroke(cr);
      cairo_arc(cr, p.label.anchor_x, p.label.anchor_y, dot + 1.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    for (const PlacedLabel& p : labels) {
      cairo_set_source_rgb(cr, 0.12, 0.12, 0.12);
      cairo_move_to(cr, p.label.anchor_x, p.label.anchor_y);
      cairo_line_to(cr, p.leader_x, p.leader_y);
      cairo_set_line_width(cr, std::max(1.0, 0.08 * t.font));
      cairo_stroke(cr);
      cairo_arc(cr, p.label.anchor_x, p.label.anchor_y, dot, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    for (const PlacedLabel& p : labels) {
      cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
      cairo_rectangle(cr, p.box.x, p.box.y, p.box.w, p.box.h);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      cairo_set_line_width(cr, 1.0);
      cairo_rectangle(cr, p.box.x + 0.5, p.box.y + 0.5, p.box.w - 1, p.box.h - 1);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.12, 0.12, 0.12);
      cairo_move_to(cr, p.box.x + 0.5 * (p.box.w - TextWidth(cr, p.label.text)),
                    p.box.y + 0.5 * (p.box.h - line.height()) + line.ascent);
      cairo_show_text(cr, p.label.text.c_str());
    }
  });
}

OverlayBox LegendBox(const std::string& title, const std::vector<LegendEntry>& entries, int width, int height) {
  return Measure1x1([&](cairo_t* cr) { return LayOutLegend(cr, title, entries, width, height).panel; });
}

void DrawLegend(const std::string& title, const std::vector<LegendEntry>& entries, Image* image) {
  if (entries.empty() || image->height < kMinLabelledHeightPx) return;
  DrawOnto(image, "legend", [&](cairo_t* cr) {
    const LegendLayout l = LayOutLegend(cr, title, entries, image->width, image->height);
    const TextLayout t = TextLayoutFor(cr, image->height);
    const FontLine line = LineOf(cr);
    Panel(cr, l.panel.x, l.panel.y, l.panel.w, l.panel.h);
    double y = l.panel.y + t.pad;
    if (!l.title.empty()) {
      SetFont(cr, t.font, true);
      cairo_move_to(cr, l.panel.x + t.pad, y + line.ascent);
      cairo_show_text(cr, l.title.c_str());
      SetFont(cr, t.font, false);
      y += l.row;
    }
    for (std::size_t i = 0; i < entries.size(); ++i, y += l.row) {
      const double sx = l.panel.x + t.pad, sy = std::round(y + 0.5 * (line.height() - l.swatch));
      cairo_set_source_rgb(cr, entries[i].color.r, entries[i].color.g, entries[i].color.b);
      cairo_rectangle(cr, sx, sy, l.swatch, l.swatch);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
      cairo_set_line_width(cr, 1.0);
      cairo_rectangle(cr, sx + 0.5, sy + 0.5, l.swatch - 1, l.swatch - 1);
      cairo_stroke(cr);
      cairo_move_to(cr, sx + l.swatch + l.gap, y + line.ascent);
      cairo_show_text(cr, l.lines[i].c_str());
    }
  });
}

double ColorBarReservePx(const ColorBar& bar, int image_height) {
  Validate(bar);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    CheckCairoContext(cr, "colour bar");
  }
  const BarLayout l = LayOut(cr, bar, image_height);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return l.panel_w + 2 * l.right_margin;
}

void DrawColorBar(const ColorBar& bar, Image* image) {
  Validate(bar);
  DrawOnto(image, "colour bar", [&](cairo_t* cr) { DrawColorBarOn(cr, bar, image->width, image->height); });
}

void DrawCaption(const std::string& text, Image* image) {
  if (text.empty()) return;
  DrawOnto(image, "caption", [&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, image->height);
    const FontLine line = LineOf(cr);
    // each line cut so that the panel ends by 60 % of the width, leaving the rest to the scale bar
    std::vector<std::string> lines;
    double text_w = 0;
    for (std::size_t begin = 0; begin <= text.size();) {
      const std::size_t newline = std::min(text.find('\n', begin), text.size());
      lines.push_back(Elide(cr, text.substr(begin, newline - begin), 0.6 * image->width - t.margin - 2 * t.pad - 1));
      text_w = std::max(text_w, TextWidth(cr, lines.back()));
      begin = newline + 1;
    }
    const double panel_w = std::ceil(text_w + 2 * t.pad);
    const double panel_h = std::ceil(lines.size() * line.height() + 2 * t.pad);
    const double panel_x = std::round(t.margin);
    const double panel_y = std::round(image->height - t.margin - panel_h);
    Panel(cr, panel_x, panel_y, panel_w, panel_h);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      cairo_move_to(cr, panel_x + t.pad, panel_y + t.pad + i * line.height() + line.ascent);
      cairo_show_text(cr, lines[i].c_str());
    }
  });
}

double NiceLength(double length) {
  if (!(std::isfinite(length) && length > 0)) {
    throw InputError("scale bar: a nice length needs a finite positive length, got " + FormatShortest(length));
  }
  // the decade below, then the step of 1, 2, 5 or 10 nearest on a log scale; a negative power
  // divides, so that 0.2 is the double nearest 0.2
  const int k = static_cast<int>(std::floor(std::log10(length)));
  const double decade = k >= 0 ? std::pow(10.0, k) : 1.0 / std::pow(10.0, -k);
  double best = decade;
  for (const double m : {2.0, 5.0, 10.0}) {
    if (std::abs(std::log(m * decade / length)) < std::abs(std::log(best / length))) best = m * decade;
  }
  return best;
}

double ScaleBarLengthMm(double mm_per_pixel, int image_width) {
  if (!(std::isfinite(mm_per_pixel) && mm_per_pixel > 0)) {
    throw InputError("scale bar: mm per pixel must be finite and positive, got " + FormatShortest(mm_per_pixel));
  }
  return NiceLength(0.2 * image_width * mm_per_pixel);
}

void DrawScaleBar(double mm_per_pixel, Image* image) {
  const double length_mm = ScaleBarLengthMm(mm_per_pixel, image->width);
  DrawOnto(image, "scale bar", [&](cairo_t* cr) {
    const TextLayout t = TextLayoutFor(cr, image->height);
    const FontLine line = LineOf(cr);
    const std::string label = FormatShortest(length_mm) + " mm";
    // whole pixels, so that the bar is as long as it says to the pixel and its edges are crisp
    const double bar_px = std::max(1.0, std::round(length_mm / mm_per_pixel));
    const double bar_t = std::max(2.0, std::round(0.3 * t.font));
    const double tick_w = std::max(1.0, std::round(0.15 * t.font));
    const double tick_ext = std::round(0.35 * t.font);
    const double gap = std::round(0.3 * t.font);
    const double panel_w = std::ceil(std::max(bar_px, TextWidth(cr, label)) + 2 * t.pad);
    const double panel_h = std::ceil(line.height() + gap + 2 * tick_ext + bar_t + 2 * t.pad);
    const double panel_x = std::round(image->width - t.margin - panel_w);
    const double panel_y = std::round(image->height - t.margin - panel_h);
    Panel(cr, panel_x, panel_y, panel_w, panel_h);

    // the label centred over the bar
    const double x0 = std::round(panel_x + 0.5 * (panel_w - bar_px));
    const double baseline = std::round(panel_y + t.pad + line.ascent);
    cairo_move_to(cr, x0 + 0.5 * (bar_px - TextWidth(cr, label)), baseline);
    cairo_show_text(cr, label.c_str());

    // the bar, and its end ticks inside its length so that they do not lengthen it
    const double tick_y = std::round(baseline + line.descent + gap);
    const double bar_y = tick_y + tick_ext;
    cairo_rectangle(cr, x0, bar_y, bar_px, bar_t);
    cairo_rectangle(cr, x0, tick_y, tick_w, bar_t + 2 * tick_ext);
    cairo_rectangle(cr, x0 + bar_px - tick_w, tick_y, tick_w, bar_t + 2 * tick_ext);
    cairo_fill(cr);
  });
}

}  // namespace unfurl
