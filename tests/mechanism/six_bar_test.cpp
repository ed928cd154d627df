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
  EXPECT_NEAR(s.pose.theta0_rad / kDeg, 103.317, 2e-3);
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
  EXPECT_NEAR(s.pose.theta0_rad / kDeg, 179.428, 1e-3);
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
      EXPECT_GT(s.pose.theta0_rad, last_theta0);
      EXPECT_GT(s.pose.x_mm, last_x);
    }
    last_theta0 = s.pose.theta0_rad;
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
