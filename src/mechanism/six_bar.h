// Closed-form kinematics of the thesis's six-bar (ch. 3, App. A.1, A.3): a slider-crank and a
// four-bar sharing one bell crank. Planar, in the thesis frame: p1 at the origin, slider on +x, +y up.
// Positions, velocities and accelerations for a drive on theta1 or on the slider's x; the feasible
// interval of theta1, the transmission angle, toggles and dead centres, Grashof and Grubler.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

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
  // the ground link's angle from +x, phi = atan(C4 / C3) (App. A.1): 45 degrees
  double phi_rad() const;
};

// Every joint of the six-bar and its angles, thesis frame, mm and radians.
//   p1 bell crank pivot (ground)   p2 crank pin (L0 arm)   p3 slider pin
//   p4 four-bar crank pin (L1 arm) p5 coupler-rocker pin   p6 rocker pivot = rib hinge (ground)
//   p7 = (C3, 0): foot of p6 on the slider's line, from which the thesis measures x
struct SixBarPose {
  Eigen::Vector2d p1_mm, p2_mm, p3_mm, p4_mm, p5_mm, p6_mm, p7_mm;
  double theta1_rad = 0;   // the L0 arm's angle from +x (the thesis's drive)
  double theta2_rad = 0;   // the rod's angle below the slider line, asin(L0 sin(theta1) / L2)
  double theta3_rad = 0;   // the L1 arm's angle from the ground line p1 p6: theta1 + gamma - phi
  double coupler_rad = 0;  // direction of the coupler p4 -> p5 from +x
  double rocker_rad = 0;   // direction of the rocker p6 -> p5 from +x, in [0, 2 pi): where the rib points
  // the thesis's output angle, App. A.3: theta0 = 2 pi - ((gamma - phi) + (alpha + beta)), with 2 pi
  // exact (the listing has 2*3.14); it equals rocker_rad + pi - gamma, in [0, 2 pi)
  double theta0_rad = 0;
  double x_mm = 0;              // slider position from p7, thesis eq. (3.1): C3 - p3.x
  double transmission_rad = 0;  // angle between coupler and rocker at p5, in [0, pi]
};

// First and second time derivatives of the pose, per second and per second squared.
struct SixBarRates {
  double theta1_dot = 0, theta1_ddot = 0;
  double theta2_dot = 0, theta2_ddot = 0;
  double coupler_dot = 0, coupler_ddot = 0;
  double theta0_dot = 0, theta0_ddot = 0;  // the rocker's, and so the rib's, rad/s and rad/s^2
  double x_dot_mm_s = 0, x_ddot_mm_s2 = 0;
  Eigen::Vector2d v_p2, v_p3, v_p4, v_p5;  // joint velocities, mm/s
  Eigen::Vector2d a_p2, a_p3, a_p4, a_p5;  // joint accelerations, mm/s^2
};

enum class SixBarStatus {
  kOk,
  kSliderCrankOpen,  // |L0 sin(theta1)| > L2 (or, driving x, no crank angle reaches the slider)
  kFourBarOpen,      // |p6 - p4| outside [|L4 - L5|, L4 + L5]: coupler and rocker cannot meet
  kToggle,           // coupler and rocker aligned: positions exist, rates do not
  kDeadCentre,       // driving x with crank and rod aligned: dx/dtheta1 = 0, theta1's rate undefined
};

// A solve's outcome as a value: the caller turns a failure into an error naming the frame and line.
struct SixBarSolution {
  SixBarStatus status = SixBarStatus::kOk;
  SixBarPose pose;     // valid when status is kOk, kToggle or kDeadCentre
  SixBarRates rates;   // valid only when status is kOk
  std::string detail;  // for a failure: which joints, with the numbers
  bool ok() const { return status == SixBarStatus::kOk; }
};

// Positions for the drive angle theta1 (rad). Never throws; lengths must be positive.
SixBarSolution SolveSixBar(const SixBarGeometry& geometry, double theta1_rad);

// Positions, velocities and accelerations for theta1 and its rates (rad, rad/s, rad/s^2).
SixBarSolution SolveSixBarMotion(const SixBarGeometry& geometry, double theta1_rad,
                                 double theta1_dot, double theta1_ddot);

// The same driven by the slider (what the rope does): x from p7 (mm) and its rates. Of the two crank
// angles that put the slider there, the one with theta1 in [0, pi] (the thesis's) is taken.
SixBarSolution SolveSixBarFromSlider(const SixBarGeometry& geometry, double x_mm, double x_dot_mm_s,
                                     double x_ddot_mm_s2);

// The interval of theta1 over which the whole linkage closes, the one holding `theta1_rad`.
struct Theta1Interval {
  bool exists = false;     // false: the linkage does not close at theta1_rad
  bool never = false;      // true: it closes at no theta1 at all
  bool full_turn = false;  // true: it closes at every theta1
  double lo_rad = 0, hi_rad = 0;
  std::string lo_limit, hi_limit;  // what stops it there: "four-bar toggle (joints p4, p5, p6)" ...
  std::string detail;              // when !exists: why
};
Theta1Interval FeasibleTheta1(const SixBarGeometry& geometry, double theta1_rad);

// Grashof classification of the four-bar p1-p4-p5-p6 (ground L6, crank L1, coupler L4, rocker L5).
struct GrashofClass {
  bool grashof = false;  // s + l <= p + q
  std::string name;      // "crank-rocker", "double-crank", "double-rocker", "change point",
                         // "triple-rocker (non-Grashof)"
  double s_plus_l_mm = 0, p_plus_q_mm = 0;
};
GrashofClass ClassifyFourBar(const SixBarGeometry& geometry);

// Grubler's planar count, thesis ch. 3: 3 (n - 1) - 2 j1 - j2 with n = 6 links, j1 = 7, j2 = 0.
struct GrublerCount {
  int links = 6, lower_pairs = 7, higher_pairs = 0;
  int Mobility() const { return 3 * (links - 1) - 2 * lower_pairs - higher_pairs; }
};

// Where, within the interval, the drive or the output stalls: four-bar toggles (coupler and rocker
// aligned; the rocker reverses and its rate is unbounded) and slider-crank dead centres (crank and
// rod aligned; a slider drive cannot turn the crank there).
struct SixBarSingularity {
  double theta1_rad = 0;
  std::string kind;  // "four-bar toggle" or "slider-crank dead centre"
};
std::vector<SixBarSingularity> FindSingularities(const Theta1Interval& interval);

}  // namespace unfurl
