// The spring's twist of spring_twist.h.
#include "animate/spring_twist.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace unfurl {

TriangleMesh TwistSpring(const TriangleMesh& free_spring, double wire_diameter_mm, double wind_rad) {
  TriangleMesh mesh = free_spring;
  if (mesh.positions_mm.empty()) return mesh;
  const Eigen::AlignedBox3f box = mesh.Bounds();
  // the arms' wire planes: the coil runs between their centrelines
  const double z_rib = box.min().z() + wire_diameter_mm;
  const double z_fixed = box.max().z() - wire_diameter_mm;
  const double span = std::max(z_fixed - z_rib, 1e-9);
  for (std::size_t v = 0; v < mesh.positions_mm.size(); ++v) {
    const double f = std::clamp((z_fixed - mesh.positions_mm[v].z()) / span, 0.0, 1.0);
    const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(f * wind_rad), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    mesh.positions_mm[v] = R * mesh.positions_mm[v];
    mesh.normals[v] = (R * mesh.normals[v]).normalized();
  }
  return mesh;
}

}  // namespace unfurl
