// The knit mesh bound to the ribs: each rib carries the mesh along the curve where its radial plane
// meets the design paraboloid with the antenna deployed; every frame the gores are rebuilt between
// where those points are now (reflector/gore_surface.h).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "reflector/bound_gore.h"
#include "reflector/gore_surface.h"
#include "reflector/paraboloid.h"
#include "scene/scene_desc.h"

namespace unfurl {

class ReflectorBinding {
 public:
  // `X_WR_deployed`: each rib body's pose with the antenna deployed, in azimuth order; the rib's
  // radial plane is the one through the axis (W's z) square to the rib frame's z axis (its hinge
  // axis, docs/frames.md). Throws InputError at the [reflector] line for fewer than three ribs, a
  // rib on the axis, or a mesh the gores cannot be built from, and at the gore_file line for a
  // file that cannot be read (assets/mesh_io.h) or a gore_index out of range. Warns when vertices
  // of the gore file lie beyond the gore it is bound to.
  ReflectorBinding(const ReflectorDesc& desc, const std::vector<Eigen::Isometry3d>& X_WR_deployed);

  // the gores with the ribs at X_WR (same order and count as at construction)
  GoreSurface SurfaceAt(const std::vector<Eigen::Isometry3d>& X_WR) const;
  const GoreSurface& deployed() const { return deployed_; }
  // the mesh as drawn: the generated gores, or the scene's gore_file bound to them and deformed
  // with them on every gore
  TriangleMesh DrawnMeshAt(const std::vector<Eigen::Isometry3d>& X_WR) const;
  const TriangleMesh& deployed_drawn() const { return deployed_drawn_; }
  // the user's gore as bound, when the scene gives a gore_file
  const std::optional<BoundGore>& bound_gore() const { return bound_; }
  // the design paraboloid, frame A in W: vertex on the axis at vertex_height_mm
  const Paraboloid& design() const { return design_; }
  // the colour scale's top for colouring by deviation, mm: the scene's, or the deployed peak
  double deviation_range_mm() const { return deviation_range_mm_; }

 private:
  ReflectorDesc desc_;
  GoreSurfaceOptions options_;
  Paraboloid design_;
  std::vector<std::vector<Eigen::Vector3d>> p_R_;           // per rib: its points in its frame
  std::vector<std::vector<Eigen::Vector3d>> p_W_deployed_;  // and in W, deployed
  GoreSurface deployed_;
  std::optional<BoundGore> bound_;
  TriangleMesh deployed_drawn_;
  double deviation_range_mm_ = 1;
};

}  // namespace unfurl
