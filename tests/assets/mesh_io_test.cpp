// Tests of mesh import and glb export: round trips of every generated part, deterministic bytes,
// every format a CAD user exports (written here), node selection, units and creased normals.
// The bad files' messages: mesh_io_bad_files_test.cpp.
#include "assets/mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "assets/mesh_files.h"
#include "assets/thesis_parts.h"

namespace unfurl {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "assets" /
      // a folder per test: ctest runs the tests in parallel, and tests write files of the same name
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "." +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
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

using testing::Cube;
using testing::Cylinder;
using testing::FaceNormal;
using testing::GlbBuilder;

MeshSelection Select(const std::string& node, double mm_per_unit = 1.0, double crease_deg = 30.0) {
  return MeshSelection{node, SourceLoc{"test.toml", 7, 8}, mm_per_unit, crease_deg};
}

TriangleMesh Read(const std::string& path, const MeshSelection& selection = MeshSelection{}) {
  return ImportMesh(path, SourceLoc{"test.toml", 5, 8}, selection);
}

// the largest angle, in degrees, between a corner's normal and its face's
double WorstFlatness(const TriangleMesh& mesh) {
  double worst = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3f face = FaceNormal(mesh, t);
    for (std::size_t k = 0; k < 3; ++k) {
      const float cos = std::clamp(mesh.normals[mesh.indices[3 * t + k]].dot(face), -1.0f, 1.0f);
      worst = std::max(worst, std::acos(static_cast<double>(cos)) * 180.0 / 3.14159265358979);
    }
  }
  return worst;
}

void ExpectBounds(const TriangleMesh& mesh, const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  const Eigen::AlignedBox3f box = mesh.Bounds();
  EXPECT_LT((box.min() - min).cwiseAbs().maxCoeff(), 1e-4f) << box.min().transpose();
  EXPECT_LT((box.max() - max).cwiseAbs().maxCoeff(), 1e-4f) << box.max().transpose();
}

// The same cube in every format a CAD tool exports: 12 triangles, flat faces (24 vertices), the
// corners where they were written.
TEST(MeshIoFormats, ACubeReadsTheSameFromEveryFormat) {
  const TriangleMesh cube = Cube(10.0f);
  GlbBuilder glb;
  glb.AddNode("cube", "\"mesh\":" + std::to_string(glb.AddMesh("cube", {cube})));
  const std::map<std::string, std::string> files = {
      {"cube_binary.stl", testing::StlBinary(cube)}, {"cube_ascii.stl", testing::StlAscii(cube)},
      {"cube.obj", testing::Obj(cube)},              {"cube_ascii.ply", testing::Ply(cube, false)},
      {"cube_binary.ply", testing::Ply(cube, true)}, {"cube.glb", glb.Build(0)}};
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    const std::string path = TempPath(name);
    WriteFile(path, bytes);
    const TriangleMesh back = Read(path);
    EXPECT_EQ(back.triangle_count(), 12u);
    EXPECT_EQ(back.vertex_count(), 24u);
    ExpectBounds(back, Eigen::Vector3f::Zero(), Eigen::Vector3f::Constant(10.0f));
    EXPECT_LT(WorstFlatness(back), 1e-3);
    // every corner sits where one was written
    for (const Eigen::Vector3f& p : back.positions_mm) {
      EXPECT_TRUE((p.array() == 0.0f || p.array() == 10.0f).all()) << p.transpose();
    }
  }
}

TEST(MeshIoFormats, UnitsScaleToMillimetres) {
  const std::string path = TempPath("unit_cube.stl");
  WriteFile(path, testing::StlBinary(Cube(1.0f)));
  for (const auto& [unit, mm] : {std::pair<const char*, double>{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}}) {
    SCOPED_TRACE(unit);
    const TriangleMesh back = Read(path, Select("", mm));
    ExpectBounds(back, Eigen::Vector3f::Zero(), Eigen::Vector3f::Constant(static_cast<float>(mm)));
  }
}

