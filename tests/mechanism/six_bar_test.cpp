// Six-bar positions against values worked by hand from the thesis's geometry, and closure checks.
#include "mechanism/six_bar.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(SixBarTest, StowedMatchesHandCalculation) {
  // theta1 = 0: p2 = (60, 0); the rod lies on the slider line, p3 = (130, 0), x = 200 - 130 = 70.
  // p4 = 175 (cos 70, sin 70) = (59.8535, 164.4463); E = |p6 - p4| = 144.586;
  // a = (L5^2 - L4^2 + E^2) / 2E = -2.403; h = sqrt(L5^2 - a^2) = 149.981;
  // p5 = p6 + a u + h u_cw = (165.449, 345.966); theta0 = atan2(145.966, -34.551) = 103.317 deg.
  const SixBarSolution s = SolveSixBar(SixBarGeometry{}, 0.0);
  ASSERT_TRUE(s.ok()) << s.detail;
  EXPECT_NEAR(s.pose.p3_mm.x(), 130.0, 1e-9);
  EXPECT_NEAR(s.pose.x_mm, 70.0, 1e-9);
  EXPECT_NEAR(s.pose.p4_mm.x(), 59.8535, 1e-4);
  EXPECT_NEAR(s.pose.p4_mm.y(), 164.4463, 1e-4);
  EXPECT_NEAR(s.pose.p5_mm.x(), 165.449, 2e-3);
  EXPECT_NEAR(s.pose.p5_mm.y(), 345.966, 2e-3);
  EXPECT_NEAR(s.pose.rocker_rad / kDeg, 103.317, 2e-3);
  // App. A.3's theta0 = 2 pi - ((gamma - phi) + (alpha + beta)) = 360 - (25 + 30.765 + 90.918)
  EXPECT_NEAR(s.pose.theta0_rad / kDeg, 213.317, 2e-3);
}

TEST(SixBarTest, DeployedMatchesHandCalculation) {
  // t = 8 s: theta1 = 9 deg/s * 8 s = 72 deg; sin(theta2) = 60 sin 72 / 70 = 0.815191,
  // cos(theta2) = 0.579192, p3.x = 60 cos 72 + 70 cos(theta2) = 18.5410 + 40.5434 = 59.0844,
  // x = 200 - 59.0844 = 140.9156;
  // the rocker points almost radially outward: theta0 = 179.428 deg (DESIGN.md: "about 179").
  const SixBarSolution s = SolveSixBar(SixBarGeometry{}, 72.0 * kDeg);
  ASSERT_TRUE(s.ok()) << s.detail;
  EXPECT_NEAR(std::sin(s.pose.theta2_rad), 0.815191, 1e-6);
  EXPECT_NEAR(s.pose.p3_mm.x(), 59.0844, 1e-4);
  EXPECT_NEAR(s.pose.x_mm, 140.9156, 1e-4);
  EXPECT_NEAR(s.pose.rocker_rad / kDeg, 179.428, 1e-3);
  EXPECT_NEAR(s.pose.theta0_rad / kDeg, 289.428, 1e-3);
}

TEST(SixBarTest, LinkLengthsHoldOverTheWholeDrive) {
  const SixBarGeometry g;
  for (int i = 0; i <= 160; ++i) {
    const double theta1 = 72.0 * kDeg * i / 160.0;
    const SixBarSolution s = SolveSixBar(g, theta1);
    ASSERT_TRUE(s.ok()) << s.detail;
    const SixBarPose& p = s.pose;
    EXPECT_NEAR((p.p2_mm - p.p1_mm).norm(), g.L0_mm, 1e-9);
    EXPECT_NEAR((p.p3_mm - p.p2_mm).norm(), g.L2_mm, 1e-9);
    EXPECT_NEAR((p.p4_mm - p.p1_mm).norm(), g.L1_mm, 1e-9);
    EXPECT_NEAR((p.p5_mm - p.p4_mm).norm(), g.L4_mm, 1e-9);
    EXPECT_NEAR((p.p5_mm - p.p6_mm).norm(), g.L5_mm, 1e-9);
    EXPECT_NEAR((p.p6_mm - p.p1_mm).norm(), g.L6_mm(), 1e-9);
    EXPECT_NEAR(p.p3_mm.y(), 0.0, 1e-9);
    // the bell crank is one piece: its arms keep gamma between them
    const double arm = std::atan2(p.p4_mm.y(), p.p4_mm.x()) - std::atan2(p.p2_mm.y(), p.p2_mm.x());
    EXPECT_NEAR(arm, g.gamma_rad, 1e-9);
  }
}

