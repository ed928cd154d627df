// The per-frame rope: straight when taut, a parabola of its free length when slack.
#include "animate/rope_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

// distance of p from the segment a-b
double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + u * ab - p).norm();
}

TEST(RopeMeshTest, TautRopeIsAStraightTubeOfItsRadius) {
  const Eigen::Vector3d a(100, 20, 80), b(0, 0, 330);
  const TriangleMesh rope = RopeMesh(a, b, (b - a).norm() - 2.0, -Eigen::Vector3d::UnitZ(), 0.75);
  ASSERT_GT(rope.triangle_count(), 0u);
  ASSERT_EQ(rope.normals.size(), rope.positions_mm.size());
  for (const Eigen::Vector3f& p : rope.positions_mm) {
    EXPECT_NEAR(DistanceToSegment(p.cast<double>(), a, b), 0.75, 1e-4);
  }
  for (const std::uint32_t i : rope.indices) ASSERT_LT(i, rope.positions_mm.size());
}

TEST(RopeMeshTest, SlackRopeHangsWithItsFreeLength) {
  const Eigen::Vector3d a(0, 0, 0), b(400, 0, 0);
  const double free = 410;
  const TriangleMesh rope = RopeMesh(a, b, free, -Eigen::Vector3d::UnitZ(), 0.5);
  // the centreline: the mean of each ring
  const std::size_t around = 8, rings = rope.positions_mm.size() / around;
  ASSERT_GT(rings, 2u);
  double length = 0, lowest = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < rings; ++i) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < around; ++k) c += rope.positions_mm[i * around + k].cast<double>();
    c /= static_cast<double>(around);
    if (i > 0) length += (c - previous).norm();
    lowest = std::min(lowest, c.z());
    previous = c;
  }
  // the parabola's arc length matches to its shallow-sag approximation (well under 1 mm here)
  EXPECT_NEAR(length, free, 1.0);
  EXPECT_NEAR(lowest, -std::sqrt(3.0 * 400 * 10 / 8), 1e-3);  // sags down, 38.7 mm
}

TEST(RopeMeshTest, PointsTogetherGiveNoMesh) {
  EXPECT_EQ(RopeMesh(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3), 5, Eigen::Vector3d::UnitZ(), 1).triangle_count(),
            0u);
}

}  // namespace
}  // namespace unfurl
