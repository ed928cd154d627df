#include "app/composite.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "core/suggest.h"
#include "image/png.h"
#include "plot/cairo_check.h"
#include "plot/cairo_text.h"

namespace unfurl {

int DataTable::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string DataTable::Csv() const {
  std::string csv;
  for (std::size_t c = 0; c < columns.size(); ++c) csv += (c == 0 ? "" : ",") + columns[c];
  csv += "\n";
  char buffer[64];
  for (const std::vector<double>& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      const int d = c < digits.size() ? digits[c] : 6;
      double v = row[c];
      // a value that rounds to zero prints as 0, never -0
      if (std::abs(v) < 0.5 * std::pow(10.0, -d)) v = 0.0;
      std::snprintf(buffer, sizeof buffer, "%s%.*f", c == 0 ? "" : ",", d, v);
      csv += buffer;
    }
    csv += "\n";
  }
  return csv;
}

namespace {

// U+2080 + d: the subscript digits, in UTF-8
std::string Subscript(const std::string& digits) {
  std::string out;
  for (char c : digits) {
    out += "\xE2\x82";
    out += static_cast<char>(0x80 + (c - '0'));
  }
  return out;
}

// the digits of `text` between `prefix` and `suffix` when it is exactly prefix, digits, suffix
// ("theta12_dot" with "theta" and "_dot": "12"), else nothing
std::optional<std::string> DigitsBetween(std::string_view text, std::string_view prefix, std::string_view suffix) {
  if (text.size() <= prefix.size() + suffix.size()) return std::nullopt;
  if (text.substr(0, prefix.size()) != prefix || text.substr(text.size() - suffix.size()) != suffix) {
    return std::nullopt;
  }
  const std::string_view digits = text.substr(prefix.size(), text.size() - prefix.size() - suffix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  return std::string(digits);
}

}  // namespace

bool GlobMatch(std::string_view pattern, std::string_view text) {
  constexpr std::size_t kNone = std::string_view::npos;
  std::size_t p = 0, t = 0;
  // the last '*' seen and the text position it was tried at: on a mismatch it takes one more character
  std::size_t star = kNone, star_text = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      star_text = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != kNone) {
      p = star + 1;
      t = ++star_text;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

ColumnMeaning MeaningOfColumn(const std::string& column) {
  // the unit is the name's tail, longest first
  static const std::pair<const char*, const char*> kUnits[] = {
      {"_mm_s2", "mm/s\xC2\xB2"}, {"_deg_s2", "\xC2\xB0/s\xC2\xB2"}, {"_mm_s", "mm/s"}, {"_deg_s", "\xC2\xB0/s"},
      {"_Nmm", "N\xC2\xB7mm"},     {"_deg", "\xC2\xB0"},                {"_mm", "mm"},     {"_N", "N"},
      {"_s", "s"}};
  std::string base = column, unit;
  for (const auto& [suffix, name] : kUnits) {
    const std::string_view s(suffix);
    if (base.size() > s.size() && base.compare(base.size() - s.size(), s.size(), s) == 0) {
      base.resize(base.size() - s.size());
      unit = name;
      break;
    }
  }
  // the symbols of the thesis (Fig. 3.2, App. A.3) and the words of the release's columns
  struct Rule {
    const char* prefix;  // the name is prefix, a number, suffix
    const char* suffix;
    const char* before;  // the text before the number, which is subscripted when `sub`
    const char* after;
    bool sub;
  };
  static const Rule kRules[] = {
      {"theta", "", "\xCE\xB8", "", true},
      {"theta", "_dot", "d\xCE\xB8", "/dt", true},
      {"theta", "_ddot", "d\xC2\xB2\xCE\xB8", "/dt\xC2\xB2", true},
      {"p", "_x", "p", " x", true},
      {"p", "_y", "p", " y", true},
      {"ring_rib", "", "ring rib ", "", false},
      {"ring_slider", "", "ring slider ", "", false},
      {"rib", "", "rib ", "", false},
      {"rib", "_rate", "rib ", " rate", false},
      {"rope", "", "rope ", " tension", false},
      {"spring", "", "spring ", " torque", false},
      {"energy", "", "energy ", "", false},
      {"latched", "", "rib ", " latched", false},
  };
  for (const Rule& rule : kRules) {
    if (const std::optional<std::string> k = DigitsBetween(base, rule.prefix, rule.suffix)) {
      return {rule.before + (rule.sub ? Subscript(*k) : *k) + rule.after, unit};
    }
  }
  static const std::pair<const char*, const char*> kNames[] = {
      {"t", "t"},
      {"x", "x"},
      {"x_dot", "\xE1\xBA\x8B"},   // ẋ
      {"x_ddot", "\xE1\xBA\x8D"},  // ẍ
      {"transmission", "transmission angle"},
      {"rocker", "rocker angle"},
      {"rope_loop", "rope loop length"},
      {"payout", "rope paid out"},
  };
  for (const auto& [name, text] : kNames) {
    if (base == name) return {text, unit};
  }
  std::string words = base;
  std::replace(words.begin(), words.end(), '_', ' ');
  return {words, unit};
}

std::vector<std::string> ExpandColumns(const std::vector<std::string>& names, const DataTable& table,
                                       const SourceLoc& loc, const std::string& what) {
  std::vector<std::string> out;
  const std::vector<std::string_view> known(table.columns.begin(), table.columns.end());
  for (const std::string& name : names) {
    std::vector<std::string> matched;
    if (name.find('*') == std::string::npos) {
      if (table.Column(name) >= 0) matched.push_back(name);
    } else {
      for (const std::string& column : table.columns) {
        if (GlobMatch(name, column)) matched.push_back(column);
      }
    }
    if (matched.empty()) {
      throw InputError(loc, what + ": no column " + (name.find('*') == std::string::npos ? "'" : "matches '") + name +
                                "' in this scene's data" + DidYouMean(name, known) +
                                "; `unfurl solve` prints the columns in its first line");
    }
    out.insert(out.end(), matched.begin(), matched.end());
  }
  return out;
}

namespace {

// "rib 0" -> "rib", "rope 3 tension" -> "rope tension": a quantity without its instance number
std::string WithoutNumber(const std::string& quantity) {
  std::string out;
  for (std::size_t i = 0; i < quantity.size(); ++i) {
    // a space and the digits after it are left out
    if (quantity[i] == ' ' && i + 1 < quantity.size() && std::isdigit(static_cast<unsigned char>(quantity[i + 1]))) {
      while (i + 1 < quantity.size() && std::isdigit(static_cast<unsigned char>(quantity[i + 1]))) ++i;
      continue;
    }
    out += quantity[i];
  }
  return out == "rib" ? "rib angle" : out;
}

std::string AxisLabel(const std::string& quantity, const std::string& unit) {
  return unit.empty() ? quantity : quantity + " (" + unit + ")";
}

// `title` cut at a character with an ellipsis to fit `width` px in the plots' title font at
// `scale` (plot.cpp: bold, 17 px at scale 1, 14 px padding each side)
std::string FitTitle(const std::string& title, double width, double scale) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* cr = cairo_create(surface);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    CheckCairoContext(cr, "composite");
  }
  SetFont(cr, 17.0 * scale, true);
  const double room = width - 2 * 14.0 * scale;
  std::string shown = title;
  if (TextWidth(cr, shown) > room) {
    while (!shown.empty() && TextWidth(cr, shown + "\xE2\x80\xA6") > room) {
      shown.pop_back();
      while (!shown.empty() && (static_cast<unsigned char>(shown.back()) & 0xc0) == 0x80) shown.pop_back();
      if (!shown.empty() && static_cast<unsigned char>(shown.back()) >= 0xc0) shown.pop_back();
    }
    while (!shown.empty() && shown.back() == ' ') shown.pop_back();
    shown += "\xE2\x80\xA6";
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return shown;
}

// more lines than this draw in one colour, thinner, without a legend: an envelope of many ribs
constexpr std::size_t kMaxLegendSeries = 6;

}  // namespace

CompositeFrame::CompositeFrame(const CompositeDesc& desc, const DataTable& table, std::string scene_title, int width,
                               int height)
    : table_(&table), title_(desc.title.value.empty() ? std::move(scene_title) : desc.title.value),
      width_(width), height_(height) {
  const std::string composite = "composite '" + desc.name.value + "'";
  if (table.rows.empty() || table.Column("t_s") != 0) {
    throw InputError(desc.loc, composite + ": the scene's data has no samples over time to plot");
  }
  // the title strip, then the view and the plots' panels below it
  strip_h_ = std::clamp(static_cast<int>(std::lround(0.065 * height)), 22, 72);
  const int body_h = height - strip_h_;
  const int n = static_cast<int>(desc.plots.size());
  std::vector<std::array<int, 4>> boxes;  // x, y, w, h of each panel
  if (desc.layout.value == "below") {
    const int plots_h = static_cast<int>(std::lround(desc.plot_share.value * body_h));
    view_x_ = 0, view_y_ = strip_h_, view_w_ = width, view_h_ = body_h - plots_h;
    for (int i = 0; i < n; ++i) {
      const int x0 = i * width / n, x1 = (i + 1) * width / n;
      boxes.push_back({x0, strip_h_ + view_h_, x1 - x0, plots_h});
    }
  } else {
    const int plots_w = static_cast<int>(std::lround(desc.plot_share.value * width));
    view_x_ = 0, view_y_ = strip_h_, view_w_ = width - plots_w, view_h_ = body_h;
    for (int i = 0; i < n; ++i) {
      const int y0 = strip_h_ + i * body_h / n, y1 = strip_h_ + (i + 1) * body_h / n;
      boxes.push_back({view_w_, y0, plots_w, y1 - y0});
    }
  }
  // the text's size follows the picture's height, so a 1080p composite reads as a 540p one
  const double scale = std::clamp(height / 620.0, 0.75, 2.5);
  // every plot's columns first, so that a bad one is an error at any size
  for (int i = 0; i < n; ++i) {
    const CompositePlotDesc& plot = desc.plots[static_cast<std::size_t>(i)];
    const std::string what = composite + ": plot " + std::to_string(i + 1);
    ExpandColumns({plot.x.value}, table, plot.x.loc, what + ": x");
    ExpandColumns(plot.y.value, table, plot.y.loc, what + ": y");
  }
  for (int i = 0; i < n; ++i) {
    const CompositePlotDesc& plot = desc.plots[static_cast<std::size_t>(i)];
    const std::string what = composite + ": plot " + std::to_string(i + 1);
    Panel panel;
    panel.x = boxes[static_cast<std::size_t>(i)][0];
    panel.y = boxes[static_cast<std::size_t>(i)][1];
    panel.spec.width_px = boxes[static_cast<std::size_t>(i)][2];
    panel.spec.height_px = boxes[static_cast<std::size_t>(i)][3];
    panel.spec.scale = scale;
    panel.spec.title = FitTitle(plot.title.value, panel.spec.width_px, scale);
    const std::string x = ExpandColumns({plot.x.value}, table, plot.x.loc, what + ": x").front();
    panel.x_column = table.Column(x);
    const ColumnMeaning x_meaning = MeaningOfColumn(x);
    panel.spec.x.label = AxisLabel(x_meaning.quantity, x_meaning.unit);
    const std::vector<std::string> ys = ExpandColumns(plot.y.value, table, plot.y.loc, what + ": y");
    const ColumnMeaning first = MeaningOfColumn(ys.front());
    for (const std::string& y : ys) {
      const ColumnMeaning m = MeaningOfColumn(y);
      if (m.unit != first.unit) {
        throw InputError(plot.y.loc, what + ": y mixes units: '" + ys.front() + "' is in " +
                                         (first.unit.empty() ? "no unit" : first.unit) + ", '" + y + "' in " +
                                         (m.unit.empty() ? "no unit" : m.unit) + "; give each unit its own [[composite.plot]]");
      }
      Series series;
      series.label = ys.size() > kMaxLegendSeries ? "" : m.quantity;
      const int column = table.Column(y);
      panel.y_columns.push_back(column);
      for (const std::vector<double>& row : table.rows) {
        series.x.push_back(row[static_cast<std::size_t>(panel.x_column)]);
        series.y.push_back(row[static_cast<std::size_t>(column)]);
      }
      if (ys.size() > kMaxLegendSeries) {
        series.colour_index = 0;
        series.line_width_px = 1.0;
      }
      panel.spec.series.push_back(std::move(series));
    }
    std::string quantity = plot.y_label.value;
    if (quantity.empty()) quantity = ys.size() == 1 ? first.quantity : WithoutNumber(first.quantity);
    panel.spec.y.label = AxisLabel(quantity, first.unit);
    if (ys.size() == 1 || ys.size() > kMaxLegendSeries) panel.spec.legend = LegendPosition::kNone;
    // laid out once here, so that a panel too small for its labels is found now, not at a frame
    try {
      ComputePlotLayout(panel.spec);
    } catch (const InputError&) {
      throw CompositeTooSmall(desc.loc, composite + ": not drawn at " + std::to_string(width) + "x" +
                                            std::to_string(height) + ": plot " + std::to_string(i + 1) + "'s " +
                                            std::to_string(panel.spec.width_px) + "x" +
                                            std::to_string(panel.spec.height_px) + " px panel is too small for its labels");
    }
    panels_.push_back(std::move(panel));
  }
}

double CompositeFrame::XAt(int column, double t_s) const {
  const std::vector<std::vector<double>>& rows = table_->rows;
  const auto c = static_cast<std::size_t>(column);
  if (t_s <= rows.front()[0]) return rows.front()[c];
  if (t_s >= rows.back()[0]) return rows.back()[c];
  const auto after = std::lower_bound(rows.begin(), rows.end(), t_s,
                                      [](const std::vector<double>& row, double t) { return row[0] < t; });
  const std::vector<double>& b = *after;
  const std::vector<double>& a = *(after - 1);
  const double span = b[0] - a[0];
  const double u = span > 0 ? (t_s - a[0]) / span : 1.0;
  return a[c] + u * (b[c] - a[c]);
}

PlotSpec CompositeFrame::PlotAt(std::size_t index, double t_s) const {
  const Panel& panel = panels_.at(index);
  PlotSpec spec = panel.spec;
  if (panel.x_column == 0) {
    spec.cursor_x = t_s;
    return spec;
  }
  spec.series.clear();
  std::vector<Series> trails;
  for (std::size_t k = 0; k < panel.spec.series.size(); ++k) {
    const Series& whole = panel.spec.series[k];
    Series faded = whole;
    faded.label.clear();
    const Rgb c = whole.colour ? *whole.colour
                               : PaletteColour(whole.colour_index >= 0 ? whole.colour_index : static_cast<int>(k));
    faded.colour = Rgb{0.25 * c.r + 0.75, 0.25 * c.g + 0.75, 0.25 * c.b + 0.75};
    spec.series.push_back(std::move(faded));
    Series trail = whole;
    trail.colour_index = whole.colour_index >= 0 ? whole.colour_index : static_cast<int>(k);
    trail.x.clear();
    trail.y.clear();
    const std::vector<std::vector<double>>& rows = table_->rows;
    for (const std::vector<double>& row : rows) {
      if (row[0] > t_s) break;
      trail.x.push_back(row[static_cast<std::size_t>(panel.x_column)]);
      trail.y.push_back(row[static_cast<std::size_t>(panel.y_columns[k])]);
    }
    trail.x.push_back(XAt(panel.x_column, t_s));
    trail.y.push_back(XAt(panel.y_columns[k], t_s));
    trail.dot_at_end = !trail.label.empty();  // many thin lines (no labels): no dots
    trails.push_back(std::move(trail));
  }
  spec.series.insert(spec.series.end(), trails.begin(), trails.end());
  // the range stays the whole data's, as the faded lines hold it
  return spec;
}

namespace {

void Blit(const Image& from, int x0, int y0, Image* to) {
  for (int y = 0; y < from.height && y0 + y < to->height; ++y) {
    const int w = std::min(from.width, to->width - x0);
    std::copy_n(from.Pixel(0, y), static_cast<std::size_t>(w) * 4, to->Pixel(x0, y0 + y));
  }
}

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};

// the title strip: the title at the left in bold, `when` at the right, a hairline under both
Image TitleStrip(const std::string& title, const std::string& when, int width, int height) {
  std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  CheckCairoSurface(surface.get(), "composite", width, height);
  std::unique_ptr<cairo_t, CairoDeleter> cr(cairo_create(surface.get()));
  cairo_t* c = cr.get();
  CheckCairoContext(c, "composite");
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  const double pad = 0.45 * height;
  const double size = 0.42 * height;
  SetFont(c, size, false);
  const double when_w = TextWidth(c, when);
  const FontLine line = LineOf(c);
  const double baseline = 0.5 * height + 0.5 * (line.ascent - line.descent);
  cairo_set_source_rgb(c, 0.2, 0.2, 0.2);
  cairo_move_to(c, width - pad - when_w, baseline);
  cairo_show_text(c, when.c_str());
  SetFont(c, size, true);
  // a title too long for the strip is cut at a character, with an ellipsis
  std::string shown = title.substr(0, title.find('\n'));
  const double room = width - 3 * pad - when_w;
  if (TextWidth(c, shown) > room) {
    while (!shown.empty() && TextWidth(c, shown + "\xE2\x80\xA6") > room) {
      shown.pop_back();
      while (!shown.empty() && (static_cast<unsigned char>(shown.back()) & 0xc0) == 0x80) shown.pop_back();
      if (!shown.empty() && static_cast<unsigned char>(shown.back()) >= 0xc0) shown.pop_back();
    }
    shown += "\xE2\x80\xA6";
  }
  cairo_set_source_rgb(c, 0.1, 0.1, 0.1);
  cairo_move_to(c, pad, baseline);
  cairo_show_text(c, shown.c_str());
  cairo_set_source_rgb(c, 0.75, 0.75, 0.75);
  cairo_rectangle(c, 0, height - 1, width, 1);
  cairo_fill(c);
  cairo_surface_flush(surface.get());
  if (cairo_status(c) != CAIRO_STATUS_SUCCESS) {
    throw SystemError("composite", std::string("cairo: ") + cairo_status_to_string(cairo_status(c)));
  }
  Image image(width, height);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.Pixel(x, y);
      p[0] = static_cast<std::uint8_t>(row[x] >> 16);
      p[1] = static_cast<std::uint8_t>(row[x] >> 8);
      p[2] = static_cast<std::uint8_t>(row[x]);
      p[3] = 255;
    }
  }
  return image;
}

}  // namespace

void CompositeFrame::Compose(const Image& view, double t_s, const std::string& when, Image* out) const {
  if (out->width != width_ || out->height != height_) *out = Image(width_, height_);
  std::fill(out->rgba.begin(), out->rgba.end(), std::uint8_t{255});
  Blit(TitleStrip(title_, when, width_, strip_h_), 0, 0, out);
  Blit(view, view_x_, view_y_, out);
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Image plot = DecodePng(RenderPlotPng(PlotAt(i, t_s)), "composite plot");
    Blit(plot, panels_[i].x, panels_[i].y, out);
  }
}

}  // namespace unfurl
