// BindGoreMesh's refusals that a scene cannot reach (the mesh reader refuses an empty file first),
// checked on the function itself: InputError at the caller's location, the exact text.
#include "reflector/bound_gore.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "reflector/synthetic_antenna.h"

namespace unfurl {
namespace {

std::string ErrorOf(const TriangleMesh& mesh, const GoreSurface& deployed) {
  try {
    BindGoreMesh(mesh, deployed, 0, SourceLoc{"scene.toml", 12, 13});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BoundGoreMessagesTest, AMeshWithoutTrianglesIsNamedAtTheSceneLine) {
  const GoreSurface deployed = BuildGoreSurface(SyntheticAntenna{}.Input(0.0), GoreSurfaceOptions{});
  TriangleMesh points;  // vertices and no triangles
  points.positions_mm = {Eigen::Vector3f(100, 0, 10), Eigen::Vector3f(200, 10, 20), Eigen::Vector3f(300, 0, 30)};
  points.normals.assign(3, Eigen::Vector3f::UnitZ());
  EXPECT_EQ(ErrorOf(points, deployed), "scene.toml:12:13: error: the gore mesh has no triangles");
  EXPECT_EQ(ErrorOf(TriangleMesh{}, deployed), "scene.toml:12:13: error: the gore mesh has no triangles");
}

}  // namespace
}  // namespace unfurl
