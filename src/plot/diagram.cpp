// Draws a DiagramSpec with Cairo onto an image surface (PNG) or an SVG surface with one layout and
// one drawing routine, labels placed where they cross the fewest lines, and lists its points as CSV.
#include "plot/diagram.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "plot/cairo_text.h"
#include "plot/nice_ticks.h"

namespace unfurl {

namespace {

// sizes, px (pt in SVG)
constexpr double kTitleFontPx = 17;
constexpr double kLabelFontPx = 15;
constexpr double kPadPx = 14;          // picture edge to the title
constexpr double kTitleGapPx = 10;     // title to the drawing's margin
constexpr double kLinkWidthPx = 3.2;
constexpr double kThinWidthPx = 1.8;
constexpr double kDashedWidthPx = 1.1;
constexpr double kRopeWidthPx = 2.2;
constexpr double kNoteWidthPx = 1.1;  // angle arcs, dimension and extension lines
constexpr double kJointRadiusPx = 5;
constexpr double kGroundDepthPx = 17;  // joint to the ground symbol's base
constexpr double kGroundWidthPx = 28;
constexpr double kHatchPx = 7;         // hatch stroke length and spacing
constexpr double kArrowPx = 9;         // arrowhead length
constexpr double kExtensionGapPx = 4;  // object to an extension line's start
constexpr double kExtensionOverPx = 5; // extension line past its dimension line
constexpr double kLabelGapPx = 4;      // label box to what it names
constexpr int kMinSizePx = 64, kMaxSizePx = 8192;
constexpr double kPi = 3.14159265358979323846;

constexpr double kInk = 0.1;        // links, joints, text
constexpr double kNoteInk = 0.25;   // angle arcs and dimensions
constexpr double kDashGrey = 0.5;
constexpr double kAxisInk = 0.3;    // joint axes
constexpr double kPlateGrey = 0.9;
constexpr double kBlockGrey = 0.82;
constexpr double kRopeRgb[3] = {0.0, 114 / 255.0, 178 / 255.0};  // Okabe-Ito blue, as the plots'

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

using Vec2 = Eigen::Vector2d;

std::string DiagramName(const DiagramSpec& spec) {
  return spec.title.empty() ? "diagram" : "diagram '" + spec.title + "'";
}

[[noreturn]] void Fail(const DiagramSpec& spec, const std::string& what) {
  throw InputError(DiagramName(spec) + ": " + what);
}

[[noreturn]] void CairoFail(const DiagramSpec& spec, cairo_status_t status) {
  throw SystemError(DiagramName(spec), std::string("cairo: ") + cairo_status_to_string(status));
}

void CheckCairo(const DiagramSpec& spec, cairo_t* cr) {
  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS) CairoFail(spec, status);
}

void CheckPoint(const DiagramSpec& spec, const Vec2& p, const std::string& what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) Fail(spec, what + ": coordinate is not finite");
}

void CheckRadius(const DiagramSpec& spec, double r, const std::string& what) {
  if (!std::isfinite(r) || r <= 0) Fail(spec, what + ": radius " + FormatShortest(r) + " is not positive");
}

