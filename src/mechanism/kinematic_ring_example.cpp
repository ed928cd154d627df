// Builds the synthetic seven-bar ring: bodies at an assembled configuration, joints by world point and axis.
#include "mechanism/kinematic_ring_example.h"

#include <cmath>

namespace unfurl {

RingExample BuildRingExample(const RingExampleGeometry& g, const DriverProfile& drive) {
  RingExample ring;
  KinematicModel& m = ring.model;
  const int n = g.ribs;
  const double kTwoPi = 6.283185307179586476925;
  std::vector<Eigen::Vector3d> p_WH(n), p_WP(n), e_W(n);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();

  // ribs: hinge H_k on the hub, attachment P_k along the rib at the built elevation
  for (int k = 0; k < n; ++k) {
    const double azimuth = kTwoPi * k / n;
    const Eigen::Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0);
    e_W[k] = z.cross(radial);
    p_WH[k] = g.hub_radius_mm * radial;
    const Eigen::Vector3d along = std::cos(g.elevation_rad) * radial + std::sin(g.elevation_rad) * z;
    p_WP[k] = p_WH[k] + g.attach_mm * along;
    Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
    X_WR.linear() = (Eigen::AngleAxisd(azimuth, z) * Eigen::AngleAxisd(-g.elevation_rad, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
    X_WR.translation() = p_WH[k];
    const std::string rib = "rib_" + std::to_string(k);
    ring.ribs.push_back(m.AddSpatialBody(rib, X_WR));
    ring.rib_hinges.push_back("hinge_" + std::to_string(k));
    m.AddJointAtWorld(ring.rib_hinges.back(), JointKind::kRevolute, "ground", rib, p_WH[k], e_W[k]);
  }

  // loops: four links between P_k and P_k+1, joined at A (1/5 along the chord), the chord's middle
  // and B (4/5 along); the links start with the world's orientation
  for (int k = 0; k < n; ++k) {
    const int next = (k + 1) % n;
    const Eigen::Vector3d chord = p_WP[next] - p_WP[k];
    const Eigen::Vector3d p_WA = p_WP[k] + 0.2 * chord;
    const Eigen::Vector3d p_WM = p_WP[k] + 0.5 * chord;
    const Eigen::Vector3d p_WB = p_WP[k] + 0.8 * chord;
    const std::string loop = "loop_" + std::to_string(k) + "_";
    const Eigen::Vector3d origins[4] = {p_WP[k], p_WA, p_WM, p_WB};
    for (int i = 0; i < 4; ++i) {
      Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
      X_WL.translation() = origins[i];
      m.AddSpatialBody(loop + "l" + std::to_string(i + 1), X_WL);
    }
    const std::string rib_k = "rib_" + std::to_string(k);
    const std::string rib_next = "rib_" + std::to_string(next);
    m.AddJointAtWorld(loop + "r1", JointKind::kRevolute, rib_k, loop + "l1", p_WP[k], e_W[k]);
    m.AddJointAtWorld(loop + "r2", JointKind::kRevolute, loop + "l1", loop + "l2", p_WA, z);
    m.AddJointAtWorld(loop + "p", JointKind::kPrismatic, loop + "l2", loop + "l3", p_WM, chord.normalized());
    m.AddJointAtWorld(loop + "r3", JointKind::kRevolute, loop + "l3", loop + "l4", p_WB, z);
    m.AddJointAtWorld(loop + "r4", JointKind::kRevolute, loop + "l4", rib_next, p_WP[next], e_W[next]);
  }
  m.AddDriver("drive", ring.rib_hinges[0], drive);
  return ring;
}

}  // namespace unfurl
