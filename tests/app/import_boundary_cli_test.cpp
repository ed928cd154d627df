// Mesh files that crashed or hung assimp (issue 14, item 11), as a user's part in `unfurl check`:
// each ends in exit 2 and one line naming the scene line and the file, or, for a file the import
// can do without, exit 0 and a warning. unfurl runs as a child under an 8 GB address-space limit
// and a 60 s kill, so the old crash shows as exit 134/139 and the old hang as 137.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "app/run_unfurl.h"
#include "assets/hostile_mesh_files.h"
#include "assets/mesh_files.h"

namespace unfurl {
namespace {

using testing::RunResult;

struct Checked {
  RunResult result;
  std::string scene;  // the scene file's path
  std::string mesh;   // the mesh file's path
};

// `unfurl check` on a scene whose one part reads file `name` (line 3, column 8) of a folder that
// `make` fills; ulimit -v 8000000 and a kill after 60 s, as issue 14 runs its reproducers
template <typename Make>
Checked CheckPart(const std::string& name, Make make) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path dir = testing::ScratchDir("import_boundary_cli_" + test);
  make(dir);
  Checked c;
  c.mesh = (dir / name).string();
  c.scene = testing::WriteText(dir / "s.toml", "[[part]]\nname = \"user part\"\nfile = \"" + name +
                                                   "\"\nbody = \"hub\"\n");
  // RunUnfurl's environment goes before the program through env(1), which runs what follows it
  c.result = testing::RunUnfurl("check " + c.scene, "UNFURL_TEST=1 prlimit --as=8192000000 timeout -s KILL 60");
  return c;
}

// exit 2 and exactly one line, "<scene>:3:8: error: <mesh>: <what>..."
void ExpectError(const Checked& c, const std::string& what) {
  EXPECT_EQ(c.result.exit_code, 2) << c.result.err;
  const std::string prefix = c.scene + ":3:8: error: " + c.mesh + ": " + what;
  EXPECT_EQ(c.result.err.rfind(prefix, 0), 0u) << c.result.err;
  EXPECT_EQ(std::count(c.result.err.begin(), c.result.err.end(), '\n'), 1) << c.result.err;
}

TEST(ImportBoundaryCli, ANodeChain20000DeepIsAnImporterCrashNotOurs) {
  const Checked c = CheckPart("deep.gltf", [](const std::filesystem::path& dir) {
    testing::WriteBytes((dir / "deep.gltf").string(), testing::DeepGltf(20000));
  });
  ExpectError(c, "mesh import failed: the importer crashed (SIGSEGV)\n");
}

TEST(ImportBoundaryCli, A3mfWhoseRelsNameAMissingModelIsAnAssertWithItsText) {
  const Checked c = CheckPart("missing.3mf", [](const std::filesystem::path& dir) {
    testing::WriteBytes((dir / "missing.3mf").string(), testing::ThreeMfWithoutModel());
  });
  ExpectError(c, "mesh import failed: the importer crashed (SIGABRT: ai_assert failure in ");
  EXPECT_NE(c.result.err.find("D3MFOpcPackage.cpp"), std::string::npos) << c.result.err;
}

TEST(ImportBoundaryCli, A3mfZipBombIsRefusedBeforeItInflates) {
  // 10 GiB of zeros in 10 MB: its directory says so, and the import would need four times that
  const Checked c = CheckPart("bomb.3mf", [](const std::filesystem::path& dir) {
    testing::WriteBytes((dir / "bomb.3mf").string(), testing::ThreeMfZipBomb(10));
  });
  ExpectError(c, "reading this mesh needs about 40.0 GiB of memory, more than the ");
}

TEST(ImportBoundaryCli, AGltfBufferNamingAFifoIsRefusedNotWaitedOn) {
  const Checked c = CheckPart("fifo.gltf", [](const std::filesystem::path& dir) {
    testing::MakeFifo(dir / "buffer.bin");
    testing::WriteBytes((dir / "fifo.gltf").string(), testing::DeepGltf(1, "buffer.bin"));
  });
  ExpectError(c, "mesh import failed: GLTF: could not open referenced file \"buffer.bin\" (buffer.bin is a FIFO; "
                 "only regular files are read)\n");
}

TEST(ImportBoundaryCli, AnObjMtllibNamingAFifoIsSkippedWithAWarning) {
  const Checked c = CheckPart("part.obj", [](const std::filesystem::path& dir) {
    testing::MakeFifo(dir / "part.mtl");
    testing::WriteBytes((dir / "part.obj").string(), testing::ObjWithMtllib("part.mtl"));
  });
  EXPECT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.result.err, c.scene + ":3:8: warning: " + c.mesh +
                              ": skipped a file it names: part.mtl is a FIFO (only regular files are read)\n");
  EXPECT_NE(c.result.out.find("1 part (1 triangle drawn)"), std::string::npos) << c.result.out;
}

TEST(ImportBoundaryCli, AnOrdinaryFileStillImportsAsBefore) {
  const Checked c = CheckPart("cube.stl", [](const std::filesystem::path& dir) {
    testing::WriteBytes((dir / "cube.stl").string(), testing::StlBinary(testing::Cube(10.0f)));
  });
  EXPECT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.result.err, "");
  EXPECT_NE(c.result.out.find("1 part (12 triangles drawn)"), std::string::npos) << c.result.out;
}

}  // namespace
}  // namespace unfurl