void Validate(const DiagramSpec& spec) {
  if (spec.width_px < kMinSizePx || spec.width_px > kMaxSizePx || spec.height_px < kMinSizePx ||
      spec.height_px > kMaxSizePx) {
    Fail(spec, "size " + std::to_string(spec.width_px) + " x " + std::to_string(spec.height_px) +
                   " px is outside " + std::to_string(kMinSizePx) + ".." + std::to_string(kMaxSizePx));
  }
  if (!std::isfinite(spec.margin_px) || spec.margin_px < 0) Fail(spec, "margin is negative or not finite");
  if (spec.lines.empty() && spec.circles.empty() && spec.joints.empty() && spec.sliders.empty() &&
      spec.plates.empty() && spec.arcs.empty()) {
    Fail(spec, "nothing to draw");
  }
  for (const DiagramLine& l : spec.lines) {
    CheckPoint(spec, l.a_mm, "line '" + l.label + "'");
    CheckPoint(spec, l.b_mm, "line '" + l.label + "'");
  }
  for (const DiagramPlate& p : spec.plates) {
    for (const Vec2& q : p.points_mm) CheckPoint(spec, q, "plate");
  }
  for (const DiagramCircle& c : spec.circles) {
    CheckPoint(spec, c.centre_mm, "circle '" + c.label + "'");
    CheckRadius(spec, c.radius_mm, "circle '" + c.label + "'");
  }
  for (const DiagramArc& a : spec.arcs) {
    CheckPoint(spec, a.centre_mm, "arc");
    CheckRadius(spec, a.radius_mm, "arc");
    if (!std::isfinite(a.from_rad) || !std::isfinite(a.to_rad)) Fail(spec, "arc: angle is not finite");
  }
  for (const DiagramSlider& s : spec.sliders) {
    CheckPoint(spec, s.p_mm, "slider '" + s.label + "'");
    CheckPoint(spec, s.guide_a_mm, "slider '" + s.label + "' guide");
    CheckPoint(spec, s.guide_b_mm, "slider '" + s.label + "' guide");
    if (!std::isfinite(s.direction_rad) || !(s.length_mm > 0) || !(s.height_mm > 0) ||
        !std::isfinite(s.length_mm) || !std::isfinite(s.height_mm)) {
      Fail(spec, "slider '" + s.label + "': size or direction is not positive and finite");
    }
  }
  for (const DiagramJoint& j : spec.joints) {
    CheckPoint(spec, j.p_mm, "joint '" + j.label + "'");
    if (!std::isfinite(j.ground_direction_rad)) Fail(spec, "joint '" + j.label + "': ground direction is not finite");
  }
  for (const DiagramAngle& a : spec.angles) {
    CheckPoint(spec, a.vertex_mm, "angle '" + a.label + "'");
    CheckRadius(spec, a.radius_mm, "angle '" + a.label + "'");
    if (!std::isfinite(a.from_rad) || !std::isfinite(a.to_rad)) Fail(spec, "angle '" + a.label + "': not finite");
  }
  for (const DiagramDimension& d : spec.dimensions) {
    CheckPoint(spec, d.a_mm, "dimension '" + d.text + "'");
    CheckPoint(spec, d.b_mm, "dimension '" + d.text + "'");
    if (!std::isfinite(d.offset_mm)) Fail(spec, "dimension '" + d.text + "': offset is not finite");
  }
  for (const DiagramText& t : spec.texts) CheckPoint(spec, t.p_mm, "text '" + t.text + "'");
}

// a context on a throwaway surface, to measure text when nothing is drawn
CairoPtr MeasuringContext(const DiagramSpec& spec) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  CairoPtr cr(cairo_create(surface.get()));
  CheckCairo(spec, cr.get());
  return cr;
}

// the left normal of a -> b, unit (zero for a == b)
Vec2 LeftNormal(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double n = d.norm();
  return n > 0 ? Vec2(-d.y() / n, d.x() / n) : Vec2(0, 0);
}

// the slider block's corners, mm, counter-clockwise
std::array<Vec2, 4> BlockCorners(const DiagramSlider& s) {
  const Vec2 u(std::cos(s.direction_rad), std::sin(s.direction_rad));
  const Vec2 v(-u.y(), u.x());
  const Vec2 hu = u * (s.length_mm / 2), hv = v * (s.height_mm / 2);
  return {s.p_mm - hu - hv, s.p_mm + hu - hv, s.p_mm + hu + hv, s.p_mm - hu + hv};
}

double TitleHeight(cairo_t* cr, const DiagramSpec& spec) {
  if (spec.title.empty()) return 0;
  SetFont(cr, kTitleFontPx, true);
  return LineOf(cr).height();
}

