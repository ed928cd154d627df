// The per-frame rope tube of rope_mesh.h.
#include "animate/rope_mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unfurl {

namespace {
constexpr int kAround = 8;     // a 1 mm cord seen from metres away: eight sides read round
constexpr int kSagSteps = 24;  // segments of a sagging rope
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TriangleMesh RopeMesh(const Eigen::Vector3d& p_WA, const Eigen::Vector3d& p_WB, double free_length_mm,
                      const Eigen::Vector3d& sag_W, double radius_mm) {
  const Eigen::Vector3d chord = p_WB - p_WA;
  const double span = chord.norm();
  if (!(span > 1e-9)) {
    TriangleMesh empty;
    empty.name = "rope";
    return empty;
  }
  const Eigen::Vector3d e = chord / span;
  // the sag's direction square to the chord; any square direction if sag_W is along it
  Eigen::Vector3d down = sag_W - sag_W.dot(e) * e;
  if (down.norm() < 1e-9 * std::max(1.0, sag_W.norm())) {
    down = std::abs(e.z()) < 0.9 ? Eigen::Vector3d::UnitZ().cross(e) : Eigen::Vector3d::UnitX().cross(e);
  }
  down.normalize();
  // a shallow parabola of depth s spans `span` with arc length span + 8 s^2 / (3 span)
  const double excess = free_length_mm - span;
  const double depth = excess > 0 ? std::min(std::sqrt(3.0 * span * excess / 8.0), span / 3.0) : 0.0;
  const int steps = depth > 0 ? kSagSteps : 1;
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps;
    path.push_back(p_WA + u * chord + 4.0 * depth * u * (1.0 - u) * down);
  }
  // the rope lies in the plane of the chord and the sag: one side vector square to it
  return TubeMesh(path, radius_mm, e.cross(down).normalized(), false, "rope");
}

TriangleMesh TubeMesh(const std::vector<Eigen::Vector3d>& path, double radius_mm, const Eigen::Vector3d& side_W,
                      bool closed, const std::string& name) {
  TriangleMesh mesh;
  mesh.name = name;
  const std::size_t n = path.size();
  if (n < 2) return mesh;
  const Eigen::Vector3d side = side_W.normalized();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = closed ? (i + 1) % n : std::min(i + 1, n - 1);
    const std::size_t prev = closed ? (i + n - 1) % n : (i > 0 ? i - 1 : 0);
    const Eigen::Vector3d along = (path[next] - path[prev]).normalized();
    const Eigen::Vector3d up = along.cross(side).normalized();
    for (int k = 0; k < kAround; ++k) {
      const double a = 2.0 * kPi * k / kAround;
      const Eigen::Vector3d normal = std::cos(a) * side + std::sin(a) * up;
      mesh.positions_mm.push_back((path[i] + radius_mm * normal).cast<float>());
      mesh.normals.push_back(normal.cast<float>());
    }
  }
  const std::uint32_t rings = static_cast<std::uint32_t>(n);
  const std::uint32_t segments = closed ? rings : rings - 1;
  for (std::uint32_t i = 0; i < segments; ++i) {
    const std::uint32_t i1 = (i + 1) % rings;
    for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(kAround); ++k) {
      const std::uint32_t k1 = (k + 1) % kAround;
      const std::uint32_t a = i * kAround + k, b = i * kAround + k1;
      const std::uint32_t c = i1 * kAround + k1, d = i1 * kAround + k;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

}  // namespace unfurl
