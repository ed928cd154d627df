// Holding torques and forces of the six-bar under a rib's weight, by virtual work.
#include "mechanism/six_bar_statics.h"

#include <cmath>

namespace unfurl {

SixBarStatics SolveStatics(const SixBarGeometry& geometry, double theta1_rad, const RibLoad& load) {
  SixBarStatics statics;
  // velocity ratios at unit crank speed: theta0' = dtheta0/dtheta1 and p3x' = d(p3.x)/dtheta1
  const SixBarSolution unit = SolveSixBarMotion(geometry, theta1_rad, 1.0, 0.0);
  const double theta0_per_theta1 = unit.rates.theta0_dot;
  const double p3x_per_theta1 = unit.rates.v_p3.x();

  // gravity's moment about p6: r x F with r the centre of mass from p6 and F = (0, -m g)
  if (load.gravity) {
    const double angle = unit.pose.rocker_rad + load.cg_angle_rad;
    statics.rib_moment_Nmm = -load.mass_kg * load.g_m_s2 * load.cg_distance_mm * std::cos(angle);
  }
  // the actuator's virtual work cancels gravity's: tau dtheta1 = -M dtheta0
  statics.crank_torque_Nmm = -statics.rib_moment_Nmm * theta0_per_theta1;
  // likewise a force on the slider along +x: F dp3x = -M dtheta0
  statics.slider_force_finite = std::abs(p3x_per_theta1) > 1e-9 * geometry.L0_mm;
  if (statics.slider_force_finite) {
    statics.slider_force_N = -statics.rib_moment_Nmm * theta0_per_theta1 / p3x_per_theta1;
  }
  return statics;
}

}  // namespace unfurl