DiagramLayout ComputeLayout(cairo_t* cr, const DiagramSpec& spec) {
  // the extent in mm of everything drawn to scale
  Vec2 lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  auto grow_disc = [&](const Vec2& c, double r) {
    grow(c - Vec2(r, r));
    grow(c + Vec2(r, r));
  };
  for (const DiagramLine& l : spec.lines) grow(l.a_mm), grow(l.b_mm);
  for (const DiagramPlate& p : spec.plates) for (const Vec2& q : p.points_mm) grow(q);
  for (const DiagramCircle& c : spec.circles) grow_disc(c.centre_mm, c.radius_mm);
  for (const DiagramArc& a : spec.arcs) grow_disc(a.centre_mm, a.radius_mm);
  for (const DiagramSlider& s : spec.sliders) {
    for (const Vec2& q : BlockCorners(s)) grow(q);
    grow(s.guide_a_mm), grow(s.guide_b_mm);
  }
  for (const DiagramJoint& j : spec.joints) grow(j.p_mm);
  for (const DiagramAngle& a : spec.angles) grow(a.vertex_mm);
  for (const DiagramDimension& d : spec.dimensions) {
    const Vec2 n = LeftNormal(d.a_mm, d.b_mm) * d.offset_mm;
    grow(d.a_mm), grow(d.b_mm), grow(d.a_mm + n), grow(d.b_mm + n);
  }
  for (const DiagramText& t : spec.texts) grow(t.p_mm);

  DiagramLayout layout;
  layout.width_px = spec.width_px;
  layout.height_px = spec.height_px;
  const double top = kPadPx + TitleHeight(cr, spec) + kTitleGapPx + spec.margin_px;
  const double left = spec.margin_px, right = spec.width_px - spec.margin_px;
  const double bottom = spec.height_px - spec.margin_px;
  if (right - left < 16 || bottom - top < 16) Fail(spec, "the margins and title leave no room to draw");
  const Vec2 extent = (hi - lo).cwiseMax(Vec2(1e-9, 1e-9));
  layout.px_per_mm = std::min((right - left) / extent.x(), (bottom - top) / extent.y());
  const Vec2 centre_mm = (lo + hi) / 2;
  layout.origin_x_px = (left + right) / 2 - centre_mm.x() * layout.px_per_mm;
  layout.origin_y_px = (top + bottom) / 2 + centre_mm.y() * layout.px_per_mm;
  return layout;
}

// --- what the labels must keep clear of: every stroke, sampled every few pixels

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Contains(const Vec2& p, double pad) const {
    return p.x() >= x0 - pad && p.x() <= x1 + pad && p.y() >= y0 - pad && p.y() <= y1 + pad;
  }
  double Overlap(const Box& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0;
  }
};

struct Obstacles {
  std::vector<Vec2> points_px;
  void Segment(const Vec2& a, const Vec2& b) {
    const int n = std::max(1, static_cast<int>((b - a).norm() / 2.5));
    for (int i = 0; i <= n; ++i) points_px.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  void Arc(const Vec2& c, double r, double from, double to) {
    // pixel angles: y is down, so a counter-clockwise mm arc turns clockwise on screen
    const int n = std::max(2, static_cast<int>(std::abs(to - from) * r / 2.5));
    for (int i = 0; i <= n; ++i) {
      const double t = from + (to - from) * i / n;
      points_px.push_back(c + r * Vec2(std::cos(t), -std::sin(t)));
    }
  }
  // a filled polygon's inside, every few pixels: a label must not sit inside a block either
  void Fill(const std::vector<Vec2>& polygon) {
    if (polygon.size() < 3) return;
    Vec2 lo = polygon[0], hi = polygon[0];
    for (const Vec2& p : polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (double y = lo.y() + 1.25; y < hi.y(); y += 2.5) {
      for (double x = lo.x() + 1.25; x < hi.x(); x += 2.5) {
        if (Inside(polygon, Vec2(x, y))) points_px.push_back(Vec2(x, y));
      }
    }
  }
  static bool Inside(const std::vector<Vec2>& polygon, const Vec2& p) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
        inside = !inside;
      }
    }
    return inside;
  }
  int Count(const Box& box, double pad) const {
    int hits = 0;
    for (const Vec2& p : points_px) hits += box.Contains(p, pad) ? 1 : 0;
    return hits;
  }
};

// --- drawing

void SetInk(cairo_t* cr, double grey) { cairo_set_source_rgb(cr, grey, grey, grey); }

