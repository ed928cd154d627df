// A user's own CAD file in a scene, through build/unfurl check: each kind of bad file exits 2 with
// one line naming the scene line and the file; degenerate triangles are a warning on that line.
// None of these needs a GL context.
#include <gtest/gtest.h>

#include <string>

#include "app/run_unfurl.h"
#include "assets/mesh_files.h"

namespace unfurl {
namespace {

using testing::RunResult;

struct Checked {
  RunResult result;
  std::string scene;  // the scene file's path
  std::string mesh;   // the mesh file's path
};

// `unfurl check` on a scene whose one part reads `bytes` as file `name` (line 3, column 8), with
// more [[part]] keys from line 5 on
Checked CheckPart(const std::string& name, const std::string& bytes, const std::string& more_keys = "") {
  // a folder of its own per test and file: ctest runs tests in parallel, and two use the same name
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path dir =
      testing::ScratchDir("import_cli_" + test + "_" + std::filesystem::path(name).stem().string());
  Checked c;
  c.mesh = (dir / name).string();
  if (bytes != "(none)") testing::WriteBytes(c.mesh, bytes);
  c.scene = testing::WriteText(dir / "s.toml", "[[part]]\nname = \"user part\"\nfile = \"" + name +
                                                   "\"\nbody = \"hub\"\n" + more_keys);
  c.result = testing::RunUnfurl("check " + c.scene);
  return c;
}

// exit 2 and exactly this line on stderr, "<scene>:<line>:8: error: <mesh>: <what>"
void ExpectError(const Checked& c, const std::string& what, int line = 3) {
  EXPECT_EQ(c.result.exit_code, 2);
  EXPECT_EQ(c.result.err, c.scene + ":" + std::to_string(line) + ":8: error: " + c.mesh + ": " + what + "\n");
}

// exit 2 and one line that begins with "<scene>:3:8: error: <mesh>: mesh import failed: " and goes
// on in assimp's words
void ExpectAssimpError(const Checked& c) {
  EXPECT_EQ(c.result.exit_code, 2);
  const std::string prefix = c.scene + ":3:8: error: " + c.mesh + ": mesh import failed: ";
  EXPECT_EQ(c.result.err.rfind(prefix, 0), 0u) << c.result.err;
  EXPECT_GT(c.result.err.size(), prefix.size() + 1) << c.result.err;
  EXPECT_EQ(std::count(c.result.err.begin(), c.result.err.end(), '\n'), 1) << c.result.err;
}

std::string CubeGlb() {
  testing::GlbBuilder glb;
  const int cube = glb.AddMesh("cube", {testing::Cube(10.0f)});
  glb.AddNode("assembly", "\"children\":[1]");
  glb.AddNode("bracket", "\"mesh\":" + std::to_string(cube));
  return glb.Build(0);
}

TEST(ImportCliTest, AGoodFileWithANodeAndUnitsChecksOut) {
  const Checked c = CheckPart("bracket.glb", CubeGlb(), "node = \"bracket\"\nunits = \"cm\"\ncrease_deg = 20\n");
  EXPECT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.result.err, "");
  EXPECT_NE(c.result.out.find("1 part (12 triangles drawn)"), std::string::npos) << c.result.out;
}

TEST(ImportCliTest, MissingFile) {
  ExpectError(CheckPart("missing.stl", "(none)"), "cannot open mesh file");
}

TEST(ImportCliTest, EmptyFile) { ExpectError(CheckPart("empty.obj", ""), "mesh file is empty"); }

TEST(ImportCliTest, TruncatedFiles) {
  ExpectError(CheckPart("truncated.stl", testing::StlBinary(testing::Cube(1.0f)).substr(0, 300)),
              "binary STL header declares 12 triangles (684 bytes) but the file has 300 bytes: truncated or corrupt");
  const std::string glb = CubeGlb();
  ExpectError(CheckPart("truncated.glb", glb.substr(0, 64)),
              "binary glTF header declares " + std::to_string(glb.size()) +
                  " bytes but the file has 64 bytes: truncated or corrupt");
}

TEST(ImportCliTest, CorruptFiles) {
  // a glb whose header is whole and whose first chunk is noise
  std::string glb = "glTF";
  testing::Append(&glb, std::uint32_t{2});
  testing::Append(&glb, std::uint32_t{20});
  ExpectAssimpError(CheckPart("noise.glb", glb + "garbage!"));
  // a PLY header that never ends (assimp's reader would never return)
  ExpectError(CheckPart("corrupt.ply", "ply\nformat ascii 1.0\nelement vertex x\n"),
              "PLY header has no end_header line: truncated or corrupt");
}

TEST(ImportCliTest, FileWithNoMesh) {
  testing::GlbBuilder glb;
  glb.AddNode("empty", "");
  ExpectError(CheckPart("no_mesh.glb", glb.Build(0)), "file holds no mesh");
}

TEST(ImportCliTest, NonFiniteVertex) {
  ExpectError(CheckPart("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"),
              "mesh 'defaultobject' vertex 2 is not finite (0, inf, 0)");
}

TEST(ImportCliTest, IndexOutOfRange) {
  const Checked c = CheckPart("bad_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  ExpectAssimpError(c);
  EXPECT_NE(c.result.err.find("out of range"), std::string::npos) << c.result.err;
}

TEST(ImportCliTest, NodeNotInTheFile) {
  ExpectError(CheckPart("bracket.glb", CubeGlb(), "node = \"brackett\"\n"),
              "no node named 'brackett'; did you mean 'bracket'? (the file's nodes: assembly, bracket)", 5);
}

TEST(ImportCliTest, HeaderClaimingBillionsOfTriangles) {
  std::string stl(80, ' ');
  testing::Append(&stl, std::uint32_t{3000000000u});
  ExpectError(CheckPart("billions.stl", stl),
              "binary STL header declares 3000000000 triangles (150000000084 bytes) but the file has 84 bytes: "
              "truncated or corrupt");
}

TEST(ImportCliTest, DegenerateTrianglesAreAWarningOnTheFilesLine) {
  const Checked c = CheckPart("slivers.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 3 0 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.result.err, c.scene + ":3:8: warning: " + c.mesh +
                              ": dropped 1 degenerate triangle (zero area or a repeated vertex) of 2\n");
}

}  // namespace
}  // namespace unfurl
