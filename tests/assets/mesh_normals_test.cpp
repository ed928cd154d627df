// Tests of the clean-up of imported triangles: which triangles are degenerate, and normals by
// crease angle on a cube (flat faces) and a prism (walls the mean of their sides).
#include "assets/mesh_normals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "assets/mesh_files.h"

namespace unfurl {
namespace {

TEST(MeshNormals, DegenerateTrianglesAreThoseWithNoArea) {
  TriangleMesh mesh;
  mesh.positions_mm = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {1, 0, 0}};
  mesh.indices = {0, 1, 2,   // good
                  0, 1, 1,   // a vertex repeated
                  0, 1, 3,   // corners in a line
                  0, 4, 1,   // two corners at one place
                  2, 1, 0};  // good, the other way round
  EXPECT_EQ(DropDegenerateTriangles(&mesh), 3u);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
  EXPECT_EQ(mesh.vertex_count(), 5u);
}

TEST(MeshNormals, AThinButRealTriangleIsKeptWhateverItsSize) {
  // a metre long and a micrometre wide: a sliver, but not zero area
  TriangleMesh mesh;
  mesh.positions_mm = {{0, 0, 0}, {1000, 0, 0}, {0, 0.001f, 0}};
  mesh.indices = {0, 1, 2};
  EXPECT_EQ(DropDegenerateTriangles(&mesh), 0u);
  for (Eigen::Vector3f& p : mesh.positions_mm) p *= 1e-6f;
  EXPECT_EQ(DropDegenerateTriangles(&mesh), 0u);
}

TEST(MeshNormals, CubeFacesStayFlatBelowTheirRightAngle) {
  const TriangleMesh cube = testing::Cube(1.0f);
  for (double crease : {0.0, 30.0, 89.0}) {
    SCOPED_TRACE(crease);
    const TriangleMesh flat = WithCreasedNormals(cube, crease);
    EXPECT_EQ(flat.vertex_count(), 24u);
    EXPECT_EQ(flat.indices.size(), cube.indices.size());
    for (std::size_t t = 0; t < flat.triangle_count(); ++t) {
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_GT(flat.normals[flat.indices[3 * t + k]].dot(testing::FaceNormal(flat, t)), 1.0f - 1e-6f);
      }
    }
  }
  // above it every corner averages its three faces, each seen at a right angle
  const TriangleMesh round = WithCreasedNormals(cube, 91.0);
  EXPECT_EQ(round.vertex_count(), 8u);
  for (std::size_t v = 0; v < round.vertex_count(); ++v) {
    const Eigen::Vector3f outward = (round.positions_mm[v] - Eigen::Vector3f::Constant(0.5f)).normalized();
    EXPECT_GT(round.normals[v].dot(outward), 1.0f - 1e-6f);
  }
}

TEST(MeshNormals, APrismWallIsTheMeanOfItsTwoSidesWhateverTheirWidths) {
  // a hexagonal cylinder, one side twice as long as its neighbour would not matter: the weights
  // are the faces' angles at the corner, a right angle each for a wall
  const TriangleMesh prism = testing::Cylinder(10.0f, 5.0f, 6);
  const TriangleMesh smooth = WithCreasedNormals(prism, 61.0);
  for (std::size_t t = 0; t < smooth.triangle_count(); ++t) {
    if (std::abs(testing::FaceNormal(smooth, t).z()) > 0.5f) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = smooth.positions_mm[smooth.indices[3 * t + k]];
      const Eigen::Vector3f radial = Eigen::Vector3f(p.x(), p.y(), 0.0f).normalized();
      EXPECT_GT(smooth.normals[smooth.indices[3 * t + k]].dot(radial), 1.0f - 1e-6f);
    }
  }
}

TEST(MeshNormals, VerticesFollowTheTrianglesAndRepeatBitForBit) {
  const TriangleMesh cube = testing::Cube(1.0f);
  const TriangleMesh a = WithCreasedNormals(cube, 30.0);
  EXPECT_EQ(a.positions_mm[0], cube.positions_mm[cube.indices[0]]);
  EXPECT_EQ((std::vector<std::uint32_t>(a.indices.begin(), a.indices.begin() + 3)),
            (std::vector<std::uint32_t>{0, 1, 2}));
  const TriangleMesh b = WithCreasedNormals(cube, 30.0);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.normals, b.normals);
}

}  // namespace
}  // namespace unfurl