// STL's normals are one a facet: generated again, a fine cylinder's wall shades smooth (each
// corner's normal radial) while its caps and the cube's faces stay flat.
TEST(MeshIoNormals, FineCylinderFromStlIsSmoothAndItsCapsFlat) {
  const std::string path = TempPath("cylinder.stl");
  WriteFile(path, testing::StlBinary(Cylinder(20.0f, 50.0f, 96)));
  const TriangleMesh back = Read(path);
  // two rings of the wall, two rings and a centre for each cap
  EXPECT_EQ(back.vertex_count(), 2u * 96 + 2u * (96 + 1));
  for (std::size_t t = 0; t < back.triangle_count(); ++t) {
    const bool wall = std::abs(FaceNormal(back, t).z()) < 0.5f;
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = back.positions_mm[back.indices[3 * t + k]];
      const Eigen::Vector3f& n = back.normals[back.indices[3 * t + k]];
      if (wall) {
        const Eigen::Vector3f radial = Eigen::Vector3f(p.x(), p.y(), 0.0f).normalized();
        EXPECT_GT(n.dot(radial), 1.0f - 1e-5f) << p.transpose();
      } else {
        EXPECT_GT(std::abs(n.z()), 1.0f - 1e-6f) << p.transpose();
      }
    }
  }
}

TEST(MeshIoNormals, CreaseAngleDecidesWhatIsSmooth) {
  // 12 facets round: 30 degrees between neighbours, so a crease of 20 keeps them flat, 40 smooths
  const std::string path = TempPath("dodecagon.stl");
  WriteFile(path, testing::StlAscii(Cylinder(20.0f, 50.0f, 12)));
  EXPECT_LT(WorstFlatness(Read(path, Select("", 1.0, 20.0))), 1e-3);
  // each wall corner halfway between its two facets
  EXPECT_NEAR(WorstFlatness(Read(path, Select("", 1.0, 40.0))), 15.0, 1e-3);
  const TriangleMesh smooth = Read(path, Select("", 1.0, 40.0));
  double wall_worst = 0;
  for (std::size_t t = 0; t < smooth.triangle_count(); ++t) {
    if (std::abs(FaceNormal(smooth, t).z()) > 0.5f) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      wall_worst = std::max(wall_worst, static_cast<double>(std::abs(smooth.normals[smooth.indices[3 * t + k]].z())));
    }
  }
  EXPECT_LT(wall_worst, 1e-6);  // and not bent toward a cap: the rim stays sharp
  // 0 shades every facet flat, 180 rounds even the cube's edges
  EXPECT_LT(WorstFlatness(Read(path, Select("", 1.0, 0.0))), 1e-3);
  const std::string cube = TempPath("round_cube.stl");
  WriteFile(cube, testing::StlBinary(Cube(1.0f)));
  EXPECT_EQ(Read(cube, Select("", 1.0, 180.0)).vertex_count(), 8u);
}

TEST(MeshIoNormals, AFilesOwnNormalsAreKept) {
  // an OBJ whose every normal points up: the file's choice, kept (only STL's facet normals are not)
  TriangleMesh cube = Cube(1.0f);
  cube.normals.assign(cube.vertex_count(), Eigen::Vector3f::UnitZ());
  const std::string path = TempPath("up_normals.obj");
  WriteFile(path, testing::Obj(cube, true));
  const TriangleMesh back = Read(path);
  for (const Eigen::Vector3f& n : back.normals) EXPECT_LT((n - Eigen::Vector3f::UnitZ()).norm(), 1e-6f);
}

// An assembly in one file: a plate node with two meshes and a pin below it, a spare node with
// nothing, each placed by its node's transform; the parts take nodes of it.
class AssemblyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    TriangleMesh second = Cube(10.0f);
    for (Eigen::Vector3f& p : second.positions_mm) p.x() += 20.0f;
    GlbBuilder glb;
    const int plate = glb.AddMesh("plate", {Cube(10.0f), second});
    const int pin = glb.AddMesh("pin", {Cylinder(2.0f, 10.0f, 16)});
    // a quarter turn about x: the pin's axis z comes to -y
    glb.AddNode("assembly", "\"children\":[1,3],\"translation\":[1000,0,0]");
    glb.AddNode("base", "\"mesh\":" + std::to_string(plate) + ",\"children\":[2],\"translation\":[0,0,5]");
    glb.AddNode("arm", "\"mesh\":" + std::to_string(pin) +
                           ",\"translation\":[5,0,0],\"rotation\":[0.70710678,0,0,0.70710678]");
    glb.AddNode("spare", "");
    path_ = TempPath("assembly.glb");
    WriteFile(path_, glb.Build(0));
  }
  std::string path_;
};

TEST_F(AssemblyTest, NodeNamesInFileOrder) {
  EXPECT_EQ(MeshFile::Read(path_, SourceLoc{"test.toml", 1, 1})->NodeNames(),
            (std::vector<std::string>{"assembly", "base", "arm", "spare"}));
}