TEST(SixBarTest, RockerTurnsCounterClockwiseAndSliderMovesOut) {
  double last_theta0 = 0, last_x = 0;
  for (int i = 0; i <= 40; ++i) {
    const SixBarSolution s = SolveSixBar(SixBarGeometry{}, 72.0 * kDeg * i / 40.0);
    ASSERT_TRUE(s.ok());
    if (i > 0) {
      EXPECT_GT(s.pose.rocker_rad, last_theta0);
      EXPECT_GT(s.pose.x_mm, last_x);
    }
    last_theta0 = s.pose.rocker_rad;
    last_x = s.pose.x_mm;
  }
}

TEST(SixBarTest, CrossedBranchMirrorsTheRockerAboutTheLineP6P4) {
  SixBarGeometry crossed;
  crossed.branch = AssemblyBranch::kCrossed;
  const SixBarSolution open = SolveSixBar(SixBarGeometry{}, 0.3);
  const SixBarSolution other = SolveSixBar(crossed, 0.3);
  ASSERT_TRUE(open.ok() && other.ok());
  EXPECT_GT((open.pose.p5_mm - other.pose.p5_mm).norm(), 100.0);
  EXPECT_NEAR((other.pose.p5_mm - other.pose.p4_mm).norm(), 210.0, 1e-9);
  EXPECT_NEAR((other.pose.p5_mm - other.pose.p6_mm).norm(), 150.0, 1e-9);
}

TEST(SixBarTest, SliderCrankThatCannotCloseIsAValueNamingTheJoints) {
  SixBarGeometry g;
  g.L2_mm = 50;  // shorter than L0 = 60: the rod cannot reach the slider line at theta1 = 90 deg
  const SixBarSolution s = SolveSixBar(g, 90.0 * kDeg);
  EXPECT_EQ(s.status, SixBarStatus::kSliderCrankOpen);
  EXPECT_EQ(s.detail,
            "slider-crank cannot close: L0 sin(theta1) = 60.000 mm exceeds L2 = 50.000 mm "
            "(joints p2, p3; theta1 = 90.000 deg)");
}

