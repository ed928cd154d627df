// The rope-pulley base against hand-worked spans, an independent closed form of the symmetric loop
// (thesis App. A.2 corrected), central differences, and every failure's message.
#include "mechanism/rope_pulley.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mechanism/six_bar.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kP1RadiusMm = 270;  // BayLayout's default, docs/frames.md

RopePulley MakePulley(PulleyKind kind, double x_mm, double radius_mm, WrapSense sense) {
  RopePulley pulley;
  pulley.kind = kind;
  pulley.p_WC_mm = Eigen::Vector2d(x_mm, 0);
  pulley.radius_mm = radius_mm;
  pulley.sense = sense;
  return pulley;
}

// the symmetric loop worked independently of RopeAt: the thesis's per-bay length with its typos
// corrected, 2 {D + (r1 + r2) alpha + r1 theta1} per bay (docs/rope-pulley.md), where the triangle
// origin - slider pulley - fixed pulley gives L by the law of cosines, epsilon (the angle at the
// slider pulley) by the law of cosines again, delta = asin((r1 + r2) / L) the crossed tangent's
// tilt and alpha = epsilon + delta - 90 deg half the slider pulley's wrap
struct ClosedForm {
  double L_mm, D_mm, alpha_rad, loop_mm, dlength_dslider;
};

ClosedForm SymmetricLoop(const RopeLayout& layout, double r_s_mm) {
  const double theta1 = kPi / layout.ribs;
  const double R_f = layout.fixed_radius_mm, r1 = layout.fixed_pulley_radius_mm;
  const double r2 = layout.slider_pulley_radius_mm;
  const double r = r_s_mm + layout.slider_pulley_offset_mm;
  ClosedForm f;
  f.L_mm = std::sqrt(R_f * R_f + r * r - 2 * R_f * r * std::cos(theta1));
  f.D_mm = std::sqrt(f.L_mm * f.L_mm - (r1 + r2) * (r1 + r2));
  const double epsilon = std::acos((r * r + f.L_mm * f.L_mm - R_f * R_f) / (2 * r * f.L_mm));
  const double delta = std::asin((r1 + r2) / f.L_mm);
  f.alpha_rad = epsilon + delta - kPi / 2;
  f.loop_mm = layout.ribs * 2 * (f.D_mm + (r1 + r2) * f.alpha_rad + r1 * theta1);
  // the rope pulls the slider pulley along both spans, each at 90 deg - alpha from its radial line
  f.dlength_dslider = -2 * std::sin(f.alpha_rad);
  return f;
}

double StowedRadius() { return kP1RadiusMm - SolveSixBar(SixBarGeometry{}, 0.0).pose.p3_mm.x(); }
double DeployedRadius() {
  return kP1RadiusMm - SolveSixBar(SixBarGeometry{}, 72 * kDeg).pose.p3_mm.x();
}

