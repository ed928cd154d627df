// The rope-pulley base in closed form: tangents between circles and wrap arcs, thesis App. A.2,
// with its printed typos corrected (each correction, with numbers, in docs/rope-pulley.md).
#include "mechanism/rope_pulley.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;

template <typename... Args>
std::string Format(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

double Sign(WrapSense sense) { return sense == WrapSense::kCounterClockwise ? 1.0 : -1.0; }

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d Unit(double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

double WrapPositive(double angle) {
  double a = std::fmod(angle, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a;
}

bool Positive(double value) { return std::isfinite(value) && value > 0; }

// where the line through a and b crosses the ray from the origin along e, as a distance along e
// (how far out the chord between two neighbours sits on a pulley's radial line)
double ChordRadius(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& e) {
  const Eigen::Vector2d ab = b - a;
  const double denominator = Cross(e, ab);
  return std::abs(denominator) < 1e-12 ? 0.0 : Cross(a, ab) / denominator;
}

// the layout's own ranges, or "" when it is usable
std::string LayoutFailure(const RopeLayout& layout, std::size_t slider_count) {
  if (layout.ribs < 2) {
    return Format("rope layout: ribs = %d, the loop needs at least 2", layout.ribs);
  }
  if (!Positive(layout.fixed_radius_mm)) {
    return Format("rope layout: fixed_radius_mm = %g must be positive", layout.fixed_radius_mm);
  }
  if (!(layout.fixed_azimuth_fraction > 0 && layout.fixed_azimuth_fraction < 1)) {
    return Format("rope layout: fixed_azimuth_fraction = %g must lie in (0, 1), strictly between "
                  "two ribs' planes", layout.fixed_azimuth_fraction);
  }
  if (!Positive(layout.fixed_pulley_radius_mm)) {
    return Format("rope layout: fixed_pulley_radius_mm = %g must be positive",
                  layout.fixed_pulley_radius_mm);
  }
  if (!Positive(layout.slider_pulley_radius_mm)) {
    return Format("rope layout: slider_pulley_radius_mm = %g must be positive",
                  layout.slider_pulley_radius_mm);
  }
  if (!Positive(layout.drum_radius_mm)) {
    return Format("rope layout: drum_radius_mm = %g must be positive", layout.drum_radius_mm);
  }
  if (layout.drum_station < 0 || layout.drum_station >= layout.ribs) {
    return Format("rope layout: drum_station = %d must name a fixed station 0 .. %d",
                  layout.drum_station, layout.ribs - 1);
  }
  if (!std::isfinite(layout.azimuth0_rad) || !std::isfinite(layout.slider_pulley_offset_mm)) {
    return "rope layout: azimuth0_rad and slider_pulley_offset_mm must be finite";
  }
  if (slider_count != static_cast<std::size_t>(layout.ribs)) {
    return Format("rope layout: %d slider radii given for %d ribs", static_cast<int>(slider_count),
                  layout.ribs);
  }
  return "";
}

}  // namespace

std::string PulleyName(const RopePulley& pulley) {
  switch (pulley.kind) {
    case PulleyKind::kSlider: return Format("slider pulley S%d", pulley.index);
    case PulleyKind::kFixed: return Format("fixed pulley F%d", pulley.index);
    case PulleyKind::kDrum: return Format("motor drum F%d", pulley.index);
  }
  return "pulley";
}

// thesis App. A.2: D^2 + (r1 + r2)^2 = L^2 for the crossed span; the open span has |r1 - r2|
RopeTangent TangentSpan(const RopePulley& from, const RopePulley& to, int from_index,
                        int to_index) {
  RopeTangent result;
  RopeSpan& span = result.span;
  span.from = from_index;
  span.to = to_index;
  const Eigen::Vector2d d = to.p_WC_mm - from.p_WC_mm;
  const double L = d.norm();
  span.centre_distance_mm = L;

  // the rope leaves `from` along t with each centre on the side its sense says: c = p + s r n,
  // n = t turned a quarter counter-clockwise. Then d = D t + k n, k = s_to r_to - s_from r_from,
  // so |d|^2 = D^2 + k^2 and, as complex numbers, t = d (D - i k) / L^2.
  const double k = Sign(to.sense) * to.radius_mm - Sign(from.sense) * from.radius_mm;
  const bool crossed = from.sense != to.sense;
  if (!(L >= std::abs(k)) || !(L > 0)) {
    result.status = RopeStatus::kNoTangent;
    result.detail = Format(
        crossed ? "no crossed rope tangent from %s to %s: centre distance %.3f mm < r1 + r2 = "
                  "%.3f mm (the pulleys overlap)"
                : "no open rope tangent from %s to %s: centre distance %.3f mm < |r1 - r2| = "
                  "%.3f mm (one pulley lies inside the other)",
        PulleyName(from).c_str(), PulleyName(to).c_str(), L, std::abs(k));
    return result;
  }
  const double D = std::sqrt(std::max(0.0, L * L - k * k));
  span.free_length_mm = D;
  span.direction = Eigen::Vector2d(d.x() * D + d.y() * k, d.y() * D - d.x() * k) / (L * L);
  const Eigen::Vector2d n(-span.direction.y(), span.direction.x());
  span.p_W_leave_mm = from.p_WC_mm - Sign(from.sense) * from.radius_mm * n;
  span.p_W_arrive_mm = to.p_WC_mm - Sign(to.sense) * to.radius_mm * n;
  return result;
}

RopeState RopeAt(const RopeLayout& layout, const std::vector<double>& slider_radii_mm) {
  RopeState state;
  const std::string layout_failure = LayoutFailure(layout, slider_radii_mm.size());
  if (!layout_failure.empty()) {
    state.status = RopeStatus::kBadLayout;
    state.detail = layout_failure;
    return state;
  }
  const int n = layout.ribs;
  const int m = 2 * n;
  const double pitch_rad = 2.0 * kPi / n;

  // the star: slider pulley Sk on rib k's radial line, wrapped clockwise, the rope under its
  // inner side like a sling; fixed pulley Fk between ribs k and k + 1, wrapped counter-clockwise,
  // the rope over its outer side
  state.pulleys.resize(m);
  for (int rib = 0; rib < n; ++rib) {
    const double r_s = slider_radii_mm[rib];
    const double centre_radius_mm = r_s + layout.slider_pulley_offset_mm;
    if (!std::isfinite(r_s) || !(centre_radius_mm > 0)) {
      state.status = RopeStatus::kBadLayout;
      state.detail = Format("slider pulley S%d: centre at radius %g mm (slider pin at %g mm); it "
                            "must be finite and outward of the axis",
                            rib, centre_radius_mm, r_s);
      return state;
    }
    RopePulley& slider = state.pulleys[2 * rib];
    slider.kind = PulleyKind::kSlider;
    slider.index = rib;
    slider.p_WC_mm = centre_radius_mm * Unit(layout.azimuth0_rad + rib * pitch_rad);
    slider.radius_mm = layout.slider_pulley_radius_mm;
    slider.sense = WrapSense::kClockwise;

    RopePulley& fixed = state.pulleys[2 * rib + 1];
    const bool drum = rib == layout.drum_station;
    fixed.kind = drum ? PulleyKind::kDrum : PulleyKind::kFixed;
    fixed.index = rib;
    fixed.p_WC_mm = layout.fixed_radius_mm *
                    Unit(layout.azimuth0_rad + (rib + layout.fixed_azimuth_fraction) * pitch_rad);
    fixed.radius_mm = drum ? layout.drum_radius_mm : layout.fixed_pulley_radius_mm;
    fixed.sense = WrapSense::kCounterClockwise;
  }

  // every span is a crossed tangent, thesis App. A.2's D^2 = L^2 - (r1 + r2)^2
  state.spans.resize(m);
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    RopeTangent tangent = TangentSpan(state.pulleys[i], state.pulleys[j], i, j);
    if (!tangent.ok()) {
      state.status = tangent.status;
      state.detail = tangent.detail;
      return state;
    }
    state.spans[i] = tangent.span;
  }

  // pulleys that are not neighbours in the loop must not intersect either
  for (int i = 0; i < m; ++i) {
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      const RopePulley& a = state.pulleys[i];
      const RopePulley& b = state.pulleys[j];
      const double distance = (a.p_WC_mm - b.p_WC_mm).norm();
      if (distance < a.radius_mm + b.radius_mm) {
        state.status = RopeStatus::kPulleysOverlap;
        state.detail = Format("%s and %s overlap: centre distance %.3f mm < sum of radii %.3f mm",
                              PulleyName(a).c_str(), PulleyName(b).c_str(), distance,
                              a.radius_mm + b.radius_mm);
        return state;
      }
    }
  }

  // each pulley must sit on the side of its neighbours' line that its sense needs: a slider
  // pulley inside the line between its fixed pulleys, so that the rope pulls it outward
  for (int i = 0; i < m; ++i) {
    const RopePulley& before = state.pulleys[(i + m - 1) % m];
    const RopePulley& here = state.pulleys[i];
    const RopePulley& after = state.pulleys[(i + 1) % m];
    const double turn = Cross(here.p_WC_mm - before.p_WC_mm, after.p_WC_mm - here.p_WC_mm);
    if (Sign(here.sense) * turn > 0) continue;
    const Eigen::Vector2d e_r = here.p_WC_mm.normalized();
    state.status = RopeStatus::kWrongSide;
    state.detail = Format(
        here.kind == PulleyKind::kSlider
            ? "%s lies outside the line between %s and %s (its centre at radius %.3f mm, the "
              "line at %.3f mm): the rope would pull the slider inward"
            : "%s lies inside the line between %s and %s (its centre at radius %.3f mm, the "
              "line at %.3f mm): the rope would leave it",
        PulleyName(here).c_str(), PulleyName(before).c_str(), PulleyName(after).c_str(),
        here.p_WC_mm.norm(), ChordRadius(before.p_WC_mm, after.p_WC_mm, e_r));
    return state;
  }

  // wrap arcs: the turn from the arriving span to the leaving one, in the pulley's own sense
  // (thesis App. A.2's "Cord L1", "Cord L2", which are arcs, r * angle)
  state.wrap_rad.resize(m);
  state.free_length_mm = 0;
  state.wrap_length_mm = 0;
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector2d& t_in = state.spans[(i + m - 1) % m].direction;
    const Eigen::Vector2d& t_out = state.spans[i].direction;
    const double turn_rad = std::atan2(Cross(t_in, t_out), t_in.dot(t_out));
    state.wrap_rad[i] = WrapPositive(Sign(state.pulleys[i].sense) * turn_rad);
    state.free_length_mm += state.spans[i].free_length_mm;
    state.wrap_length_mm += state.pulleys[i].radius_mm * state.wrap_rad[i];
  }
  state.loop_length_mm = state.free_length_mm + state.wrap_length_mm;

  // d(length)/d(centre) = t_in - t_out for every pulley (the rope pulls it with T (t_out - t_in));
  // a slider pulley moves along its radial line with its pin
  state.dlength_dslider.resize(n);
  state.speed_ratio = 0;
  for (int rib = 0; rib < n; ++rib) {
    const int i = 2 * rib;
    const Eigen::Vector2d e_r = Unit(layout.azimuth0_rad + rib * pitch_rad);
    const Eigen::Vector2d gradient =
        state.spans[(i + m - 1) % m].direction - state.spans[i].direction;
    state.dlength_dslider[rib] = gradient.dot(e_r);
    state.speed_ratio += state.dlength_dslider[rib];
  }
  return state;
}

