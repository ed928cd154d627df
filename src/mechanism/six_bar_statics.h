// Statics of the six-bar by virtual work (thesis §3.6): the torque at the crank and the pull on the
// slider that hold a rib against gravity, from the closed form's velocity ratios.
#pragma once

#include "mechanism/six_bar.h"

namespace unfurl {

// The rib as a point mass on the rocker, in the thesis frame (+y up, the antenna's axis vertical on
// the bench; gravity along -y). `gravity` off is the zero-g fixture of §3.5, or orbit.
struct RibLoad {
  bool gravity = true;
  double mass_kg = 0.4;           // §3.5: 3.2 kg of counterweight "similar to weight of 8 ribs"
  double cg_distance_mm = 612.3;  // §3.6: L7 + L8 = 612.3 mm from the hinge p6
  double cg_angle_rad = 0.0;      // the centre of mass's direction from the rocker line p6 -> p5
  double g_m_s2 = 9.81;
};

struct SixBarStatics {
  double rib_moment_Nmm = 0;     // gravity's moment on the rib about p6, counter-clockwise positive
  double crank_torque_Nmm = 0;   // torque at p1 on the bell crank that holds the rib, ccw positive
  double slider_force_N = 0;     // force on the slider along +x (toward the axis) that holds it
  bool slider_force_finite = false;  // false at a slider-crank dead centre, where x' = 0
};

// Virtual work: tau_1 dtheta1 + M dtheta0 = 0 and F_x dx_p3 + M dtheta0 = 0, with the ratios of the
// closed form at theta1 (rad). Precondition: SolveSixBarMotion(geometry, theta1, 1, 0).ok().
SixBarStatics SolveStatics(const SixBarGeometry& geometry, double theta1_rad, const RibLoad& load);

}  // namespace unfurl
