// Closed-form position solution of the thesis's six-bar (ch. 3, App. A.1, A.3): a slider-crank and a
// four-bar sharing one bell crank. Planar, in the thesis frame: p1 at the origin, slider on +x, +y up.
#pragma once

#include <Eigen/Core>
#include <string>

namespace unfurl {

enum class AssemblyBranch {
  kOpen,     // the thesis's: p5 on the clockwise side of the line p6 -> p4 (App. A.3's acos branch)
  kCrossed,  // the mirror assembly of the four-bar
};

// Link lengths (thesis Fig. 3.2), mm; gamma_rad is the angle between the bell crank's arms.
struct SixBarGeometry {
  double L0_mm = 60, L1_mm = 175, L2_mm = 70, L4_mm = 210, L5_mm = 150;
  double C1_mm = 70, C2_mm = 130, C4_mm = 200;
  double gamma_rad = 1.2217304763960306;  // 70 degrees
  AssemblyBranch branch = AssemblyBranch::kOpen;

  double C3_mm() const { return C1_mm + C2_mm; }
  // ground link of the four-bar, p1 to p6. The thesis prints L6 = sqrt(C1 + C3) (App. A.1);
  // its own MATLAB and the geometry give sqrt(C3^2 + C4^2) = 282.84 mm (docs/kinematics.md).
  double L6_mm() const;
};

// Every joint of the six-bar and its angles, thesis frame, mm and radians.
//   p1 bell crank pivot (ground)   p2 crank pin (L0 arm)   p3 slider pin
//   p4 four-bar crank pin (L1 arm) p5 coupler-rocker pin   p6 rocker pivot = rib hinge (ground)
//   p7 = (C3, 0): foot of p6 on the slider's line, from which the thesis measures x
struct SixBarPose {
  Eigen::Vector2d p1_mm, p2_mm, p3_mm, p4_mm, p5_mm, p6_mm, p7_mm;
  double theta1_rad = 0;  // the L0 arm's angle from +x (the drive)
  double theta2_rad = 0;  // the connecting rod's angle below the slider line, asin(L0 sin(theta1) / L2)
  double theta3_rad = 0;  // the L1 arm's angle from the ground link p1 p6: theta1 + gamma - phi
  double theta0_rad = 0;  // the rocker's (and rib's) angle from +x, in [0, 2 pi)
  double x_mm = 0;        // slider position from p7, thesis eq. (3.1): C3 - p3.x
  double transmission_rad = 0;  // angle between coupler and rocker at p5
};

enum class SixBarStatus {
  kOk,
  kSliderCrankOpen,  // |L0 sin(theta1)| > L2: the connecting rod cannot reach the slider's line
  kFourBarOpen,      // |p6 - p4| outside [|L4 - L5|, L4 + L5]: coupler and rocker cannot meet
};

// A solve's outcome as a value: the caller turns a failure into an error naming the frame and line.
struct SixBarSolution {
  SixBarStatus status = SixBarStatus::kOk;
  SixBarPose pose;     // valid only when status is kOk
  std::string detail;  // for a failure: which joints cannot meet, with the numbers
  bool ok() const { return status == SixBarStatus::kOk; }
};

// Solves all joints for the drive angle theta1 (rad). Never throws; lengths must be positive.
SixBarSolution SolveSixBar(const SixBarGeometry& geometry, double theta1_rad);

}  // namespace unfurl