TEST(SixBarTest, FourBarThatCannotCloseIsAValueNamingTheJoints) {
  SixBarGeometry g;
  g.L4_mm = 30;  // with L5 = 150 the coupler-rocker pair spans [120, 180] mm; E = 144.6 at stowed
  g.L5_mm = 100;
  const SixBarSolution s = SolveSixBar(g, 0.0);
  EXPECT_EQ(s.status, SixBarStatus::kFourBarOpen);
  EXPECT_EQ(s.detail,
            "four-bar cannot close: |p6 - p4| = 144.586 mm is outside [|L4 - L5|, L4 + L5] = "
            "[70.000, 130.000] mm (joints p4, p5, p6)");
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// Analytic velocities and accelerations against central differences of the closed-form positions,
// at many angles, with a non-zero crank acceleration so every term of eq. (A.4) is exercised.
TEST(SixBarRatesTest, AgreeWithCentralDifferences) {
  const SixBarGeometry g;
  const double w = 0.157, alpha = 0.2;  // rad/s and rad/s^2
  const double h = 1e-4;               // s
  for (int i = 1; i < 40; ++i) {
    const double t = 0.2 * i;  // theta1(t) = 0.01 + w t + alpha t^2 / 2 stays inside [0, 76 deg)
    auto theta1_at = [&](double s) { return 0.01 + w * s + 0.5 * alpha * s * s * 0.1; };
    const double theta1_dot = w + alpha * 0.1 * t, theta1_ddot = alpha * 0.1;
    if (theta1_at(t + h) > 75.0 * kDeg) break;
    const SixBarSolution s = SolveSixBarMotion(g, theta1_at(t), theta1_dot, theta1_ddot);
    ASSERT_TRUE(s.ok()) << s.detail;
    const SixBarPose a = SolveSixBar(g, theta1_at(t - h)).pose;
    const SixBarPose b = SolveSixBar(g, theta1_at(t + h)).pose;
    const SixBarPose& m = s.pose;
    // first differences err by h^2/6 times the third derivative, which grows near the toggle at
    // 76 deg (about 1e-8 here); second differences also lose digits to round-off (1e-16 / h^2)
    EXPECT_NEAR(s.rates.x_dot_mm_s, (b.x_mm - a.x_mm) / (2 * h), 1e-6);
    EXPECT_NEAR(s.rates.x_ddot_mm_s2, (b.x_mm - 2 * m.x_mm + a.x_mm) / (h * h), 2e-3);
    EXPECT_NEAR(s.rates.theta0_dot, (b.theta0_rad - a.theta0_rad) / (2 * h), 1e-7);
    EXPECT_NEAR(s.rates.theta0_ddot, (b.theta0_rad - 2 * m.theta0_rad + a.theta0_rad) / (h * h), 2e-5);
    EXPECT_NEAR(s.rates.theta2_dot, (b.theta2_rad - a.theta2_rad) / (2 * h), 1e-7);
    EXPECT_NEAR(s.rates.coupler_dot, (b.coupler_rad - a.coupler_rad) / (2 * h), 1e-7);
    EXPECT_LT((s.rates.v_p5 - (b.p5_mm - a.p5_mm) / (2 * h)).norm(), 1e-5);
    EXPECT_LT((s.rates.a_p5 - (b.p5_mm - 2 * m.p5_mm + a.p5_mm) / (h * h)).norm(), 5e-3);
    EXPECT_LT((s.rates.v_p4 - (b.p4_mm - a.p4_mm) / (2 * h)).norm(), 1e-5);
    EXPECT_LT((s.rates.v_p3 - (b.p3_mm - a.p3_mm) / (2 * h)).norm(), 1e-5);
  }
}

TEST(SixBarRatesTest, ThesisEquationA3ForTheSliderVelocity) {
  // x_dot = L0 theta1_dot sin(theta1) {1 + L0 cos(theta1) / sqrt(L2^2 - L0^2 sin^2(theta1))}
  const SixBarGeometry g;
  const double w = 2 * M_PI / 40;
  for (double theta1 : {0.1, 0.5, 1.0, 1.25}) {
    const SixBarSolution s = SolveSixBarMotion(g, theta1, w, 0.0);
    ASSERT_TRUE(s.ok());
    const double k = 1 + 60 * std::cos(theta1) / std::sqrt(70 * 70 - 3600 * std::sin(theta1) * std::sin(theta1));
    EXPECT_NEAR(s.rates.x_dot_mm_s, 60 * w * std::sin(theta1) * k, 1e-10);
  }
}

TEST(SixBarRatesTest, SliderDriveInvertsTheCrankDrive) {
  const SixBarGeometry g;
  for (double theta1 : {0.2, 0.6, 1.1, 1.25}) {
    const SixBarSolution crank = SolveSixBarMotion(g, theta1, 0.3, -0.05);
    ASSERT_TRUE(crank.ok());
    const SixBarSolution slider =
        SolveSixBarFromSlider(g, crank.pose.x_mm, crank.rates.x_dot_mm_s, crank.rates.x_ddot_mm_s2);
    ASSERT_TRUE(slider.ok()) << slider.detail;
    EXPECT_NEAR(slider.pose.theta1_rad, theta1, 1e-9);
    EXPECT_NEAR(slider.rates.theta1_dot, 0.3, 1e-9);
    EXPECT_NEAR(slider.rates.theta1_ddot, -0.05, 1e-7);
    EXPECT_NEAR((slider.pose.p5_mm - crank.pose.p5_mm).norm(), 0.0, 1e-9);
  }
}

TEST(SixBarRatesTest, SliderDriveAtTheDeadCentreIsAValue) {
  const SixBarSolution s = SolveSixBarFromSlider(SixBarGeometry{}, 70.0, 5.0, 0.0);
  EXPECT_EQ(s.status, SixBarStatus::kDeadCentre);
  const SixBarSolution far = SolveSixBarFromSlider(SixBarGeometry{}, 200.0, 5.0, 0.0);
  EXPECT_EQ(far.status, SixBarStatus::kSliderCrankOpen);
  EXPECT_EQ(far.detail,
            "slider-crank cannot reach x = 200.000 mm: the slider pin must lie between 10.000 and "
            "130.000 mm from p1 (joints p1, p2, p3)");
}

TEST(SixBarRatesTest, ToggleIsAValueNotAnInfinity) {
  // A geometry whose toggle floating point reaches exactly, so that the toggle branch itself is
  // what runs (at the default geometry's toggle, theta1 = interval.hi_rad, rounding may land a hair
  // outside, kFourBarOpen, or inside, kOk with rates ~1e6): C4 = 0 puts p6 = (200, 0) on the slider
  // line, theta1 = -gamma puts p4 = L1 (1, 0) = (175, 0) exactly, so |p6 - p4| = 25 = |L4 - L5|
  // with L4 = 35, L5 = 10: a = -L5 exactly, h = 0, p5 = (210, 0), coupler and rocker both at 0,
  // folded in line. 25 is |p6 - p4|'s least value, so every theta1 near this one closes.
  SixBarGeometry g;
  g.C4_mm = 0;
  g.L4_mm = 35;
  g.L5_mm = 10;
  const SixBarSolution s = SolveSixBarMotion(g, -g.gamma_rad, 0.1, 0.0);
  ASSERT_EQ(s.status, SixBarStatus::kToggle) << s.detail;
  EXPECT_EQ(s.detail,
            "four-bar toggle at theta1 = -70.000 deg: coupler and rocker in line, rates are unbounded "
            "(joints p4, p5, p6)");
  // the pose is a value: the folded linkage, its transmission angle 0
  EXPECT_NEAR(s.pose.p5_mm.x(), 210.0, 1e-12);
  EXPECT_NEAR(s.pose.p5_mm.y(), 0.0, 1e-12);
  EXPECT_NEAR(s.pose.transmission_rad, 0.0, 1e-12);
  // and the rates are not infinities: left at zero, never computed
  EXPECT_EQ(s.rates.theta0_dot, 0.0);
  EXPECT_EQ(s.rates.coupler_dot, 0.0);
  // a little way from it the linkage moves, fast but finite
  const SixBarSolution near = SolveSixBarMotion(g, -g.gamma_rad + 0.05, 0.1, 0.0);
  ASSERT_TRUE(near.ok()) << near.detail;
  EXPECT_TRUE(std::isfinite(near.rates.theta0_dot));
  // the default geometry's toggle ends its feasible interval, and just inside it is an ordinary pose
  const Theta1Interval interval = FeasibleTheta1(SixBarGeometry{}, 0.0);
  EXPECT_TRUE(SolveSixBarMotion(SixBarGeometry{}, interval.hi_rad - 1e-3, 0.1, 0.0).ok());
}

TEST(SixBarRatesTest, RodPerpendicularToTheSliderIsAValue) {
  // L2 = L0 = 60 and theta1 = 90 deg: sin(theta2) = 1 exactly, the rod stands on the slider line
  // (cos(theta2) = 6e-17) and theta2's rate is unbounded. gamma = 0 keeps the four-bar closed there:
  // p4 = (0, 175), |p6 - p4| = 201.6 mm, inside [60, 360].
  SixBarGeometry g;
  g.L2_mm = 60;
  g.gamma_rad = 0;
  const SixBarSolution s = SolveSixBarMotion(g, 3.14159265358979323846 / 2, 0.1, 0.0);
  ASSERT_EQ(s.status, SixBarStatus::kToggle) << s.detail;
  EXPECT_EQ(s.detail,
            "slider-crank: the rod stands perpendicular to the slider line at theta1 = 90.000 deg; "
            "rates are unbounded (joints p2, p3)");
  EXPECT_NEAR(s.pose.p3_mm.x(), 0.0, 1e-9);
  EXPECT_EQ(s.rates.theta2_dot, 0.0);
}

TEST(SixBarIntervalTest, ClosedFormBoundsMatchTheCosineLaw) {
  // cos(theta3) = (L1^2 + L6^2 - (L4 + L5)^2) / (2 L1 L6) = -0.19168: theta3 = +-101.051 deg,
  // theta1 = theta3 + phi - gamma = theta3 - 25 deg; E >= |L4 - L5| = 60 always (L6 - L1 = 107.8)
  const Theta1Interval interval = FeasibleTheta1(SixBarGeometry{}, 0.0);
  ASSERT_TRUE(interval.exists);
  EXPECT_FALSE(interval.full_turn);
  EXPECT_NEAR(interval.hi_rad / kDeg, 76.051, 1e-3);
  EXPECT_NEAR(interval.lo_rad / kDeg, -126.051, 1e-3);
  EXPECT_EQ(interval.hi_limit.rfind("four-bar toggle: coupler and rocker stretched in line", 0), 0u);
  // just inside it closes, just outside it does not
  EXPECT_TRUE(SolveSixBar(SixBarGeometry{}, interval.hi_rad - 1e-7).ok());
  EXPECT_FALSE(SolveSixBar(SixBarGeometry{}, interval.hi_rad + 1e-7).ok());
  EXPECT_FALSE(SolveSixBar(SixBarGeometry{}, interval.lo_rad - 1e-7).ok());
}

TEST(SixBarIntervalTest, ShortRodLimitsTheSliderCrank) {
  SixBarGeometry g;
  g.L2_mm = 50;  // < L0 = 60: |sin(theta1)| <= 5/6, theta1 <= 56.443 deg
  const Theta1Interval interval = FeasibleTheta1(g, 0.0);
  ASSERT_TRUE(interval.exists);
  EXPECT_NEAR(interval.hi_rad / kDeg, std::asin(50.0 / 60.0) / kDeg, 1e-6);
  EXPECT_EQ(interval.hi_limit.rfind("slider-crank", 0), 0u);
}

TEST(SixBarIntervalTest, GrashofAndGrubler) {
  // thesis links: s + l = 150 + 282.84 > p + q = 175 + 210: no link turns fully
  const GrashofClass thesis = ClassifyFourBar(SixBarGeometry{});
  EXPECT_FALSE(thesis.grashof);
  EXPECT_EQ(thesis.name, "triple-rocker (non-Grashof)");
  EXPECT_NEAR(thesis.s_plus_l_mm, 432.843, 1e-3);
  SixBarGeometry crank_rocker;
  crank_rocker.L1_mm = 60;  // shortest, next to the ground: 60 + 282.8 < 210 + 150
  EXPECT_EQ(ClassifyFourBar(crank_rocker).name, "crank-rocker");
  EXPECT_TRUE(FeasibleTheta1(crank_rocker, 0.0).full_turn || crank_rocker.L2_mm < crank_rocker.L0_mm);
  EXPECT_EQ(GrublerCount{}.Mobility(), 1);
}

TEST(SixBarIntervalTest, SingularitiesOfTheThesisLinkage) {
  const std::vector<SixBarSingularity> found = FindSingularities(FeasibleTheta1(SixBarGeometry{}, 0.0));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].kind, "four-bar toggle");
  EXPECT_EQ(found[1].kind, "slider-crank dead centre");
  EXPECT_NEAR(found[1].theta1_rad, 0.0, 1e-12);
  EXPECT_EQ(found[2].kind, "four-bar toggle");
}

}  // namespace
}  // namespace unfurl
