// Extrusion of outlines into closed, outward-facing meshes with split normals at sharp edges.
#include "assets/mesh_builder.h"

#include <cmath>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGrid = 4096.0;  // positions snap to 1/4096 mm, exact in float below 2048 mm

float Snap(double v) { return static_cast<float>(std::round(v * kGrid) / kGrid); }

// a ring oriented so that the solid lies on its left: outer counter-clockwise, holes clockwise
Ring Oriented(const Ring& ring, bool outer) {
  const bool ccw = SignedArea2(ring) > 0;
  return ccw == outer ? ring : Reversed(ring);
}

}  // namespace

std::uint32_t MeshBuilder::Vertex(const Eigen::Vector3d& p_M, const Eigen::Vector3d& n_M) {
  const Eigen::Vector3d n = n_M.normalized();
  const std::array<float, 6> key = {Snap(p_M.x()), Snap(p_M.y()), Snap(p_M.z()),
                                    static_cast<float>(n.x()), static_cast<float>(n.y()),
                                    static_cast<float>(n.z())};
  const auto found = index_of_.find(key);
  if (found != index_of_.end()) return found->second;
  const std::uint32_t index = static_cast<std::uint32_t>(positions_mm_.size());
  index_of_.emplace(key, index);
  positions_mm_.emplace_back(key[0], key[1], key[2]);
  normals_.emplace_back(key[3], key[4], key[5]);
  return index;
}

void MeshBuilder::Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices_.push_back(a);
  indices_.push_back(b);
  indices_.push_back(c);
}

void MeshBuilder::AddPrism(const Outline& outline, double z0_mm, double z1_mm,
                           const Eigen::Isometry3d& X_ML) {
  Outline oriented;
  oriented.outer = Oriented(outline.outer, true);
  for (const Ring& hole : outline.holes) oriented.holes.push_back(Oriented(hole, false));
  std::vector<const Ring*> rings = {&oriented.outer};
  for (const Ring& hole : oriented.holes) rings.push_back(&hole);

  const Eigen::Matrix3d R_ML = X_ML.linear();
  auto at = [&](const Eigen::Vector2d& q, double z) {
    const Eigen::Vector3d p_M = X_ML * Eigen::Vector3d(q.x(), q.y(), z);
    return p_M;
  };

  // caps: the top as triangulated (counter-clockwise seen from +z), the bottom reversed
  std::vector<Eigen::Vector2d> flat;
  for (const Ring* ring : rings) flat.insert(flat.end(), ring->begin(), ring->end());
  const Eigen::Vector3d up_M = R_ML * Eigen::Vector3d::UnitZ();
  for (const std::array<std::uint32_t, 3>& t : TriangulateOutline(oriented)) {
    Triangle(Vertex(at(flat[t[0]], z1_mm), up_M), Vertex(at(flat[t[1]], z1_mm), up_M),
             Vertex(at(flat[t[2]], z1_mm), up_M));
    Triangle(Vertex(at(flat[t[0]], z0_mm), -up_M), Vertex(at(flat[t[2]], z0_mm), -up_M),
             Vertex(at(flat[t[1]], z0_mm), -up_M));
  }

  // walls: the outward normal of an edge is on the ring's right; a vertex where the ring turns
  // by no more than the crease angle shares the mean of its two edges' normals
  const double cos_crease = std::cos(kCreaseDeg * kPi / 180.0);
  for (const Ring* ring_ptr : rings) {
    const Ring& ring = *ring_ptr;
    const std::size_t n = ring.size();
    std::vector<Eigen::Vector2d> edge_normal(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d d = (ring[(i + 1) % n] - ring[i]).normalized();
      edge_normal[i] = Eigen::Vector2d(d.y(), -d.x());
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const Eigen::Vector2d& n_prev = edge_normal[(i + n - 1) % n];
      const Eigen::Vector2d& n_edge = edge_normal[i];
      const Eigen::Vector2d& n_next = edge_normal[j];
      const Eigen::Vector2d n_i =
          n_prev.dot(n_edge) >= cos_crease ? Eigen::Vector2d((n_prev + n_edge).normalized()) : n_edge;
      const Eigen::Vector2d n_j =
          n_edge.dot(n_next) >= cos_crease ? Eigen::Vector2d((n_edge + n_next).normalized()) : n_edge;
      const Eigen::Vector3d n_i_M = R_ML * Eigen::Vector3d(n_i.x(), n_i.y(), 0);
      const Eigen::Vector3d n_j_M = R_ML * Eigen::Vector3d(n_j.x(), n_j.y(), 0);
      const std::uint32_t a0 = Vertex(at(ring[i], z0_mm), n_i_M);
      const std::uint32_t b0 = Vertex(at(ring[j], z0_mm), n_j_M);
      const std::uint32_t b1 = Vertex(at(ring[j], z1_mm), n_j_M);
      const std::uint32_t a1 = Vertex(at(ring[i], z1_mm), n_i_M);
      Triangle(a0, b0, b1);
      Triangle(a0, b1, a1);
    }
  }
}

void MeshBuilder::AddBox(const Eigen::Vector3d& min_mm, const Eigen::Vector3d& max_mm,
                         const Eigen::Isometry3d& X_ML) {
  Outline rect;
  rect.outer = RectangleRing(min_mm.head<2>(), max_mm.head<2>());
  AddPrism(rect, min_mm.z(), max_mm.z(), X_ML);
}

void MeshBuilder::AddCylinder(const Eigen::Vector2d& center_mm, double radius_mm, double z0_mm,
                              double z1_mm, int segments, const Eigen::Isometry3d& X_ML) {
  Outline disk;
  disk.outer = CircleRing(center_mm, radius_mm, segments);
  AddPrism(disk, z0_mm, z1_mm, X_ML);
}

TriangleMesh MeshBuilder::Build(const std::string& name) const {
  TriangleMesh mesh;
  mesh.name = name;
  mesh.positions_mm = positions_mm_;
  mesh.normals = normals_;
  mesh.indices = indices_;
  return mesh;
}

}  // namespace unfurl