void Stroke(cairo_t* cr, DiagramStroke stroke) {
  cairo_set_dash(cr, nullptr, 0, 0);
  switch (stroke) {
    case DiagramStroke::kLink:
      SetInk(cr, kInk);
      cairo_set_line_width(cr, kLinkWidthPx);
      break;
    case DiagramStroke::kThin:
      SetInk(cr, kInk);
      cairo_set_line_width(cr, kThinWidthPx);
      break;
    case DiagramStroke::kDashed: {
      static const double kDash[2] = {6, 4};
      SetInk(cr, kDashGrey);
      cairo_set_line_width(cr, kDashedWidthPx);
      cairo_set_dash(cr, kDash, 2, 0);
      break;
    }
    case DiagramStroke::kRope:
      cairo_set_source_rgb(cr, kRopeRgb[0], kRopeRgb[1], kRopeRgb[2]);
      cairo_set_line_width(cr, kRopeWidthPx);
      break;
    case DiagramStroke::kAxis: {
      // a centre line: long dash, gap, dot, gap
      static const double kDashDot[4] = {11, 3, 2, 3};
      SetInk(cr, kAxisInk);
      cairo_set_line_width(cr, kDashedWidthPx);
      cairo_set_dash(cr, kDashDot, 4, 0);
      break;
    }
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// a filled arrowhead with its tip at `tip`, pointing along `dir` (pixels, unit)
void Arrowhead(cairo_t* cr, Obstacles& obstacles, const Vec2& tip, const Vec2& dir) {
  const Vec2 n(-dir.y(), dir.x());
  const Vec2 base = tip - dir * kArrowPx;
  // a label must keep off the head as off the line it ends
  obstacles.Fill({tip, base + n * kArrowPx * 0.3, base - n * kArrowPx * 0.3});
  obstacles.Segment(base + n * kArrowPx * 0.3, base - n * kArrowPx * 0.3);
  cairo_move_to(cr, tip.x(), tip.y());
  cairo_line_to(cr, base.x() + n.x() * kArrowPx * 0.3, base.y() + n.y() * kArrowPx * 0.3);
  cairo_line_to(cr, base.x() - n.x() * kArrowPx * 0.3, base.y() - n.y() * kArrowPx * 0.3);
  cairo_close_path(cr);
  SetInk(cr, kNoteInk);
  cairo_fill(cr);
}

// short strokes at 45 degrees on the right of a -> b (pixels), the ground's hatching
void Hatch(cairo_t* cr, Obstacles& obstacles, const Vec2& a, const Vec2& b, std::vector<Vec2>* drawn = nullptr) {
  const double length = (b - a).norm();
  if (length <= 0) return;
  const Vec2 u = (b - a) / length;
  const Vec2 right(-u.y(), u.x());  // pixel y is down: this is the right-hand side on screen
  const Vec2 slant = (right - u).normalized() * kHatchPx * 1.2;
  for (double s = kHatchPx; s <= length + 1e-9; s += kHatchPx) {
    const Vec2 p = a + u * s;
    cairo_move_to(cr, p.x(), p.y());
    cairo_line_to(cr, p.x() + slant.x(), p.y() + slant.y());
    obstacles.Segment(p, p + slant);
    if (drawn != nullptr) drawn->push_back(p + slant);
  }
  SetInk(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

// one label to place: the candidate boxes' centres in order of preference
struct LabelJob {
  std::string text;
  std::vector<Vec2> centres_px;
};

// candidates around `anchor`: along each of `dirs` (unit, pixels), the box's near edge `gap` away
std::vector<Vec2> Around(const Vec2& anchor, const std::vector<Vec2>& dirs, double gap, double w, double h) {
  std::vector<Vec2> out;
  for (double extra : {0.0, 5.0, 12.0, 22.0, 34.0, 48.0}) {
    for (const Vec2& u : dirs) {
      const double half = std::abs(u.x()) * w / 2 + std::abs(u.y()) * h / 2;
      out.push_back(anchor + u * (gap + extra + half));
    }
  }
  return out;
}

// directions spreading out from `first`, alternately either side of it, every 22.5 degrees
std::vector<Vec2> Fan(const Vec2& first, int steps) {
  std::vector<Vec2> dirs;
  const double a0 = std::atan2(first.y(), first.x());
  dirs.push_back(Vec2(std::cos(a0), std::sin(a0)));
  for (int k = 1; k <= steps; ++k) {
    for (int s : {1, -1}) {
      const double a = a0 + s * k * kPi / 8;
      dirs.push_back(Vec2(std::cos(a), std::sin(a)));
    }
  }
  return dirs;
}

Vec2 PixelDir(double angle_rad) { return Vec2(std::cos(angle_rad), -std::sin(angle_rad)); }

void Draw(cairo_t* cr, const DiagramSpec& spec, const DiagramLayout& layout, DiagramPlacement* placement = nullptr) {
  auto px = [&](const Vec2& p) { return layout.ToPixel(p); };
  const double scale = layout.px_per_mm;
  Obstacles obstacles;
  std::vector<LabelJob> jobs;

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  // the title
  if (!spec.title.empty()) {
    SetFont(cr, kTitleFontPx, true);
    SetInk(cr, kInk);
    cairo_move_to(cr, (spec.width_px - TextWidth(cr, spec.title)) / 2, kPadPx + LineOf(cr).ascent);
    cairo_show_text(cr, spec.title.c_str());
  }
  SetFont(cr, kLabelFontPx, false);
  const FontLine line = LineOf(cr);
  auto text_w = [&](const std::string& t) { return TextWidth(cr, t) + 2; };
  const double text_h = line.height();

  // plates under everything
  for (const DiagramPlate& plate : spec.plates) {
    if (plate.points_mm.size() < 3) continue;
    for (std::size_t i = 0; i < plate.points_mm.size(); ++i) {
      const Vec2 p = px(plate.points_mm[i]);
      if (i == 0) cairo_move_to(cr, p.x(), p.y());
      else cairo_line_to(cr, p.x(), p.y());
    }
    cairo_close_path(cr);
    SetInk(cr, kPlateGrey);
    cairo_fill(cr);
  }

  // construction lines first, then circles, arcs and links
  std::vector<const DiagramLine*> ordered;
  auto construction = [](DiagramStroke stroke) { return stroke == DiagramStroke::kDashed || stroke == DiagramStroke::kAxis; };
  for (const DiagramLine& l : spec.lines) if (construction(l.stroke)) ordered.push_back(&l);
  for (const DiagramLine& l : spec.lines) if (!construction(l.stroke)) ordered.push_back(&l);
  for (const DiagramCircle& c : spec.circles) {
    const Vec2 p = px(c.centre_mm);
    const double r = c.radius_mm * scale;
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x(), p.y(), r, 0, 2 * kPi);
    Stroke(cr, c.stroke);
    obstacles.Arc(p, r, 0, 2 * kPi);
    if (c.centre_dot) {
      cairo_arc(cr, p.x(), p.y(), 2.2, 0, 2 * kPi);
      SetInk(cr, kInk);
      cairo_fill(cr);
      obstacles.points_px.push_back(p);
    }
    if (!c.label.empty()) {
      // outside the circle, preferably up and to the right
      jobs.push_back({c.label, Around(p, Fan(Vec2(0.7071, -0.7071), 8), r + kLabelGapPx, text_w(c.label), text_h)});
    }
  }
  for (const DiagramArc& a : spec.arcs) {
    const Vec2 p = px(a.centre_mm);
    const double r = a.radius_mm * scale;
    // the pixel frame's y is down: a counter-clockwise arc in mm is cairo_arc_negative of -angles
    cairo_new_sub_path(cr);
    cairo_arc_negative(cr, p.x(), p.y(), r, -a.from_rad, -a.to_rad);
    Stroke(cr, a.stroke);
    obstacles.Arc(p, r, a.from_rad, a.to_rad);
  }
  for (const DiagramLine* l : ordered) {
    const Vec2 a = px(l->a_mm), b = px(l->b_mm);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    Stroke(cr, l->stroke);
    obstacles.Segment(a, b);
    if (!l->label.empty()) {
      const Vec2 n = LeftNormal(a, b);
      std::vector<Vec2> centres;
      const double w = text_w(l->label);
      for (double t : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8}) {
        const Vec2 m = a + (b - a) * t;
        for (const Vec2& c : Around(m, {n, -n}, kLabelGapPx + 2, w, text_h)) centres.push_back(c);
      }
      jobs.push_back({l->label, centres});
    }
  }

  // sliders: the guide with its hatching, then the block
  for (const DiagramSlider& s : spec.sliders) {
    const Vec2 a = px(s.guide_a_mm), b = px(s.guide_b_mm);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    Stroke(cr, s.ground ? DiagramStroke::kThin : DiagramStroke::kLink);
    obstacles.Segment(a, b);
    if (s.ground) Hatch(cr, obstacles, a, b);
    const std::array<Vec2, 4> corners = BlockCorners(s);
    std::vector<Vec2> block;
    for (int i = 0; i < 4; ++i) {
      const Vec2 p = px(corners[static_cast<std::size_t>(i)]);
      if (i == 0) cairo_move_to(cr, p.x(), p.y());
      else cairo_line_to(cr, p.x(), p.y());
      obstacles.Segment(p, px(corners[static_cast<std::size_t>((i + 1) % 4)]));
      block.push_back(p);
    }
    obstacles.Fill(block);
    if (placement != nullptr) placement->slider_blocks_px.push_back(block);
    cairo_close_path(cr);
    SetInk(cr, kBlockGrey);
    cairo_fill_preserve(cr);
    Stroke(cr, DiagramStroke::kThin);
    if (!s.label.empty()) {
      const Vec2 c = px(s.p_mm);
      const double half = std::max(s.length_mm, s.height_mm) * scale / 2;
      jobs.push_back({s.label, Around(c, Fan(Vec2(0, -1), 8), half + kLabelGapPx, text_w(s.label), text_h)});
    }
  }

  // joints: the ground symbol, then the pin
  for (const DiagramJoint& j : spec.joints) {
    const Vec2 p = px(j.p_mm);
    if (j.ground) {
      const Vec2 u = PixelDir(j.ground_direction_rad);
      const Vec2 n(-u.y(), u.x());
      const Vec2 base = p + u * kGroundDepthPx;
      const Vec2 l = base + n * (kGroundWidthPx / 2), r = base - n * (kGroundWidthPx / 2);
      const Vec2 tl = base + n * (kGroundWidthPx * 0.3), tr = base - n * (kGroundWidthPx * 0.3);
      cairo_move_to(cr, p.x(), p.y());
      cairo_line_to(cr, tl.x(), tl.y());
      cairo_line_to(cr, tr.x(), tr.y());
      cairo_close_path(cr);
      SetInk(cr, kPlateGrey);
      cairo_fill_preserve(cr);
      Stroke(cr, DiagramStroke::kThin);
      cairo_move_to(cr, l.x(), l.y());
      cairo_line_to(cr, r.x(), r.y());
      Stroke(cr, DiagramStroke::kThin);
      obstacles.Segment(p, tl), obstacles.Segment(p, tr), obstacles.Segment(l, r);
      obstacles.Fill({p, tl, tr});
      // hatching on the far side of the base: right of r -> l is away from the joint
      std::vector<Vec2> symbol = {p, tl, tr, l, r};
      Hatch(cr, obstacles, r, l, &symbol);
      if (placement != nullptr) placement->ground_symbols_px.push_back(symbol);
    }
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x(), p.y(), kJointRadiusPx, 0, 2 * kPi);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    SetInk(cr, kInk);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    obstacles.Arc(p, kJointRadiusPx + 1, 0, 2 * kPi);
  }
  // joint labels first in the queue: they matter most
  std::vector<LabelJob> joint_jobs;
  for (const DiagramJoint& j : spec.joints) {
    if (j.label.empty()) continue;
    const Vec2 p = px(j.p_mm);
    // away from the ground symbol, else up-right
    const Vec2 first = j.ground ? -PixelDir(j.ground_direction_rad) + Vec2(0.8, 0) : Vec2(0.7071, -0.7071);
    joint_jobs.push_back({j.label, Around(p, Fan(first, 8), kJointRadiusPx + kLabelGapPx, text_w(j.label), text_h)});
  }
  jobs.insert(jobs.begin(), joint_jobs.begin(), joint_jobs.end());

  // angles: the arc, an arrowhead at its end, the label beyond its middle
  for (const DiagramAngle& a : spec.angles) {
    const Vec2 p = px(a.vertex_mm);
    const double r = a.radius_mm * scale;
    const double from = a.from_rad, to = a.to_rad;
    cairo_new_sub_path(cr);
    if (to >= from) cairo_arc_negative(cr, p.x(), p.y(), r, -from, -to);
    else cairo_arc(cr, p.x(), p.y(), r, -from, -to);
    SetInk(cr, kNoteInk);
    cairo_set_line_width(cr, kNoteWidthPx);
    cairo_stroke(cr);
    obstacles.Arc(p, r, from, to);
    if (placement != nullptr) {
      Obstacles arc;
      arc.Arc(p, r, from, to);
      placement->angle_arcs_px.push_back(arc.points_px);
    }
    // the arrowhead along the arc's tangent at its end, set back so its tip touches the end ray
    const double sense = to >= from ? 1 : -1;
    const Vec2 tip = p + r * PixelDir(to);
    const Vec2 tangent = PixelDir(to + sense * kPi / 2);
    if (std::abs(to - from) * r > kArrowPx * 1.5) Arrowhead(cr, obstacles, tip, tangent);
    if (!a.label.empty()) {
      const Vec2 mid = PixelDir((from + to) / 2);
      std::vector<Vec2> centres;
      const double w = text_w(a.label);
      // beyond the arc's middle, then along the arc either side of it, then inside
      for (double f : {0.0, 0.2, -0.2, 0.35, -0.35}) {
        const Vec2 u = PixelDir((from + to) / 2 + f * (to - from));
        for (const Vec2& c : Around(p + u * r, {u}, kLabelGapPx, w, text_h)) centres.push_back(c);
      }
      for (const Vec2& c : Around(p + mid * r, {-mid}, kLabelGapPx, w, text_h)) centres.push_back(c);
      jobs.push_back({a.label, centres});
    }
  }

  // dimensions: extension lines, the dimension line with its two arrowheads, the text beside it
  for (const DiagramDimension& d : spec.dimensions) {
    const Vec2 a = px(d.a_mm), b = px(d.b_mm);
    const Vec2 off = px(d.a_mm + LeftNormal(d.a_mm, d.b_mm) * d.offset_mm) - a;
    const double off_len = off.norm();
    const Vec2 a2 = a + off, b2 = b + off;
    SetInk(cr, kNoteInk);
    cairo_set_line_width(cr, kNoteWidthPx);
    if (off_len > kExtensionGapPx) {
      const Vec2 u = off / off_len;
      for (const Vec2& e : {a, b}) {
        const Vec2 s = e + u * kExtensionGapPx, t = e + off + u * kExtensionOverPx;
        cairo_move_to(cr, s.x(), s.y());
        cairo_line_to(cr, t.x(), t.y());
        obstacles.Segment(s, t);
      }
    }
    cairo_move_to(cr, a2.x(), a2.y());
    cairo_line_to(cr, b2.x(), b2.y());
    cairo_stroke(cr);
    obstacles.Segment(a2, b2);
    const double length = (b2 - a2).norm();
    if (length > 2.5 * kArrowPx) {
      const Vec2 u = (b2 - a2) / length;
      Arrowhead(cr, obstacles, a2, -u);
      Arrowhead(cr, obstacles, b2, u);
    }
    if (!d.text.empty()) {
      const Vec2 away = off_len > 0 ? Vec2(off / off_len) : LeftNormal(a, b);
      std::vector<Vec2> centres;
      const double w = text_w(d.text);
      for (double t : {0.5, 0.4, 0.6, 0.3, 0.7}) {
        const Vec2 m = a2 + (b2 - a2) * t;
        for (const Vec2& c : Around(m, {away}, kLabelGapPx, w, text_h)) centres.push_back(c);
      }
      for (const Vec2& c : Around(a2 + (b2 - a2) * 0.5, {-away}, kLabelGapPx, w, text_h)) centres.push_back(c);
      jobs.push_back({d.text, centres});
    }
  }
  for (const DiagramText& t : spec.texts) {
    const Vec2 p = px(t.p_mm);
    std::vector<Vec2> centres = {p};
    for (const Vec2& c : Around(p, Fan(Vec2(1, 0), 8), 0, text_w(t.text), text_h)) centres.push_back(c);
    jobs.push_back({t.text, centres});
  }

  // place each label at its least crowded candidate: strokes under it cost most, then other
  // labels, then leaving the picture; ties go to the earlier (preferred) candidate
  std::vector<Box> placed;
  for (const LabelJob& job : jobs) {
    const double w = text_w(job.text), h = text_h;
    double best_cost = HUGE_VAL;
    Box best;
    for (std::size_t k = 0; k < job.centres_px.size(); ++k) {
      const Vec2& c = job.centres_px[k];
      const Box box{c.x() - w / 2, c.y() - h / 2, c.x() + w / 2, c.y() + h / 2};
      double cost = 40.0 * obstacles.Count(box, 2.0) + 0.02 * static_cast<double>(k);
      for (const Box& other : placed) {
        const double overlap = Box{other.x0 - 3, other.y0 - 3, other.x1 + 3, other.y1 + 3}.Overlap(box);
        if (overlap > 0) cost += 200 + overlap;
      }
      if (box.x0 < 2 || box.y0 < 2 || box.x1 > spec.width_px - 2 || box.y1 > spec.height_px - 2) cost += 1e6;
      if (cost < best_cost) best_cost = cost, best = box;
    }
    placed.push_back(best);
    if (placement != nullptr) placement->labels.push_back({job.text, best.x0, best.y0, best.x1, best.y1});
    SetInk(cr, kInk);
    cairo_move_to(cr, best.x0 + 1, best.y0 + line.ascent);
    cairo_show_text(cr, job.text.c_str());
  }
  CheckCairo(spec, cr);
}


// every label's text, in drawing order
std::vector<std::string> Labels(const DiagramSpec& spec) {
  std::vector<std::string> out;
  auto add = [&](const std::string& t) {
    if (!t.empty()) out.push_back(t);
  };
  for (const DiagramJoint& j : spec.joints) add(j.label);
  for (const DiagramCircle& c : spec.circles) add(c.label);
  for (const DiagramLine& l : spec.lines) add(l.label);
  for (const DiagramSlider& s : spec.sliders) add(s.label);
  for (const DiagramAngle& a : spec.angles) add(a.label);
  for (const DiagramDimension& d : spec.dimensions) add(d.text);
  for (const DiagramText& t : spec.texts) add(t.text);
  return out;
}

}  // namespace

