// Meshes the render tests draw: an axis-aligned box with flat faces.
#pragma once

#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace unfurl {
namespace testing {

// An axis-aligned box from lo to hi: 24 vertices, so that each face has its own flat normal, and
// triangles counter-clockwise seen from outside; corners shared by position only.
inline TriangleMesh Box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const std::string& name = "box") {
  TriangleMesh mesh;
  mesh.name = name;
  const Eigen::Vector3f c = 0.5f * (lo + hi), e = 0.5f * (hi - lo);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * static_cast<float>(sign);
      const Eigen::Vector3f v = n.cross(u);  // u x v = n, so (u, v) runs counter-clockwise
      const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions_mm.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& k : corners) {
        mesh.positions_mm.push_back(c + (n + k[0] * u + k[1] * v).cwiseProduct(e));
        mesh.normals.push_back(n);
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    }
  }
  return mesh;
}

// the cube of half-side half_mm about the origin, named "cube"
inline TriangleMesh Cube(float half_mm) {
  return Box(Eigen::Vector3f::Constant(-half_mm), Eigen::Vector3f::Constant(half_mm), "cube");
}

}  // namespace testing
}  // namespace unfurl
