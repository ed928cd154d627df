// Which triangles may be culled: closed shells (outward or inside-out) apart from open ones.
#include "render/cull_order.h"
#include "render/test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace unfurl {
namespace {

// a box of half-side `half` about `centre` (test_meshes.h's, corners shared by position only)
// appended to `mesh`
void AddBox(TriangleMesh* mesh, const Eigen::Vector3f& centre, float half) {
  const TriangleMesh box = testing::Box(centre - Eigen::Vector3f::Constant(half), centre + Eigen::Vector3f::Constant(half));
  const std::uint32_t base = static_cast<std::uint32_t>(mesh->positions_mm.size());
  mesh->positions_mm.insert(mesh->positions_mm.end(), box.positions_mm.begin(), box.positions_mm.end());
  mesh->normals.insert(mesh->normals.end(), box.normals.begin(), box.normals.end());
  for (const std::uint32_t i : box.indices) mesh->indices.push_back(base + i);
}

void AddQuad(TriangleMesh* mesh, float z) {
  const std::uint32_t base = static_cast<std::uint32_t>(mesh->positions_mm.size());
  for (const auto& p : {Eigen::Vector3f(0, 0, z), Eigen::Vector3f(10, 0, z), Eigen::Vector3f(10, 10, z), Eigen::Vector3f(0, 10, z)}) {
    mesh->positions_mm.push_back(p);
    mesh->normals.push_back(Eigen::Vector3f::UnitZ());
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(base + i);
}

// the multiset of triangles, corners in their order, so that a reordering keeps every triangle
std::vector<std::array<std::uint32_t, 3>> Triangles(const std::vector<std::uint32_t>& indices) {
  std::vector<std::array<std::uint32_t, 3>> out;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) out.push_back({indices[t], indices[t + 1], indices[t + 2]});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CullOrderTest, AClosedBoxIsCulledAnOpenSheetIsNot) {
  TriangleMesh mesh;
  AddQuad(&mesh, 50.0f);  // first in the mesh, last in the order
  AddBox(&mesh, Eigen::Vector3f(0, 0, 0), 10.0f);
  const CullOrder order = OrderForCulling(mesh);
  EXPECT_EQ(order.outward_indices, 36u);
  EXPECT_EQ(order.inward_indices, 0u);
  EXPECT_EQ(Triangles(order.indices), Triangles(mesh.indices));  // every triangle kept, as wound
  // the sheet's two triangles come last
  EXPECT_EQ(std::vector<std::uint32_t>(order.indices.end() - 6, order.indices.end()),
            std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6));
}

TEST(CullOrderTest, AnInsideOutBoxCullsItsFrontFaces) {
  TriangleMesh mesh;
  AddBox(&mesh, Eigen::Vector3f(100, 0, 0), 10.0f);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  const CullOrder order = OrderForCulling(mesh);
  EXPECT_EQ(order.outward_indices, 0u);
  EXPECT_EQ(order.inward_indices, 36u);
}

TEST(CullOrderTest, ABoxWithAHoleOrAFlippedFaceIsOpen) {
  TriangleMesh holed;
  AddBox(&holed, Eigen::Vector3f(0, 0, 0), 10.0f);
  holed.indices.resize(holed.indices.size() - 3);  // one triangle gone
  EXPECT_EQ(OrderForCulling(holed).outward_indices, 0u);
  EXPECT_EQ(OrderForCulling(holed).inward_indices, 0u);
  TriangleMesh flipped;
  AddBox(&flipped, Eigen::Vector3f(0, 0, 0), 10.0f);
  std::swap(flipped.indices[1], flipped.indices[2]);  // one triangle wound against the rest
  EXPECT_EQ(OrderForCulling(flipped).outward_indices, 0u);
  // two boxes, one holed: the whole one is still culled
  TriangleMesh two = holed;
  AddBox(&two, Eigen::Vector3f(50, 0, 0), 10.0f);
  EXPECT_EQ(OrderForCulling(two).outward_indices, 36u);
  EXPECT_EQ(Triangles(OrderForCulling(two).indices), Triangles(two.indices));
}

TEST(CullOrderTest, DegenerateTrianglesAreKeptWithTheOpenRest) {
  TriangleMesh mesh;
  AddBox(&mesh, Eigen::Vector3f(0, 0, 0), 10.0f);
  mesh.indices.insert(mesh.indices.end(), {0u, 0u, 1u});
  const CullOrder order = OrderForCulling(mesh);
  EXPECT_EQ(order.outward_indices, 36u);
  ASSERT_EQ(order.indices.size(), 39u);
  EXPECT_EQ(std::vector<std::uint32_t>(order.indices.end() - 3, order.indices.end()), (std::vector<std::uint32_t>{0, 0, 1}));
}

}  // namespace
}  // namespace unfurl