RopeState RopeAt(const RopeLayout& layout, double slider_radius_mm) {
  return RopeAt(layout, std::vector<double>(std::max(layout.ribs, 0), slider_radius_mm));
}

// thesis §3.5: the motor winds rope onto its drum and the sliders move out
RopeTakeUp TakeUp(const RopeLayout& layout, const std::vector<double>& from_radii_mm,
                  const std::vector<double>& to_radii_mm) {
  RopeTakeUp result;
  const RopeState from = RopeAt(layout, from_radii_mm);
  if (!from.ok()) {
    result.status = from.status;
    result.detail = "rope at the start of the move: " + from.detail;
    return result;
  }
  const RopeState to = RopeAt(layout, to_radii_mm);
  if (!to.ok()) {
    result.status = to.status;
    result.detail = "rope at the end of the move: " + to.detail;
    return result;
  }
  result.take_up_mm = from.loop_length_mm - to.loop_length_mm;
  result.drum_angle_rad = result.take_up_mm / layout.drum_radius_mm;
  return result;
}

double LoopLengthRate(const RopeState& state, const std::vector<double>& slider_rates_mm_s) {
  double rate = 0;
  const std::size_t count = std::min(state.dlength_dslider.size(), slider_rates_mm_s.size());
  for (std::size_t rib = 0; rib < count; ++rib) {
    rate += state.dlength_dslider[rib] * slider_rates_mm_s[rib];
  }
  return rate;
}

}  // namespace unfurl
