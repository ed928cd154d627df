// The rope-and-pulley base that turns the eight six-bars into one mechanism (thesis §3.4,
// App. A.2): one rope zigzags between a pulley on every slider and fixed pulleys on the hub, and a
// motor drum in the loop winds it in, pulling every slider outward. Design: docs/rope-pulley.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mechanism/six_bar.h"

namespace unfurl {

// Where the pulleys sit and how big they are. None of these is in the thesis except the drum's
// radius (recovered from §3.6); the defaults are our choices, explained in docs/rope-pulley.md.
// The scene exposes every field under the same name.
struct RopeLayout {
  int ribs = 8;
  double azimuth0_rad = 0;  // rib 0's radial plane, from world +x toward +y (as BayLayout's)
  // fixed pulley k sits on the hub at radius R_f, at azimuth azimuth0 + (k + fraction) 2 pi / ribs:
  // with 0.5, halfway between the planes of ribs k and k + 1 (the thesis's theta1 = pi / ribs)
  // R_f (thesis App. A.2's R2, "distance between fixed pulley and origin"): chosen so that the rope
  // wraps each slider pulley by the thesis's beta = 60 deg (§3.6) at full deployment
  double fixed_radius_mm = 234.3;
  double fixed_azimuth_fraction = 0.5;    // in (0, 1)
  double fixed_pulley_radius_mm = 30;     // r1
  double slider_pulley_radius_mm = 10;    // r2
  // the slider pulley's axle is this far outward of the slider pin p3 (on the rib's radial line)
  double slider_pulley_offset_mm = 0;
  // fixed station drum_station carries the motor's drum instead of an idler pulley; the thesis's
  // torque (§3.6, tau_r = R F_R cos(beta) = 8.9416 N cm with F_R = 5.9611 N) implies R = 30 mm
  int drum_station = 0;
  double drum_radius_mm = 30;
  double rope_height_mm = 25;  // the rope's plane above the base plate's top (world z), for drawing
};

// How the rope runs around a pulley, seen from world +z.
enum class WrapSense { kCounterClockwise, kClockwise };

enum class PulleyKind { kSlider, kFixed, kDrum };

// One pulley in the rope's plane: world x, y of its centre, mm.
struct RopePulley {
  PulleyKind kind = PulleyKind::kFixed;
  int index = 0;  // the rib (slider pulley Sk) or the fixed station (Fk)
  Eigen::Vector2d p_WC_mm = Eigen::Vector2d::Zero();
  double radius_mm = 0;
  WrapSense sense = WrapSense::kCounterClockwise;
};

// "slider pulley S3", "fixed pulley F2", "motor drum F0": the names messages use.
std::string PulleyName(const RopePulley& pulley);

enum class RopeStatus {
  kOk,
  kBadLayout,       // a radius or count out of range, or the wrong number of slider radii
  kNoTangent,       // consecutive pulleys too close for the rope's tangent (L < r1 + r2 crossed)
  kPulleysOverlap,  // two pulleys that are not consecutive in the loop intersect
  kWrongSide,       // a slider pulley outside the line between its fixed pulleys: the rope would
                    // pull it inward and leave the pulley
};

// One free span: the straight rope tangent to two pulleys, world xy, mm (thesis App. A.2).
struct RopeSpan {
  int from = 0, to = 0;                                   // pulley indices in the loop
  Eigen::Vector2d p_W_leave_mm = Eigen::Vector2d::Zero();   // tangent point on `from`
  Eigen::Vector2d p_W_arrive_mm = Eigen::Vector2d::Zero();  // tangent point on `to`
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();     // unit, from -> to
  double centre_distance_mm = 0;                          // L
  double free_length_mm = 0;                              // D
};

// A tangent's outcome as a value; `span` is valid only when status is kOk.
struct RopeTangent {
  RopeStatus status = RopeStatus::kOk;
  RopeSpan span;
  std::string detail;  // for a failure: the pulleys and the numbers
  bool ok() const { return status == RopeStatus::kOk; }
};

// The straight rope that leaves `from` and arrives at `to`, each wrapped in its own sense: opposite
// senses give a crossed span, D^2 = L^2 - (r1 + r2)^2 (thesis App. A.2), equal senses an open one,
// D^2 = L^2 - (r1 - r2)^2. Fails with kNoTangent, naming both pulleys, when L is shorter than
// r1 + r2 (crossed) or |r1 - r2| (open). Never throws. `from` and `to` set span.from/to.
RopeTangent TangentSpan(const RopePulley& from, const RopePulley& to, int from_index = 0,
                        int to_index = 1);

// The whole loop for given slider pin radii (r_s of rib k: p1_radius - thesis p3.x), world xy, mm.
struct RopeState {
  RopeStatus status = RopeStatus::kOk;
  std::string detail;  // for a failure: the pulleys at fault and the numbers
  // loop order, counter-clockwise seen from +z: S0, F0, S1, F1, ..., S(n-1), F(n-1); span i runs
  // from pulley i to pulley i + 1 (mod 2n), so span 2k is Sk -> Fk and span 2k + 1 is Fk -> S(k+1)
  std::vector<RopePulley> pulleys;
  std::vector<RopeSpan> spans;
  std::vector<double> wrap_rad;        // per pulley: the arc the rope lies on, in [0, 2 pi)
  double free_length_mm = 0;           // sum of the spans' D
  double wrap_length_mm = 0;           // sum of radius * wrap over every pulley, drum included
  double loop_length_mm = 0;           // free + wrap: the rope that lies outside the drum's store
  // d(loop_length) / d(r_s of rib k), analytic (virtual work: the gradient of the length with
  // respect to a pulley's centre is t_in - t_out), dimensionless; negative when winding in pulls
  // the slider outward
  std::vector<double> dlength_dslider;
  // d(loop_length) / d(r_s) when all sliders move together (the sum of dlength_dslider)
  double speed_ratio = 0;
  bool ok() const { return status == RopeStatus::kOk; }
};

// Solves the loop: each span's tangent, each pulley's wrap, the totals and their derivatives.
// slider_radii_mm must hold layout.ribs finite values. Never throws: a bad layout, a missing
// tangent, two pulleys that overlap or a slider pulley on the wrong side is a status with a
// message naming the pulleys; the lengths are then not valid (but never NaN).
RopeState RopeAt(const RopeLayout& layout, const std::vector<double>& slider_radii_mm);
// the same, every slider at one radius
RopeState RopeAt(const RopeLayout& layout, double slider_radius_mm);

struct RopeTakeUp {
  RopeStatus status = RopeStatus::kOk;
  std::string detail;
  double take_up_mm = 0;      // rope the drum winds in: loop length at `from` minus at `to`
  double drum_angle_rad = 0;  // take_up / drum radius
  bool ok() const { return status == RopeStatus::kOk; }
};

// The rope the motor must wind to move the sliders from `from` to `to` (e.g. stowed to deployed),
// thesis §3.5 ("winding the rope ... the parabolic ribs are deployed"). Fails as RopeAt does, at
// either end, the detail saying which.
RopeTakeUp TakeUp(const RopeLayout& layout, const std::vector<double>& from_radii_mm,
                  const std::vector<double>& to_radii_mm);

// The rope's speed for given slider speeds, mm/s: dL/dt = sum_k dL/dr_k * r_dot_k. The rope is
// wound in at -dL/dt. `state` must be ok and slider_rates_mm_s hold one value a rib.
double LoopLengthRate(const RopeState& state, const std::vector<double>& slider_rates_mm_s);

// The slider pin's distance from the antenna's axis for a six-bar pose: r_s = p1_radius - p3.x
// (the thesis's +x points toward the axis, docs/frames.md). The slider's speed is then x_dot.
inline double SliderPinRadius(const SixBarPose& pose, double p1_radius_mm) {
  return p1_radius_mm - pose.p3_mm.x();
}

}  // namespace unfurl
