// Binding the gores to the ribs (reflector_binding.h).
#include "animate/reflector_binding.h"

#include <algorithm>
#include <cmath>

#include "assets/mesh_io.h"
#include "core/error.h"
#include "core/warning.h"

namespace unfurl {

ReflectorBinding::ReflectorBinding(const ReflectorDesc& desc, const std::vector<Eigen::Isometry3d>& X_WR_deployed)
    : desc_(desc) {
  const int ribs = static_cast<int>(X_WR_deployed.size());
  if (ribs < 3) {
    throw InputError(desc.loc, "[reflector] needs at least 3 ribs to hang gores between, the scene has " +
                                   std::to_string(ribs));
  }
  design_.focal_length_mm = desc.focal_length_mm.value;
  design_.X_MA = Eigen::Translation3d(0, 0, desc.vertex_height_mm.value) * Eigen::Isometry3d::Identity();
  options_.max_pleat_amplitude_mm = desc.max_pleat_amplitude_mm.value;
  options_.rib_half_thickness_mm = desc.rib_half_thickness_mm.value;

  // the attachment points: evenly from the inner radius to the rim, at most edge_sample_mm apart
  const double r0 = desc.inner_radius_mm.value, r1 = desc.rim_radius_mm.value;
  const int intervals = std::max(1, static_cast<int>(std::ceil((r1 - r0) / desc.edge_sample_mm.value - 1e-9)));
  const double f = desc.focal_length_mm.value;
  for (const Eigen::Isometry3d& X_WR : X_WR_deployed) {
    // the radial plane: square to the hinge axis, through the axis
    const Eigen::Vector3d z_R = X_WR.linear().col(2);
    Eigen::Vector3d e_r = Eigen::Vector3d::UnitZ().cross(z_R);
    e_r.z() = 0;
    if (e_r.norm() < 1e-9) throw InputError(desc.loc, "[reflector]: a rib's hinge axis is along the antenna's axis");
    e_r.normalize();
    // its sense: outward, toward the rib's own position
    if (e_r.dot(X_WR.translation()) < 0) e_r = -e_r;
    std::vector<Eigen::Vector3d> p_R, p_W;
    for (int j = 0; j <= intervals; ++j) {
      const double r = r0 + (r1 - r0) * j / intervals;
      const Eigen::Vector3d p = r * e_r + (desc.vertex_height_mm.value + r * r / (4 * f)) * Eigen::Vector3d::UnitZ();
      p_W.push_back(p);
      p_R.push_back(X_WR.inverse() * p);
    }
    p_R_.push_back(p_R);
    p_W_deployed_.push_back(p_W);
  }
  deployed_ = SurfaceAt(X_WR_deployed);
  if (!desc.gore_resolved_path.empty()) {
    const TriangleMesh gore = ImportMesh(desc.gore_resolved_path, desc.gore_file.loc);
    bound_ = BindGoreMesh(gore, deployed_, desc.gore_index.value, desc.gore_file.loc);
    if (bound_->outside > 0) {
      Warn(desc.gore_file.loc, std::to_string(bound_->outside) + " of the gore mesh's " +
                                   std::to_string(gore.vertex_count()) + " vertices lie beyond gore " +
                                   std::to_string(desc.gore_index.value) + " (between its ribs' attachment lines and "
                                   "from inner_radius_mm to rim_radius_mm); they are drawn on its edge");
    }
  }
  deployed_drawn_ = DrawnMeshAt(X_WR_deployed);
  deviation_range_mm_ = desc.deviation_range_mm.value;
  if (!(deviation_range_mm_ > 0)) {
    double peak = 0;
    for (const double dz : AxialDeviationPerVertex(deployed_drawn_, design_)) peak = std::max(peak, std::abs(dz));
    deviation_range_mm_ = peak > 0 ? peak : 1.0;
  }
}

GoreSurface ReflectorBinding::SurfaceAt(const std::vector<Eigen::Isometry3d>& X_WR) const {
  GoreSurfaceInput input;
  input.loc = desc_.loc;
  input.closed_ring = true;
  input.p_WA = Eigen::Vector3d(0, 0, desc_.vertex_height_mm.value);
  for (std::size_t k = 0; k < p_R_.size(); ++k) {
    RibEdge edge;
    for (const Eigen::Vector3d& p : p_R_[k]) edge.p_WE.push_back(X_WR[k] * p);
    edge.p_WE_deployed = p_W_deployed_[k];
    input.ribs.push_back(std::move(edge));
  }
  return BuildGoreSurface(input, options_);
}

TriangleMesh ReflectorBinding::DrawnMeshAt(const std::vector<Eigen::Isometry3d>& X_WR) const {
  GoreSurface surface = SurfaceAt(X_WR);
  if (!bound_) return std::move(surface.mesh);
  return DeformBoundGore(*bound_, surface);
}

}  // namespace unfurl