DiagramLayout ComputeDiagramLayout(const DiagramSpec& spec) {
  Validate(spec);
  CairoPtr cr = MeasuringContext(spec);
  return ComputeLayout(cr.get(), spec);
}

DiagramPlacement PlaceDiagram(const DiagramSpec& spec) {
  Validate(spec);
  // drawn on a surface of the PNG's size, so text is measured and placed as in the PNG
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, spec.width_px, spec.height_px));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    CairoFail(spec, cairo_surface_status(surface.get()));
  }
  CairoPtr cr(cairo_create(surface.get()));
  CheckCairo(spec, cr.get());
  DiagramPlacement placement;
  placement.layout = ComputeLayout(cr.get(), spec);
  Draw(cr.get(), spec, placement.layout, &placement);
  return placement;
}

std::vector<std::uint8_t> RenderDiagramPng(const DiagramSpec& spec) {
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

std::string RenderDiagramSvg(const DiagramSpec& spec) {
  Validate(spec);
  std::string svg;
  {
    SurfacePtr surface(cairo_svg_surface_create_for_stream(AppendChars, &svg, spec.width_px, spec.height_px));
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

  // the title and the labels as text too, for search and screen readers: Cairo draws glyph outlines
  const std::size_t svg_tag = svg.find("<svg");
  const std::size_t tag_end = svg_tag == std::string::npos ? svg_tag : svg.find('>', svg_tag);
  if (tag_end != std::string::npos) {
    std::string meta;
    if (!spec.title.empty()) meta += "\n<title>" + XmlEscape(spec.title) + "</title>";
    std::string desc;
    for (const std::string& label : Labels(spec)) desc += (desc.empty() ? "" : ", ") + label;
    if (!desc.empty()) meta += "\n<desc>Labels: " + XmlEscape(desc) + "</desc>";
    svg.insert(tag_end + 1, meta);
  }
  return svg;
}

std::string DiagramCsv(const DiagramSpec& spec) {
  Validate(spec);
  auto field = [](const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  std::string csv = "label,x_mm,y_mm\n";
  auto row = [&](const std::string& label, const Vec2& p) {
    csv += field(label) + "," + FormatShortest(p.x()) + "," + FormatShortest(p.y()) + "\n";
  };
  for (const DiagramJoint& j : spec.joints) if (!j.label.empty()) row(j.label, j.p_mm);
  for (const DiagramSlider& s : spec.sliders) if (!s.label.empty()) row(s.label, s.p_mm);
  for (const DiagramCircle& c : spec.circles) if (!c.label.empty()) row(c.label, c.centre_mm);
  return csv;
}

}  // namespace unfurl
