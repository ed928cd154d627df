// Statics by virtual work against the derivative of the rib's potential energy, computed apart.
#include "mechanism/six_bar_statics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

// potential energy of the rib's centre of mass, N mm, as a function of theta1 (positions only)
double Potential(const SixBarGeometry& g, double theta1, const RibLoad& load) {
  const SixBarPose p = SolveSixBar(g, theta1).pose;
  const double y = p.p6_mm.y() + load.cg_distance_mm * std::sin(p.rocker_rad + load.cg_angle_rad);
  return load.mass_kg * load.g_m_s2 * y;
}

TEST(SixBarStaticsTest, CrankTorqueIsTheSlopeOfThePotential) {
  const SixBarGeometry g;
  RibLoad load;
  load.cg_angle_rad = -0.05;
  const double h = 1e-6;
  for (double theta1 : {0.0, 0.3, 0.7, 1.0, 1.25}) {
    const SixBarStatics s = SolveStatics(g, theta1, load);
    // holding quasi-statically, the crank supplies dV/dtheta1
    const double dV = (Potential(g, theta1 + h, load) - Potential(g, theta1 - h, load)) / (2 * h);
    EXPECT_NEAR(s.crank_torque_Nmm, dV, 1e-4 * std::max(1.0, std::abs(dV))) << theta1;
  }
}

TEST(SixBarStaticsTest, SliderForceDoesTheSameWorkAsTheCrank) {
  const SixBarGeometry g;
  const RibLoad load;
  for (double theta1 : {0.3, 0.7, 1.25}) {
    const SixBarStatics s = SolveStatics(g, theta1, load);
    ASSERT_TRUE(s.slider_force_finite);
    const double p3x_per_theta1 = SolveSixBarMotion(g, theta1, 1.0, 0.0).rates.v_p3.x();
    EXPECT_NEAR(s.slider_force_N * p3x_per_theta1, s.crank_torque_Nmm, 1e-9 * std::abs(s.crank_torque_Nmm));
  }
  // at the dead centre the slider cannot hold the crank: no finite force
  EXPECT_FALSE(SolveStatics(g, 0.0, load).slider_force_finite);
}

TEST(SixBarStaticsTest, DeployedRibMomentIsItsWeightTimesItsArm) {
  // deployed, the rib points 0.57 deg above the radial line: M = m g R cos(0.57 deg)
  const SixBarStatics s = SolveStatics(SixBarGeometry{}, 72.0 * M_PI / 180.0, RibLoad{});
  EXPECT_NEAR(s.rib_moment_Nmm, 0.4 * 9.81 * 612.3 * std::cos(0.5715 * M_PI / 180.0), 0.01);
  RibLoad weightless;
  weightless.gravity = false;
  const SixBarStatics zero = SolveStatics(SixBarGeometry{}, 1.0, weightless);
  EXPECT_EQ(zero.rib_moment_Nmm, 0.0);
  EXPECT_EQ(zero.crank_torque_Nmm, 0.0);
}

}  // namespace
}  // namespace unfurl
