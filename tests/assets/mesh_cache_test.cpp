// Tests of the run's mesh cache: each file parsed once whatever nodes its parts take, and the key
// that tells (file, node, units, crease) apart.
#include "assets/mesh_cache.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "assets/mesh_files.h"

namespace unfurl {
namespace {

std::string TwoNodeFile() {
  testing::GlbBuilder glb;
  const int cube = glb.AddMesh("cube", {testing::Cube(1.0f)});
  glb.AddNode("assembly", "\"children\":[1,2]");
  glb.AddNode("left", "\"mesh\":" + std::to_string(cube));
  glb.AddNode("right", "\"mesh\":" + std::to_string(cube) + ",\"translation\":[5,0,0]");
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "mesh_cache" /
      // a folder per test: ctest runs the tests in parallel, and tests write files of the same name
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "." +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::string path = (dir / "two_nodes.glb").string();
  testing::WriteBytes(path, glb.Build(0));
  return path;
}

MeshRequest Request(const std::string& path, const std::string& node, double mm = 1.0, double crease = 30.0) {
  return MeshRequest{path, SourceLoc{"s.toml", 3, 8}, MeshSelection{node, SourceLoc{"s.toml", 4, 8}, mm, crease}};
}

TEST(MeshCache, EachFileIsParsedOnceWhateverNodesItsPartsTake) {
  const std::string path = TwoNodeFile();
  MeshCache cache;
  const TriangleMesh left = cache.Build(Request(path, "left"));
  const TriangleMesh right = cache.Build(Request(path, "right"));
  const TriangleMesh all = cache.Build(Request(path, "", 10.0, 0.0));
  // another spelling of the same file is the same file
  const std::filesystem::path p(path);
  cache.Build(Request((p.parent_path() / "." / p.filename()).string(), "left"));
  EXPECT_EQ(cache.files_parsed(), 1u);
  EXPECT_EQ(left.name, "left");
  EXPECT_EQ(right.name, "right");
  EXPECT_EQ(all.triangle_count(), 24u);
  EXPECT_FLOAT_EQ(all.Bounds().max().x(), 60.0f);
}

TEST(MeshCache, AFileThatFailsIsNotKept) {
  MeshCache cache;
  EXPECT_THROW(cache.Build(Request("/no/such/file.glb", "")), InputError);
  EXPECT_EQ(cache.files_parsed(), 0u);
}

TEST(MeshCache, KeyTellsFileNodeUnitsAndCreaseApart) {
  const std::string key = Request("a.glb", "rib").Key();
  EXPECT_EQ(Request("a.glb", "rib").Key(), key);
  EXPECT_NE(Request("b.glb", "rib").Key(), key);
  EXPECT_NE(Request("a.glb", "hub").Key(), key);
  EXPECT_NE(Request("a.glb", "").Key(), key);
  EXPECT_NE(Request("a.glb", "rib", 25.4).Key(), key);
  EXPECT_NE(Request("a.glb", "rib", 1.0, 30.0000001).Key(), key);
  // a path and a node that run into each other are still two different requests
  EXPECT_NE(Request("a.glb\nrib", "").Key(), Request("a.glb", "rib\n").Key());
}

}  // namespace
}  // namespace unfurl
