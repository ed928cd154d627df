// A synthetic ring of N one-DOF spatial loops between N ribs hinged on a hub: a test double of the
// thesis's seven-bar ring (ch. 4) with simple joint axes, for tests and benchmarks, and an example
// of building a ring with KinematicModel::AddJointAtWorld.
#pragma once

#include <string>
#include <vector>

#include "mechanism/kinematic_model.h"

namespace unfurl {

// World frame: z along the antenna's axis, hub centre at the origin. Rib k lies in the radial plane
// at azimuth 2 pi k / N, hinged at radius hub_radius_mm about the tangential axis e_k.
struct RingExampleGeometry {
  int ribs = 8;
  double hub_radius_mm = 280;
  double attach_mm = 600;        // from a rib's hinge to its loop attachment point P_k, along the rib
  double elevation_rad = 0.6;    // the ribs' angle above the horizontal in the built configuration
};

struct RingExample {
  KinematicModel model;
  std::vector<BodyIndex> ribs;           // "rib_k"
  std::vector<std::string> rib_hinges;   // "hinge_k": ground-rib_k revolute about e_k
};

// Loop k joins rib k to rib k+1 (mod N) through four links L1..L4 ("loop_k_l1" ...) and five joints:
// "loop_k_r1" revolute rib_k-L1 at P_k about e_k, "loop_k_r2" revolute L1-L2 about +z, "loop_k_p"
// prismatic L2-L3 along the chord P_k -> P_k+1, "loop_k_r3" revolute L3-L4 about +z, "loop_k_r4"
// revolute L4-rib_k+1 at P_k+1 about e_k+1. With the two hinges that is seven one-DOF joints and seven
// links a loop (Kutzbach 6 (7 - 1) - 5 * 7 = 1); the whole ring has 5N bodies, 30N coordinates and
// 30N joint equations (Kutzbach 0) but mobility 1: one equation is redundant. Every rib keeps the
// same elevation when one is driven. A driver "drive" on hinge_0 (rad; positive lowers the rib).
// Precondition: ribs >= 3.
RingExample BuildRingExample(const RingExampleGeometry& geometry, const DriverProfile& drive);

}  // namespace unfurl