TEST(RopePulleyTest, SingleSpanMatchesHandCalculation) {
  // radii 10 and 20, centres 100 apart: crossed D = sqrt(100^2 - 30^2) = 95.3939,
  // open D = sqrt(100^2 - 10^2) = 99.4987
  const RopePulley a = MakePulley(PulleyKind::kFixed, 0, 10, WrapSense::kCounterClockwise);
  const RopePulley crossed_b = MakePulley(PulleyKind::kSlider, 100, 20, WrapSense::kClockwise);
  const RopePulley open_b = MakePulley(PulleyKind::kSlider, 100, 20, WrapSense::kCounterClockwise);

  const RopeTangent crossed = TangentSpan(a, crossed_b);
  ASSERT_TRUE(crossed.ok()) << crossed.detail;
  EXPECT_NEAR(crossed.span.free_length_mm, 95.393920, 1e-6);
  EXPECT_NEAR(crossed.span.centre_distance_mm, 100.0, 1e-12);
  // k = -20 - 10 = -30: t = (D, 30) / 100 = (0.953939, 0.3); n = (-0.3, 0.953939);
  // the rope leaves a at c - r n = (3, -9.53939) and reaches b at c + r n = (94, 19.07878)
  EXPECT_NEAR(crossed.span.direction.x(), 0.953939, 1e-6);
  EXPECT_NEAR(crossed.span.direction.y(), 0.3, 1e-12);
  EXPECT_NEAR(crossed.span.p_W_leave_mm.x(), 3.0, 1e-9);
  EXPECT_NEAR(crossed.span.p_W_leave_mm.y(), -9.539392, 1e-6);
  EXPECT_NEAR(crossed.span.p_W_arrive_mm.x(), 94.0, 1e-9);
  EXPECT_NEAR(crossed.span.p_W_arrive_mm.y(), 19.078784, 1e-6);

  const RopeTangent open = TangentSpan(a, open_b);
  ASSERT_TRUE(open.ok()) << open.detail;
  EXPECT_NEAR(open.span.free_length_mm, 99.498744, 1e-6);

  // both: the span touches each circle at a right angle, and runs D along its direction
  for (const RopeTangent* tangent : {&crossed, &open}) {
    const RopeSpan& s = tangent->span;
    const RopePulley& b = tangent == &crossed ? crossed_b : open_b;
    EXPECT_NEAR((s.p_W_leave_mm - a.p_WC_mm).norm(), a.radius_mm, 1e-9);
    EXPECT_NEAR((s.p_W_arrive_mm - b.p_WC_mm).norm(), b.radius_mm, 1e-9);
    EXPECT_NEAR((s.p_W_leave_mm - a.p_WC_mm).dot(s.direction), 0.0, 1e-9);
    EXPECT_NEAR((s.p_W_arrive_mm - b.p_WC_mm).dot(s.direction), 0.0, 1e-9);
    EXPECT_NEAR((s.p_W_arrive_mm - s.p_W_leave_mm - s.free_length_mm * s.direction).norm(), 0.0,
                1e-9);
  }
}

TEST(RopePulleyTest, MissingTangentNamesThePulleys) {
  RopePulley a = MakePulley(PulleyKind::kFixed, 0, 10, WrapSense::kCounterClockwise);
  a.index = 2;
  RopePulley b = MakePulley(PulleyKind::kSlider, 25, 20, WrapSense::kClockwise);
  b.index = 3;
  const RopeTangent crossed = TangentSpan(a, b);
  EXPECT_EQ(crossed.status, RopeStatus::kNoTangent);
  EXPECT_EQ(crossed.detail,
            "no crossed rope tangent from fixed pulley F2 to slider pulley S3: centre distance "
            "25.000 mm < r1 + r2 = 30.000 mm (the pulleys overlap)");

  b.p_WC_mm.x() = 5;
  b.sense = WrapSense::kCounterClockwise;
  const RopeTangent open = TangentSpan(a, b);
  EXPECT_EQ(open.status, RopeStatus::kNoTangent);
  EXPECT_EQ(open.detail,
            "no open rope tangent from fixed pulley F2 to slider pulley S3: centre distance "
            "5.000 mm < |r1 - r2| = 10.000 mm (one pulley lies inside the other)");
  EXPECT_TRUE(std::isfinite(open.span.free_length_mm));
}

TEST(RopePulleyTest, EqualSlidersGiveEqualSpans) {
  const RopeLayout layout;
  const RopeState state = RopeAt(layout, 175.0);
  ASSERT_TRUE(state.ok()) << state.detail;
  ASSERT_EQ(state.spans.size(), 16u);
  ASSERT_EQ(state.pulleys.size(), 16u);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(state.spans[i].free_length_mm, state.spans[0].free_length_mm, 1e-9) << i;
    EXPECT_NEAR(state.wrap_rad[i], state.wrap_rad[i % 2], 1e-9) << i;
  }
  for (int rib = 0; rib < 8; ++rib) {
    EXPECT_NEAR(state.dlength_dslider[rib], state.dlength_dslider[0], 1e-12) << rib;
  }
  // the loop turns once: each fixed pulley turns the rope one bay pitch more than a slider pulley
  EXPECT_NEAR(state.wrap_rad[1] - state.wrap_rad[0], 45 * kDeg, 1e-12);
  EXPECT_EQ(PulleyName(state.pulleys[1]), "motor drum F0");
  EXPECT_EQ(PulleyName(state.pulleys[3]), "fixed pulley F1");
  EXPECT_EQ(PulleyName(state.pulleys[4]), "slider pulley S2");
}

