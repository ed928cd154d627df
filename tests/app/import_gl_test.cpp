// A user's CAD export swapped in for the rib, end to end: assets/rib.glb written out as STL (binary
// and ASCII), OBJ, PLY, in metres, and as one node of an assembly; the six-bar scene's rib [[part]]
// pointed at each; `unfurl still` must draw the same picture as with the glb.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/run_unfurl.h"
#include "assets/mesh_files.h"
#include "assets/mesh_io.h"
#include "image/diff.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;

// scenes/six_bar.toml with absolute asset paths and the rib's `file = ...` line replaced by `rib_keys`
std::string SceneWithRib(const std::string& rib_keys) {
  std::string text = testing::ReadText(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml");
  const std::string rib_line = "file = \"../assets/rib.glb\"";
  const std::size_t rib = text.find(rib_line);
  EXPECT_NE(rib, std::string::npos);
  if (rib != std::string::npos) text.replace(rib, rib_line.size(), rib_keys);
  const std::string assets = std::string(UNFURL_SOURCE_DIR) + "/assets/";
  for (std::size_t at = text.find("\"../assets/"); at != std::string::npos; at = text.find("\"../assets/", at)) {
    text.replace(at + 1, 10, assets);
  }
  return text;
}

struct Variant {
  std::string file;  // written into the scratch folder
  std::string bytes;
  std::string keys;  // more [[part]] keys
};

TEST(ImportRenderTest, ASwappedRibFromEveryFormatDrawsInPlace) {
  const fs::path dir = testing::ScratchDir("import_render");
  const TriangleMesh rib = ImportMesh(std::string(UNFURL_SOURCE_DIR) + "/assets/rib.glb", SourceLoc{"rib", 0, 0});
  // the rib in metres, and as the "rib" node of an assembly that also holds a stray block; the
  // node's own transform is not the part's (its frame is), so it may sit anywhere
  TriangleMesh rib_m = rib;
  for (Eigen::Vector3f& p : rib_m.positions_mm) p /= 1000.0f;
  TriangleMesh bare = rib;
  bare.normals.clear();
  testing::GlbBuilder glb;
  const int block = glb.AddMesh("block", {testing::Cube(500.0f)});
  const int rib_mesh = glb.AddMesh("rib", {bare});
  glb.AddNode("antenna", "\"children\":[1,2]");
  glb.AddNode("block", "\"mesh\":" + std::to_string(block));
  glb.AddNode("rib", "\"mesh\":" + std::to_string(rib_mesh) + ",\"translation\":[0,900,0]");
  const std::vector<Variant> variants = {
      {"rib_binary.stl", testing::StlBinary(rib), ""},
      {"rib_ascii.stl", testing::StlAscii(rib), ""},
      {"rib.obj", testing::Obj(rib), ""},
      {"rib_normals.obj", testing::Obj(rib, true), ""},
      {"rib_binary.ply", testing::Ply(rib, true), ""},
      {"rib_ascii.ply", testing::Ply(rib, false), ""},
      {"rib_metres.stl", testing::StlBinary(rib_m), "units = \"m\""},
      {"antenna.glb", glb.Build(0), "node = \"rib\""},
  };

  const std::string still = " --at 1 --size 320x180 -o ";
  const fs::path reference = dir / "glb.png";
  const fs::path scene = dir / "glb.toml";
  testing::WriteText(scene, SceneWithRib("file = \"" + std::string(UNFURL_SOURCE_DIR) + "/assets/rib.glb\""));
  const RunResult r = RunUnfurl("still " + scene.string() + still + reference.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image expected = ReadPng(reference.string());
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.file);
    const fs::path mesh = dir / v.file;
    testing::WriteBytes(mesh.string(), v.bytes);
    const fs::path variant_scene = dir / (v.file + ".toml");
    testing::WriteText(variant_scene, SceneWithRib("file = \"" + mesh.string() + "\"\n" + v.keys));
    const fs::path picture = dir / (v.file + ".png");
    const RunResult run = RunUnfurl("still " + variant_scene.string() + still + picture.string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    // the same triangles in the same places, normals made again from a 30-degree crease as the
    // parts' builder made them: at most a few pixels a shade apart, from normals a float ulp off
    // (measured: pixel for pixel the same)
    const DiffResult diff = CompareImages(expected, ReadPng(picture.string()), DiffOptions{2.0 / 255.0, 0.05});
    EXPECT_TRUE(diff.passed) << diff.Summary(2.0 / 255.0);
  }
  // and the comparison can tell: the whole assembly, block and the rib node's offset included, is
  // not the rib
  const fs::path whole_scene = dir / "whole.toml";
  testing::WriteText(whole_scene, SceneWithRib("file = \"" + (dir / "antenna.glb").string() + "\""));
  const RunResult whole = RunUnfurl("still " + whole_scene.string() + still + (dir / "whole.png").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_GT(CompareImages(expected, ReadPng((dir / "whole.png").string()), DiffOptions{2.0 / 255.0, 0.05}).failing_percent, 5.0);
}

}  // namespace
}  // namespace unfurl
