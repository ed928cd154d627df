// A triangle mesh as plain data: what the asset stage produces and the renderer draws.
// Positions in millimetres in the part's own frame M; normals unit length, one per vertex.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

struct TriangleMesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions_mm;  // p_MV, one per vertex
  std::vector<Eigen::Vector3f> normals;       // n_M, one per vertex, unit length
  std::vector<std::uint32_t> indices;         // three per triangle, counter-clockwise outside
  // optional, one per vertex: a colour in linear light that replaces the material's base colour
  // (the reflector coloured by its deviation); empty for none
  std::vector<Eigen::Vector3f> colors_linear;

  std::size_t vertex_count() const { return positions_mm.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }

  // axis-aligned bounds in M; an empty box for an empty mesh
  Eigen::AlignedBox3f Bounds() const {
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& p : positions_mm) box.extend(p);
    return box;
  }
};

}  // namespace unfurl
