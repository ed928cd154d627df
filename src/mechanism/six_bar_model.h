// The thesis's six-bar (ch. 3, Fig. 3.2) expressed in the general constraint solver: five planar
// bodies, seven one-DOF joints and a driver on theta1 or on the slider's x, so that the closed form
// (six_bar.h, SolveSixBar) and the solver (kinematic_solver.h) check each other.
#pragma once

#include <Eigen/Core>

#include "mechanism/kinematic_model.h"
#include "mechanism/six_bar.h"

namespace unfurl {

enum class SixBarDriver {
  kTheta1,   // revolute p1: the bell crank's L0 arm from +x, rad
  kSliderX,  // prismatic "slider": x = C3 - p3.x, mm (thesis eq. 3.1), what the rope drives
};

// The model and where each joint point sits on its bodies (body frames, mm).
// Bodies (planar, in the thesis frame = world x-y plane, p1 at the origin, slider on +x, y up):
//   "bell_crank" origin p1, x along the L0 arm    "rod_L2"  origin p2, x toward p3
//   "slider"     origin p3, x along +x            "coupler_L4" origin p4, x toward p5
//   "rocker"     origin p6, x toward p5 (its angle is theta0)
// Joints: revolutes "p1" (ground-bell_crank), "p2" (bell_crank-rod_L2), "p3" (rod_L2-slider),
// "p4" (bell_crank-coupler_L4), "p5" (coupler_L4-rocker), "p6" (ground-rocker) and the prismatic
// "slider" (ground-slider, from p7 = (C3, 0) along -x, so its coordinate is the thesis's x).
// Driver: "theta1" on p1 or "x" on slider.
struct SixBarModel {
  KinematicModel model;
  BodyIndex bell_crank = 0, rod = 0, slider = 0, coupler = 0, rocker = 0;
  Eigen::Vector3d p2_B = Eigen::Vector3d::Zero();  // on the bell crank
  Eigen::Vector3d p4_B = Eigen::Vector3d::Zero();  // on the bell crank
  Eigen::Vector3d p3_B = Eigen::Vector3d::Zero();  // on the rod (its end)
  Eigen::Vector3d p5_B = Eigen::Vector3d::Zero();  // on the coupler (its end)
  Eigen::Vector3d p5_R = Eigen::Vector3d::Zero();  // on the rocker
};

// A rough pose for theta1 (rad) from the geometry alone, no circle intersection: the rod laid at
// its length along +x from p2, p5 a rocker length from p6 square to p6 -> p4, on the branch's side
// (clockwise for the open branch). Good enough for Newton to land on that branch.
SixBarPose SixBarGuess(const SixBarGeometry& geometry, double theta1_rad);

// Builds the six-bar with bodies at the seed's poses (SolveSixBar's pose at the first sample, or
// SixBarGuess); the seed's p5 side picks the assembly branch. Profile units: rad for kTheta1, mm for
// kSliderX. Lengths must be positive (model.Validate() reports other problems).
SixBarModel BuildSixBarModel(const SixBarGeometry& geometry, const SixBarPose& seed, SixBarDriver driver,
                             const DriverProfile& profile);

// A solved state read back as the closed form reports it: p1..p7 (mm, thesis frame), theta0..3,
// the coupler's and rocker's directions, x_mm and the transmission angle (rad). Each point is taken from one body: p2, p4 from the bell
// crank, p3 from the slider, p5 from the rocker, p6 from the rocker's origin.
SixBarPose SixBarPoseFromState(const SixBarModel& six_bar, const SixBarGeometry& geometry,
                               const KinematicState& state);

}  // namespace unfurl
