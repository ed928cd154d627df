// The wound spring: the rib arm turns by the whole wind, the fixed arm stays, the coil between
// turns in proportion, and the shape is otherwise unchanged.
#include "animate/spring_twist.h"

#include <gtest/gtest.h>

#include <cmath>

#include "assets/thesis_parts.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh FreeSpring() {
  for (GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    if (part.file_stem == "torsion_spring") return part.mesh;
  }
  ADD_FAILURE() << "no torsion_spring part";
  return {};
}

TEST(SpringTwistTest, RibArmTurnsByTheWindAndTheFixedArmStays) {
  const TriangleMesh free = FreeSpring();
  const double wind = 125 * kPi / 180;  // the stowed rib's wind-up
  const TriangleMesh wound = TwistSpring(free, 2.0, wind);
  ASSERT_EQ(wound.positions_mm.size(), free.positions_mm.size());
  ASSERT_EQ(wound.indices, free.indices);
  const float z_min = free.Bounds().min().z(), z_max = free.Bounds().max().z();
  int rib_arm = 0, fixed_arm = 0, coil = 0;
  for (std::size_t v = 0; v < free.positions_mm.size(); ++v) {
    const Eigen::Vector3d p = free.positions_mm[v].cast<double>(), q = wound.positions_mm[v].cast<double>();
    // a twist about z: radius and height kept
    ASSERT_NEAR(p.head<2>().norm(), q.head<2>().norm(), 1e-3);
    ASSERT_NEAR(p.z(), q.z(), 1e-6);
    ASSERT_NEAR(wound.normals[v].norm(), 1.0, 1e-5);
    if (p.head<2>().norm() < 1e-3) continue;
    double turned = std::atan2(q.y(), q.x()) - std::atan2(p.y(), p.x());
    turned = std::remainder(turned, 2 * kPi);
    if (p.z() <= z_min + 2.0) {  // the rib arm's wire plane: the whole wind
      EXPECT_NEAR(turned, std::remainder(wind, 2 * kPi), 1e-5);
      ++rib_arm;
    } else if (p.z() >= z_max - 2.0) {  // the fixed arm's: none
      EXPECT_NEAR(turned, 0.0, 1e-5);
      ++fixed_arm;
    } else {  // the coil: in proportion to its height
      const double f = (z_max - 2.0 - p.z()) / (z_max - z_min - 4.0);
      EXPECT_NEAR(turned, std::remainder(f * wind, 2 * kPi), 1e-4);
      ++coil;
    }
  }
  EXPECT_GT(rib_arm, 100);
  EXPECT_GT(fixed_arm, 100);
  EXPECT_GT(coil, 1000);
}

TEST(SpringTwistTest, NoWindIsTheFreeSpring) {
  const TriangleMesh free = FreeSpring();
  const TriangleMesh same = TwistSpring(free, 2.0, 0.0);
  for (std::size_t v = 0; v < free.positions_mm.size(); ++v) {
    EXPECT_EQ(same.positions_mm[v], free.positions_mm[v]);
  }
}

}  // namespace
}  // namespace unfurl
