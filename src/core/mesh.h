// A triangle mesh as plain data: what the asset stage produces and the renderer draws.
// Positions in millimetres in the part's own frame M; normals unit length, one per vertex.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

// An identity for what caches derive from a mesh (the renderer's copy on the GPU, its edges):
// unique to each mesh object, and new for a copy or an assignment (the mesh may differ then), so
// that a mesh freed and another made at the same address are never taken for each other.
class MeshIdentity {
 public:
  MeshIdentity() : value_(Next()) {}
  MeshIdentity(const MeshIdentity&) : value_(Next()) {}
  MeshIdentity& operator=(const MeshIdentity&) {
    value_ = Next();
    return *this;
  }
  std::uint64_t value() const { return value_; }

 private:
  static std::uint64_t Next() {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
  }
  std::uint64_t value_;
};

struct TriangleMesh {
  MeshIdentity identity;  // not part of the geometry: see MeshIdentity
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
