// Placement of the six-bar in the hub: the rib hinge nearer the axis, ribs swinging from axial to radial.
#include "mechanism/antenna_layout.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double Radius(const Eigen::Vector3d& p) { return std::hypot(p.x(), p.y()); }

TEST(AntennaLayoutTest, RibHingeSitsNearerTheAxisAndAboveTheCrankPivot) {
  const BayLayout layout;
  const SixBarSolution s = SolveSixBar(SixBarGeometry{}, 0.0);
  ASSERT_TRUE(s.ok());
  const std::vector<RibBodyPoses> ribs = PlaceSixBars(s.pose, layout);
  ASSERT_EQ(ribs.size(), 8u);
  for (const RibBodyPoses& X : ribs) {
    const Eigen::Vector3d p_W1 = X[static_cast<int>(BodyId::kBellCrank)].translation();
    const Eigen::Vector3d p_W6 = X[static_cast<int>(BodyId::kRocker)].translation();
    EXPECT_NEAR(Radius(p_W1), 270.0, 1e-9);
    EXPECT_NEAR(p_W1.z(), 50.0, 1e-9);
    EXPECT_NEAR(Radius(p_W6), 70.0, 1e-9);
    EXPECT_NEAR(p_W6.z(), 250.0, 1e-9);
  }
}

TEST(AntennaLayoutTest, RockerSwingsFromAxialToRadialOutward) {
  const BayLayout layout;
  for (double theta1_deg : {0.0, 72.0}) {
    const SixBarSolution s = SolveSixBar(SixBarGeometry{}, theta1_deg * kDeg);
    ASSERT_TRUE(s.ok());
    const Eigen::Isometry3d& X_WR = PlaceSixBars(s.pose, layout)[3][static_cast<int>(BodyId::kRocker)];
    const Eigen::Vector3d x_W = X_WR.linear().col(0);
    const Eigen::Vector3d e_r = X_WR.translation().normalized();
    const double radial = x_W.head<2>().dot(e_r.head<2>().normalized());
    if (theta1_deg == 0.0) {
      // stowed: 103.3 deg in the thesis frame is 13.3 deg outward of vertical
      EXPECT_NEAR(std::asin(radial) / kDeg, 13.317, 1e-3);
      EXPECT_GT(x_W.z(), 0.97);
    } else {
      // deployed: 0.57 deg above the radial line, pointing out
      EXPECT_NEAR(radial, 1.0, 1e-4);
      EXPECT_NEAR(std::asin(x_W.z()) / kDeg, 0.5715, 1e-3);
    }
  }
}

TEST(AntennaLayoutTest, BaysAreEvenlySpacedAndRightHanded) {
  BayLayout layout;
  layout.azimuth0_rad = 22.5 * kDeg;
  for (int k = 0; k < layout.ribs; ++k) {
    const Eigen::Isometry3d X = BayFrame(layout, k);
    const double azimuth = std::atan2(X.translation().y(), X.translation().x());
    EXPECT_NEAR(std::remainder(azimuth - (22.5 + 45.0 * k) * kDeg, 2 * M_PI), 0.0, 1e-12);
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(AntennaLayoutTest, BodyNamesRoundTrip) {
  for (int b = 0; b < kBodyCount; ++b) {
    EXPECT_EQ(static_cast<int>(*BodyFromName(BodyNames()[b])), b);
  }
  EXPECT_FALSE(BodyFromName("rib").has_value());
}

}  // namespace
}  // namespace unfurl
