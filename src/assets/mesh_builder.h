// Builds closed triangle meshes from extruded outlines, boxes and cylinders, with flat faces
// kept flat: vertices are split where the surface turns by more than a crease angle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "assets/outline.h"
#include "core/mesh.h"

namespace unfurl {

class MeshBuilder {
 public:
  // Adds the prism of `outline` (in the plane z = 0 of a frame L) from z0_mm to z1_mm (> z0_mm),
  // placed in the mesh frame M by the rigid pose X_ML. Side walls are smooth across a ring's
  // vertex where the outline turns by at most kCreaseDeg, and split (flat) elsewhere.
  void AddPrism(const Outline& outline, double z0_mm, double z1_mm, const Eigen::Isometry3d& X_ML);

  // An axis-aligned box [min, max] of frame L: 24 vertices, 12 triangles.
  void AddBox(const Eigen::Vector3d& min_mm, const Eigen::Vector3d& max_mm,
              const Eigen::Isometry3d& X_ML);

  // A cylinder about L's z axis through (center, 0), from z0_mm to z1_mm.
  void AddCylinder(const Eigen::Vector2d& center_mm, double radius_mm, double z0_mm, double z1_mm,
                   int segments, const Eigen::Isometry3d& X_ML);

  // The mesh so far. Positions are snapped to a 1/4096 mm grid and equal (position, normal)
  // vertices are merged, so an importer that joins identical vertices finds nothing to join.
  TriangleMesh Build(const std::string& name) const;

  static constexpr double kCreaseDeg = 30.0;

 private:
  std::uint32_t Vertex(const Eigen::Vector3d& p_M, const Eigen::Vector3d& n_M);
  void Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  std::map<std::array<float, 6>, std::uint32_t> index_of_;
  std::vector<Eigen::Vector3f> positions_mm_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace unfurl
