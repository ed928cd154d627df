// Axial deviation from the design paraboloid, per point and per vertex.
#include "reflector/paraboloid.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace unfurl {

double AxialDeviationMm(const Paraboloid& paraboloid, const Eigen::Vector3d& p_MP) {
  const Eigen::Vector3d p_AP = paraboloid.X_MA.inverse() * p_MP;
  return p_AP.z() - p_AP.head<2>().squaredNorm() / (4.0 * paraboloid.focal_length_mm);
}

double HalfPathWeight(const Paraboloid& paraboloid, double r_mm) {
  const double F = paraboloid.focal_length_mm;
  return 1.0 / (1.0 + r_mm * r_mm / (4.0 * F * F));
}

void CheckParaboloid(const Paraboloid& paraboloid, const char* what) {
  const double F = paraboloid.focal_length_mm;
  if (!std::isfinite(F) || F <= 0) {
    throw InputError(std::string(what) + ": focal length must be a positive number of mm, got " +
                     std::to_string(F));
  }
}

std::vector<double> AxialDeviationPerVertex(const TriangleMesh& mesh, const Paraboloid& paraboloid) {
  CheckParaboloid(paraboloid, "axial deviation");
  std::vector<double> dz_mm;
  dz_mm.reserve(mesh.vertex_count());
  for (const Eigen::Vector3f& p_MV : mesh.positions_mm) {
    dz_mm.push_back(AxialDeviationMm(paraboloid, p_MV.cast<double>()));
  }
  return dz_mm;
}

}  // namespace unfurl