TEST(RopePulleyTest, TotalIsTheSumOfTheParts) {
  const RopeLayout layout;
  std::vector<double> radii;
  for (int rib = 0; rib < 8; ++rib) radii.push_back(140 + 9 * rib);
  const RopeState state = RopeAt(layout, radii);
  ASSERT_TRUE(state.ok()) << state.detail;
  double free_mm = 0, wrap_mm = 0, turn_rad = 0;
  for (std::size_t i = 0; i < state.pulleys.size(); ++i) {
    const RopePulley& p = state.pulleys[i];
    free_mm += state.spans[i].free_length_mm;
    wrap_mm += p.radius_mm * state.wrap_rad[i];
    turn_rad += (p.sense == WrapSense::kCounterClockwise ? 1 : -1) * state.wrap_rad[i];
    // the arc runs from where the arriving span touches the pulley to where the leaving one does
    const Eigen::Vector2d arrive = state.spans[(i + 15) % 16].p_W_arrive_mm - p.p_WC_mm;
    const Eigen::Vector2d leave = state.spans[i].p_W_leave_mm - p.p_WC_mm;
    double arc = std::atan2(arrive.x() * leave.y() - arrive.y() * leave.x(), arrive.dot(leave));
    if (p.sense == WrapSense::kClockwise) arc = -arc;
    if (arc < 0) arc += 2 * kPi;
    EXPECT_NEAR(arc, state.wrap_rad[i], 1e-9) << PulleyName(p);
  }
  EXPECT_NEAR(state.free_length_mm, free_mm, 1e-9);
  EXPECT_NEAR(state.wrap_length_mm, wrap_mm, 1e-9);
  EXPECT_NEAR(state.loop_length_mm, free_mm + wrap_mm, 1e-9);
  // a simple counter-clockwise loop turns by exactly one revolution
  EXPECT_NEAR(turn_rad, 2 * kPi, 1e-9);
}

TEST(RopePulleyTest, SymmetricLoopMatchesTheCorrectedThesisFormula) {
  const RopeLayout layout;
  for (double r_s : {140.0, 160.0, 175.0, 190.0, 210.9155}) {
    const RopeState state = RopeAt(layout, r_s);
    ASSERT_TRUE(state.ok()) << state.detail;
    const ClosedForm f = SymmetricLoop(layout, r_s);
    EXPECT_NEAR(state.spans[0].centre_distance_mm, f.L_mm, 1e-9) << r_s;
    EXPECT_NEAR(state.spans[0].free_length_mm, f.D_mm, 1e-9) << r_s;
    EXPECT_NEAR(state.wrap_rad[0], 2 * f.alpha_rad, 1e-9) << r_s;
    EXPECT_NEAR(state.wrap_rad[1], 2 * (f.alpha_rad + kPi / 8), 1e-9) << r_s;
    EXPECT_NEAR(state.loop_length_mm, f.loop_mm, 1e-9) << r_s;
    EXPECT_NEAR(state.dlength_dslider[0], f.dlength_dslider, 1e-12) << r_s;
  }
}

TEST(RopePulleyTest, AnalyticDerivativeMatchesCentralDifferences) {
  const RopeLayout layout;
  std::vector<double> radii;
  for (int rib = 0; rib < 8; ++rib) radii.push_back(143 + 8.5 * rib);
  const RopeState state = RopeAt(layout, radii);
  ASSERT_TRUE(state.ok()) << state.detail;
  const double h = 1e-4;
  for (int rib = 0; rib < 8; ++rib) {
    std::vector<double> plus = radii, minus = radii;
    plus[rib] += h;
    minus[rib] -= h;
    const double numeric =
        (RopeAt(layout, plus).loop_length_mm - RopeAt(layout, minus).loop_length_mm) / (2 * h);
    EXPECT_NEAR(state.dlength_dslider[rib], numeric, 1e-7) << rib;
  }

  // the motor's rope speed for the sliders' speeds equals the loop length's rate of change
  std::vector<double> rates, plus, minus;
  for (int rib = 0; rib < 8; ++rib) {
    rates.push_back(10 + rib);
    plus.push_back(radii[rib] + h * rates[rib]);
    minus.push_back(radii[rib] - h * rates[rib]);
  }
  const double numeric_rate =
      (RopeAt(layout, plus).loop_length_mm - RopeAt(layout, minus).loop_length_mm) / (2 * h);
  EXPECT_NEAR(LoopLengthRate(state, rates), numeric_rate, 1e-5);
}