TEST_F(AssemblyTest, ANodeComesInItsOwnFrame) {
  const TriangleMesh arm = Read(path_, Select("arm"));
  EXPECT_EQ(arm.name, "arm");
  ExpectBounds(arm, Eigen::Vector3f(-2, -2, 0), Eigen::Vector3f(2, 2, 10));
}

TEST_F(AssemblyTest, ANodeBringsItsMeshesAndItsChildrenPlacedByTheirTransforms) {
  const TriangleMesh base = Read(path_, Select("base"));
  const TriangleMesh arm = Read(path_, Select("arm"));
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(base.triangle_count(), 12u + 12u + arm.triangle_count());
  // the two cubes at x in [0, 30], the pin turned down along -y, 5 mm along x
  ExpectBounds(base, Eigen::Vector3f(0, -10, -2), Eigen::Vector3f(30, 10, 10));
  // base's own translation is left out, arm's is in: the pin's axis point (0,0,0) lands at (5,0,0)
  const Eigen::Vector3f tip(5.0f, -10.0f, 0.0f);
  bool found = false;
  for (const Eigen::Vector3f& p : base.positions_mm) found |= (p - tip).norm() < 1e-4f;
  EXPECT_TRUE(found);
}

TEST_F(AssemblyTest, TheWholeFileKeepsEveryTransformFromTheRoot) {
  const TriangleMesh all = Read(path_);
  ExpectBounds(all, Eigen::Vector3f(1000, -10, 3), Eigen::Vector3f(1030, 10, 15));
  // and units scale the transforms' translations too
  const TriangleMesh cm = Read(path_, Select("", 10.0));
  ExpectBounds(cm, Eigen::Vector3f(10000, -100, 30), Eigen::Vector3f(10300, 100, 150));
}

TEST(MeshIoNodes, AMirroringNodeKeepsTheFacesOutward) {
  GlbBuilder glb;
  glb.AddNode("mirrored", "\"mesh\":" + std::to_string(glb.AddMesh("cube", {Cube(2.0f)})) + ",\"scale\":[-1,1,1]");
  const std::string path = TempPath("mirrored.glb");
  WriteFile(path, glb.Build(0));
  const TriangleMesh back = Read(path);
  ExpectBounds(back, Eigen::Vector3f(-2, 0, 0), Eigen::Vector3f(0, 2, 2));
  const Eigen::Vector3f centre(-1, 1, 1);
  for (std::size_t t = 0; t < back.triangle_count(); ++t) {
    const Eigen::Vector3f& p = back.positions_mm[back.indices[3 * t]];
    EXPECT_GT(FaceNormal(back, t).dot(p - centre), 0.0f);
    EXPECT_GT(back.normals[back.indices[3 * t]].dot(p - centre), 0.0f);
  }
}

TEST(MeshIoNodes, ObjObjectsAreNodes) {
  const std::string path = TempPath("two_objects.obj");
  WriteFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\no first\nf 1 2 3\no second\nf 4 5 6\n");
  const TriangleMesh second = Read(path, Select("second"));
  EXPECT_EQ(second.triangle_count(), 1u);
  ExpectBounds(second, Eigen::Vector3f(5, 0, 0), Eigen::Vector3f(6, 1, 0));
  EXPECT_EQ(Read(path).triangle_count(), 2u);
}

TEST(MeshIoNodes, ColladaAssemblyNodesWithMatrices) {
  // one triangle twice, placed as a CAD tool's COLLADA export places instances: by node matrices;
  // the file's own unit and up axis are not applied (the part's `units` say what they are)
  const std::string path = TempPath("assembly.dae");
  WriteFile(path, R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos"><float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="left" name="left"><matrix>1 0 0 -10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#tri"/></node>
      <node id="right" name="right"><matrix>2 0 0 10 0 2 0 0 0 0 2 0 0 0 0 1</matrix>
        <instance_geometry url="#tri"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const TriangleMesh right = Read(path, Select("right"));
  EXPECT_EQ(right.triangle_count(), 1u);
  ExpectBounds(right, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 0));
  const TriangleMesh both = Read(path);
  EXPECT_EQ(both.triangle_count(), 2u);
  EXPECT_NEAR(both.Bounds().min().x(), -10.0f, 1e-4f);
  EXPECT_NEAR(both.Bounds().max().x(), 12.0f, 1e-4f);
}
}  // namespace
}  // namespace unfurl
