// Binding parts that take nodes of one assembly file (animate/antenna_animation.cpp BindParts):
// one mesh a (file, node, units, crease), shared by the parts that ask for the same, and a node
// that is not in the file blamed on its scene line.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "animate/antenna_animation.h"
#include "assets/mesh_files.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

// a scene in a scratch folder beside an assembly of a rib node and a hub node
std::string SceneDir() {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "bind_parts" /
      // a folder per test: ctest runs the tests in parallel, and tests write files of the same name
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "." +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  testing::GlbBuilder glb;
  const int cube = glb.AddMesh("cube", {testing::Cube(10.0f)});
  glb.AddNode("assembly", "\"children\":[1,2]");
  glb.AddNode("rib", "\"mesh\":" + std::to_string(cube));
  glb.AddNode("hub", "\"mesh\":" + std::to_string(cube) + ",\"translation\":[0,0,-50]");
  testing::WriteBytes((dir / "antenna.glb").string(), glb.Build(0));
  return dir.string();
}

std::string Part(const std::string& name, const std::string& body, const std::string& extra) {
  return "[[part]]\nname = \"" + name + "\"\nfile = \"antenna.glb\"\nbody = \"" + body + "\"\n" + extra + "\n";
}

TEST(BindPartsTest, PartsTakingTheSameNodeShareOneMesh) {
  const std::string scene_path = SceneDir() + "/s.toml";
  const SceneDesc scene = ParseScene(Part("rib", "rocker", "node = \"rib\"") + Part("rib again", "rocker", "node = \"rib\"") +
                                         Part("hub", "hub", "node = \"hub\"") +
                                         Part("rib in cm", "rocker", "node = \"rib\"\nunits = \"cm\"") +
                                         Part("rib creased", "rocker", "node = \"rib\"\ncrease_deg = 100") +
                                         Part("everything", "hub", ""),
                                     scene_path);
  const AntennaAnimation animation(scene);
  const std::vector<BoundPart>& parts = animation.parts();
  ASSERT_EQ(parts.size(), 6u);
  EXPECT_EQ(parts[0].mesh, parts[1].mesh);
  std::set<const TriangleMesh*> distinct;
  for (const BoundPart& p : parts) distinct.insert(p.mesh);
  EXPECT_EQ(distinct.size(), 5u);
  EXPECT_EQ(parts[0].mesh->name, "rib");
  EXPECT_FLOAT_EQ(parts[3].mesh->Bounds().max().x(), 100.0f);
  EXPECT_EQ(parts[4].mesh->vertex_count(), 8u);  // a crease above a right angle rounds the cube
  EXPECT_EQ(parts[5].mesh->triangle_count(), 24u);
  EXPECT_FLOAT_EQ(parts[5].mesh->Bounds().min().z(), -50.0f);
}

TEST(BindPartsTest, ANodeNotInTheFileIsBlamedOnItsLine) {
  const std::string scene_path = SceneDir() + "/s.toml";
  const SceneDesc scene = ParseScene(Part("rib", "rocker", "node = \"ribs\""), scene_path);
  try {
    const AntennaAnimation animation(scene);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), scene_path + ":5:8: error: " + SceneDir() +
                                         "/antenna.glb: no node named 'ribs'; did you mean 'rib'? (the file's "
                                         "nodes: assembly, rib, hub)");
  }
}

}  // namespace
}  // namespace unfurl