TEST(RopePulleyTest, WindingInPullsEverySliderOutward) {
  // over the whole deployment the loop shortens as the sliders move out (dL/dr_s < 0)
  const RopeLayout layout;
  for (int i = 0; i <= 72; ++i) {
    const double r_s = kP1RadiusMm - SolveSixBar(SixBarGeometry{}, i * kDeg).pose.p3_mm.x();
    const RopeState state = RopeAt(layout, r_s);
    ASSERT_TRUE(state.ok()) << state.detail;
    EXPECT_LT(state.speed_ratio, 0.0) << i;
  }
}

TEST(RopePulleyTest, NoSpanPassesThroughAnotherPulley) {
  // RopeAt does not check this; docs/rope-pulley.md says the defaults never need it
  const RopeLayout layout;
  for (int i = 0; i <= 72; ++i) {
    const SixBarPose pose = SolveSixBar(SixBarGeometry{}, i * kDeg).pose;
    const RopeState state = RopeAt(layout, SliderPinRadius(pose, kP1RadiusMm));
    ASSERT_TRUE(state.ok()) << state.detail;
    for (const RopeSpan& span : state.spans) {
      for (int j = 0; j < static_cast<int>(state.pulleys.size()); ++j) {
        if (j == span.from || j == span.to) continue;
        const RopePulley& p = state.pulleys[j];
        const Eigen::Vector2d v = p.p_WC_mm - span.p_W_leave_mm;
        const double along = std::clamp(v.dot(span.direction), 0.0, span.free_length_mm);
        const double gap = (v - along * span.direction).norm() - p.radius_mm;
        EXPECT_GT(gap, 1.0) << PulleyName(p) << " at theta1 = " << i << " deg";
      }
    }
  }
}

TEST(RopePulleyTest, TakeUpForTheThesisDeployment) {
  const RopeLayout layout;
  const double stowed = StowedRadius(), deployed = DeployedRadius();
  EXPECT_NEAR(stowed, 140.0, 1e-9);
  EXPECT_NEAR(deployed, 210.9156, 1e-4);
  const RopeTakeUp take_up =
      TakeUp(layout, std::vector<double>(8, stowed), std::vector<double>(8, deployed));
  ASSERT_TRUE(take_up.ok()) << take_up.detail;
  EXPECT_GT(take_up.take_up_mm, 0.0);
  const double expected =
      SymmetricLoop(layout, stowed).loop_mm - SymmetricLoop(layout, deployed).loop_mm;
  EXPECT_NEAR(take_up.take_up_mm, expected, 1e-9);
  EXPECT_NEAR(take_up.drum_angle_rad, expected / 30.0, 1e-9);
  // the numbers quoted in docs/rope-pulley.md
  EXPECT_NEAR(take_up.take_up_mm, 825.161, 1e-3);
  const RopeState at_stowed = RopeAt(layout, stowed), at_deployed = RopeAt(layout, deployed);
  EXPECT_NEAR(at_stowed.spans[0].free_length_mm, 110.844, 1e-3);
  EXPECT_NEAR(at_deployed.spans[0].free_length_mm, 80.438, 1e-3);
  EXPECT_NEAR(at_stowed.loop_length_mm, 2635.558, 1e-3);
  EXPECT_NEAR(at_deployed.loop_length_mm, 1810.397, 1e-3);
  EXPECT_NEAR(at_stowed.speed_ratio, -13.8982, 1e-4);
  EXPECT_NEAR(at_deployed.speed_ratio, -7.9956, 1e-4);
  // R_f = 234.3 mm is chosen so that the slider pulleys' wrap is the thesis's 60 deg when deployed
  EXPECT_NEAR(at_stowed.wrap_rad[0] / kDeg, 120.601, 1e-3);
  EXPECT_NEAR(at_deployed.wrap_rad[0] / kDeg, 59.964, 1e-3);
}

