// Tests of mesh import and glb export: round trips of every generated part, deterministic
// bytes, and the exact text of each import error.
#include "assets/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <array>
#include <fstream>
#include <map>
#include <string>

#include "assets/thesis_parts.h"

namespace unfurl {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "assets";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string ImportError(const std::string& path, const SourceLoc& blame) {
  try {
    ImportMesh(path, blame);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshIo, EveryPartRoundTripsThroughGlb) {
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    SCOPED_TRACE(part.file_stem);
    const std::vector<std::uint8_t> bytes = ExportGlb(part.mesh);
    const std::string path = TempPath(part.file_stem + ".glb");
    WriteFile(path, std::string(bytes.begin(), bytes.end()));

    const TriangleMesh back = ImportMesh(path, SourceLoc{"test.toml", 1, 1});
    EXPECT_EQ(back.vertex_count(), part.mesh.vertex_count());
    EXPECT_EQ(back.triangle_count(), part.mesh.triangle_count());
    EXPECT_EQ(back.name, part.mesh.name);
    const Eigen::AlignedBox3f a = part.mesh.Bounds();
    const Eigen::AlignedBox3f b = back.Bounds();
    EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), 1e-3f);
    EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), 1e-3f);
    // the normals travel in the file, so split vertices stay split: each vertex read back has
    // a vertex sent at the same position with the same normal (assimp renormalises, to 1e-6)
    ASSERT_EQ(back.normals.size(), back.positions_mm.size());
    std::map<std::array<float, 3>, std::vector<Eigen::Vector3f>> sent;
    for (std::size_t v = 0; v < part.mesh.vertex_count(); ++v) {
      const Eigen::Vector3f& p = part.mesh.positions_mm[v];
      sent[{p.x(), p.y(), p.z()}].push_back(part.mesh.normals[v]);
    }
    int unmatched = 0;
    for (std::size_t v = 0; v < back.vertex_count(); ++v) {
      const Eigen::Vector3f& p = back.positions_mm[v];
      const auto found = sent.find({p.x(), p.y(), p.z()});
      bool match = false;
      if (found != sent.end()) {
        for (const Eigen::Vector3f& n : found->second) match |= (n - back.normals[v]).norm() < 1e-5f;
      }
      if (!match) ++unmatched;
    }
    EXPECT_EQ(unmatched, 0);
  }
}

TEST(MeshIo, ExportIsDeterministic) {
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    SCOPED_TRACE(part.file_stem);
    EXPECT_EQ(ExportGlb(part.mesh), ExportGlb(part.mesh));
  }
  // and so is building the parts
  const std::vector<GeneratedPart> a = BuildThesisParts(ThesisPartDimensions{});
  const std::vector<GeneratedPart> b = BuildThesisParts(ThesisPartDimensions{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(ExportGlb(a[i].mesh), ExportGlb(b[i].mesh));
}

TEST(MeshIo, ObjWithoutNormalsGetsCreasedNormals) {
  // a unit cube with shared corners and no normals: a 30-degree crease keeps each face flat
  const std::string path = TempPath("cube.obj");
  WriteFile(path, R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)");
  const TriangleMesh cube = ImportMesh(path, SourceLoc{"test.toml", 1, 1});
  EXPECT_EQ(cube.triangle_count(), 12u);
  EXPECT_EQ(cube.vertex_count(), 24u);
  for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
    const Eigen::Vector3f& a = cube.positions_mm[cube.indices[3 * t]];
    const Eigen::Vector3f& b = cube.positions_mm[cube.indices[3 * t + 1]];
    const Eigen::Vector3f& c = cube.positions_mm[cube.indices[3 * t + 2]];
    const Eigen::Vector3f face = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(cube.normals[cube.indices[3 * t + k]].dot(face), 0.999f);
    }
  }
}

TEST(MeshIo, MissingFileIsCannotOpen) {
  const std::string path = TempPath("no_such_part.glb");
  std::filesystem::remove(path);
  EXPECT_EQ(ImportError(path, SourceLoc{"scenes/six_bar.toml", 12, 8}),
            "scenes/six_bar.toml:12:8: error: " + path + ": cannot open mesh file");
}

TEST(MeshIo, DirectoryIsCannotOpen) {
  const std::string path = TempPath("a_folder.glb");
  std::filesystem::create_directories(path);
  EXPECT_EQ(ImportError(path, SourceLoc{"scenes/six_bar.toml", 3, 0}),
            "scenes/six_bar.toml:3: error: " + path + ": cannot open mesh file");
}

TEST(MeshIo, GarbageKeepsAssimpsText) {
  const std::string path = TempPath("garbage.glb");
  WriteFile(path, std::string("\x01\x02\x03 this is not a mesh \xff\xfe", 26));
  const std::string prefix = "scenes/six_bar.toml:40:7: error: " + path + ": mesh import failed: ";
  const std::string message = ImportError(path, SourceLoc{"scenes/six_bar.toml", 40, 7});
  ASSERT_EQ(message.substr(0, prefix.size()), prefix) << message;
  // assimp's own words follow, whatever they are in this version
  EXPECT_GT(message.size(), prefix.size()) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(MeshIo, FileWithNoTrianglesSaysSo) {
  const std::string path = TempPath("lines_only.obj");
  WriteFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_EQ(ImportError(path, SourceLoc{"scenes/six_bar.toml", 9, 3}),
            "scenes/six_bar.toml:9:3: error: " + path + ": file holds no triangles");
}

TEST(MeshIo, VertexOnlyFileHoldsNoTriangles) {
  const std::string path = TempPath("vertex_only.obj");
  WriteFile(path, "# one vertex and no face\nv 0.0 0.0 0.0\n");
  EXPECT_EQ(ImportError(path, SourceLoc{"scenes/six_bar.toml", 9, 3}),
            "scenes/six_bar.toml:9:3: error: " + path + ": file holds no triangles");
}

}  // namespace
}  // namespace unfurl