TEST(RopePulleyTest, BadLayoutsAreValuesWithMessages) {
  RopeLayout layout;
  RopeState state = RopeAt(layout, std::vector<double>(7, 150.0));
  EXPECT_EQ(state.status, RopeStatus::kBadLayout);
  EXPECT_EQ(state.detail, "rope layout: 7 slider radii given for 8 ribs");

  layout.fixed_pulley_radius_mm = 0;
  state = RopeAt(layout, 150.0);
  EXPECT_EQ(state.status, RopeStatus::kBadLayout);
  EXPECT_EQ(state.detail, "rope layout: fixed_pulley_radius_mm = 0 must be positive");

  layout = RopeLayout{};
  layout.drum_station = 8;
  EXPECT_EQ(RopeAt(layout, 150.0).detail,
            "rope layout: drum_station = 8 must name a fixed station 0 .. 7");

  layout = RopeLayout{};
  std::vector<double> radii(8, 150.0);
  radii[3] = std::nan("");
  state = RopeAt(layout, radii);
  EXPECT_EQ(state.status, RopeStatus::kBadLayout);
  EXPECT_EQ(state.detail, "slider pulley S3: centre at radius nan mm (slider pin at nan mm); it "
                          "must be finite and outward of the axis");
  EXPECT_TRUE(std::isfinite(state.loop_length_mm));
}

TEST(RopePulleyTest, OverlappingPulleysAreNamed) {
  // sliders 15 mm from the axis: neighbouring slider pulleys 2 * 15 sin(22.5 deg) = 11.481 mm apart
  const RopeState state = RopeAt(RopeLayout{}, 15.0);
  EXPECT_EQ(state.status, RopeStatus::kPulleysOverlap);
  EXPECT_EQ(state.detail, "slider pulley S0 and slider pulley S1 overlap: centre distance "
                          "11.481 mm < sum of radii 20.000 mm");
}

TEST(RopePulleyTest, ConsecutivePulleysTooCloseHaveNoTangent) {
  // a fixed station 2.25 deg after rib 0: at r_s = 230 the drum's centre is
  // sqrt(230^2 + 234.3^2 - 2 * 230 * 234.3 cos(2.25 deg)) = 10.079 mm from S0's
  RopeLayout layout;
  layout.fixed_azimuth_fraction = 0.05;
  const RopeState state = RopeAt(layout, 230.0);
  EXPECT_EQ(state.status, RopeStatus::kNoTangent);
  EXPECT_EQ(state.detail, "no crossed rope tangent from slider pulley S0 to motor drum F0: centre "
                          "distance 10.079 mm < r1 + r2 = 40.000 mm (the pulleys overlap)");
}

TEST(RopePulleyTest, SliderBeyondTheChordIsOnTheWrongSide) {
  // the fixed pulleys' chord crosses rib 0's line at 234.3 cos(22.5 deg) = 216.465 mm
  const RopeState state = RopeAt(RopeLayout{}, 220.0);
  EXPECT_EQ(state.status, RopeStatus::kWrongSide);
  EXPECT_EQ(state.detail, "slider pulley S0 lies outside the line between fixed pulley F7 and "
                          "motor drum F0 (its centre at radius 220.000 mm, the line at "
                          "216.465 mm): the rope would pull the slider inward");

  const RopeTakeUp take_up =
      TakeUp(RopeLayout{}, std::vector<double>(8, 140.0), std::vector<double>(8, 220.0));
  EXPECT_EQ(take_up.status, RopeStatus::kWrongSide);
  EXPECT_EQ(take_up.detail.rfind("rope at the end of the move: slider pulley S0 lies outside", 0),
            0u);
  EXPECT_TRUE(std::isfinite(take_up.take_up_mm));
}

}  // namespace
}  // namespace unfurl
