// Every kind of bad mesh file, written here, and the exact one-line message each gets: missing,
// empty, truncated, corrupt, holding no mesh, non-finite vertices, indices out of range, a node not
// in the file, a header claiming more than the file or the memory holds; and the warning for
// degenerate triangles. None may crash or leak; under AddressSanitizer, in a build of its own:
//   flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
//   cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS=$flags"
//   cmake --build build-asan --target mesh_io_bad_files_test import_cli_test
//   export LSAN_OPTIONS=suppressions=$PWD/tests/assets/lsan_assimp.supp  # assimp's own leaks
//   build-asan/mesh_io_bad_files_test && build-asan/import_cli_test
#include "assets/mesh_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "assets/mesh_files.h"
#include "assets/mesh_precheck.h"
#include "core/warning.h"

namespace unfurl {
namespace {

using testing::Append;
using testing::Cube;
using testing::GlbBuilder;

const SourceLoc kFileLoc{"scenes/s.toml", 12, 8};
const SourceLoc kNodeLoc{"scenes/s.toml", 13, 8};
const std::string kAt = "scenes/s.toml:12:8: error: ";
const std::string kAtNode = "scenes/s.toml:13:8: error: ";

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "bad_meshes" /
      // a folder per test: ctest runs the tests in parallel, and tests write files of the same name
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "." +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string Write(const std::string& name, const std::string& bytes) {
  const std::string path = TempPath(name);
  testing::WriteBytes(path, bytes);
  return path;
}

// the message of the InputError that importing `path` throws
std::string ImportError(const std::string& path, const std::string& node = "",
                        std::uint64_t memory_bytes = 0) {
  try {
    MeshFile::Read(path, kFileLoc, memory_bytes)->Extract(MeshSelection{node, kNodeLoc, 1.0, 30.0}, kFileLoc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// a message that starts with `prefix` and has assimp's words after it, on one line
void ExpectAssimpText(const std::string& message, const std::string& prefix) {
  ASSERT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_GT(message.size(), prefix.size()) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// a glb of a root node and two children: the first holds a cube (mesh 0), the second is `second_json`
std::string RootAndTwoChildren(const std::string& root, const std::string& first, const std::string& second,
                               const std::string& second_json) {
  GlbBuilder glb;
  glb.AddMesh("cube", {Cube(1.0f)});
  glb.AddNode(root, "\"children\":[1,2]");
  glb.AddNode(first, "\"mesh\":0");
  glb.AddNode(second, second_json);
  return glb.Build(0);
}

std::string BinaryStlHeader(std::uint32_t count) {
  std::string bytes(80, ' ');
  bytes.replace(0, 10, "unfurl bad");
  Append(&bytes, count);
  return bytes;
}

TEST(MeshIoBadFiles, MissingFileIsCannotOpen) {
  const std::string path = TempPath("no_such_part.glb");
  std::filesystem::remove(path);
  EXPECT_EQ(ImportError(path), kAt + path + ": cannot open mesh file");
}

TEST(MeshIoBadFiles, DirectoryIsCannotOpen) {
  const std::string path = TempPath("a_folder.glb");
  std::filesystem::create_directories(path);
  EXPECT_EQ(ImportError(path), kAt + path + ": cannot open mesh file");
}

TEST(MeshIoBadFiles, GarbageKeepsAssimpsText) {
  const std::string path = Write("garbage.glb", std::string("\x01\x02\x03 this is not a mesh \xff\xfe", 26));
  // assimp's own words follow, whatever they are in this version
  ExpectAssimpText(ImportError(path), kAt + path + ": mesh import failed: ");
}

TEST(MeshIoBadFiles, FileWithNoTrianglesSaysSo) {
  const std::string path = Write("lines_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_EQ(ImportError(path), kAt + path + ": file holds no triangles");
}

TEST(MeshIoBadFiles, VertexOnlyFileHoldsNoTriangles) {
  const std::string path = Write("vertex_only.obj", "# one vertex and no face\nv 0.0 0.0 0.0\n");
  EXPECT_EQ(ImportError(path), kAt + path + ": file holds no triangles");
}

TEST(MeshIoBadFiles, EmptyFile) {
  const std::string path = Write("empty.stl", "");
  EXPECT_EQ(ImportError(path), kAt + path + ": mesh file is empty");
}

TEST(MeshIoBadFiles, TruncatedBinaryStl) {
  const std::string whole = testing::StlBinary(Cube(1.0f));
  const std::string path = Write("truncated.stl", whole.substr(0, 300));
  EXPECT_EQ(ImportError(path), kAt + path +
                                   ": binary STL header declares 12 triangles (684 bytes) but the file has "
                                   "300 bytes: truncated or corrupt");
  const std::string stub = Write("stub.stl", "\x01\x02\x03");
  EXPECT_EQ(ImportError(stub), kAt + stub + ": binary STL needs an 84-byte header but the file has 3 bytes: "
                                            "truncated or corrupt");
}

TEST(MeshIoBadFiles, TruncatedGlb) {
  GlbBuilder glb;
  glb.AddNode("cube", "\"mesh\":" + std::to_string(glb.AddMesh("cube", {Cube(1.0f)})));
  const std::string whole = glb.Build(0);
  const std::string path = Write("truncated.glb", whole.substr(0, 100));
  EXPECT_EQ(ImportError(path), kAt + path + ": binary glTF header declares " + std::to_string(whole.size()) +
                                   " bytes but the file has 100 bytes: truncated or corrupt");
}

TEST(MeshIoBadFiles, TruncatedBinaryPly) {
  const std::string whole = testing::Ply(Cube(1.0f), true);
  const std::size_t header = whole.find("end_header\n") + 11;
  // 8 vertices of 12 bytes and 12 faces of at least their count's byte: 108 bytes at least
  const std::string path = Write("truncated.ply", whole.substr(0, header + 50));
  EXPECT_EQ(ImportError(path), kAt + path + ": PLY header declares 8 'vertex', 12 'face' elements (at least 108 "
                                            "bytes) but the file has 50 bytes after the header: truncated or corrupt");
  // cut where the lower bound cannot tell: assimp's validation finds the faces' indices gone
  const std::string late = Write("truncated_late.ply", whole.substr(0, whole.size() - 20));
  ExpectAssimpText(ImportError(late), kAt + late + ": mesh import failed: ");
}

TEST(MeshIoBadFiles, CorruptFilesKeepAssimpsText) {
  // a glb whose header is right and whose JSON is not
  std::string glb;
  const std::string json = "{ this is not json }";
  Append(&glb, std::uint32_t{0x46546C67});
  Append(&glb, std::uint32_t{2});
  Append(&glb, static_cast<std::uint32_t>(20 + json.size()));
  Append(&glb, static_cast<std::uint32_t>(json.size()));
  Append(&glb, std::uint32_t{0x4E4F534A});
  glb += json;
  const std::string glb_path = Write("bad_json.glb", glb);
  ExpectAssimpText(ImportError(glb_path), kAt + glb_path + ": mesh import failed: ");
  // a PLY with a broken header, an OBJ of noise
  const std::string ply = Write("bad_header.ply", "ply\nformat ascii 1.0\nelement vertex three\nend_header\n");
  ExpectAssimpText(ImportError(ply), kAt + ply + ": mesh import failed: ");
  const std::string endless = Write("endless_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");
  EXPECT_EQ(ImportError(endless), kAt + endless + ": PLY header has no end_header line: truncated or corrupt");
  const std::string unreadable = Write("endless_unreadable.ply", "ply\nformat ascii 1.0\nelement vertex x\n");
  EXPECT_EQ(ImportError(unreadable), kAt + unreadable + ": PLY header has no end_header line: truncated or corrupt");
  // a parse error that quotes the rest of the file is cut short
  std::string long_text = "solid long\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex x";
  for (int i = 0; i < 100; ++i) long_text += " 1 2 3\n";
  const std::string stl = Write("long_error.stl", long_text);
  const std::string message = ImportError(stl);
  const std::string prefix = kAt + stl + ": mesh import failed: ";
  ExpectAssimpText(message, prefix);
  EXPECT_EQ(message.size(), prefix.size() + 240 + 3) << message;
  EXPECT_EQ(message.substr(message.size() - 3), "...");
  const std::string dae = Write("bad.dae", "<?xml version=\"1.0\"?><COLLADA><library_geometries><geometry>");
  ExpectAssimpText(ImportError(dae), kAt + dae + ": mesh import failed: ");
}

TEST(MeshIoBadFiles, FileWithNoMesh) {
  GlbBuilder glb;
  glb.AddNode("empty", "");
  const std::string path = Write("no_mesh.glb", glb.Build(0));
  EXPECT_EQ(ImportError(path), kAt + path + ": file holds no mesh");
}

TEST(MeshIoBadFiles, NodeWithNoMesh) {
  const std::string path = Write("bare_node.glb", RootAndTwoChildren("root", "cube", "bare", ""));
  EXPECT_EQ(ImportError(path, "bare"), kAtNode + path + ": node 'bare' holds no mesh");
}

TEST(MeshIoBadFiles, NonFiniteVertices) {
  const std::string nan_obj = Write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  EXPECT_EQ(ImportError(nan_obj), kAt + nan_obj + ": mesh 'defaultobject' vertex 2 is not finite (nan, 1, 0)");
  const std::string inf_ply = Write("inf.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                               "property float y\nproperty float z\nelement face 1\nproperty list "
                                               "uchar int vertex_indices\nend_header\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(ImportError(inf_ply), kAt + inf_ply + ": mesh 0 vertex 1 is not finite (1, 0, inf)");
  // binary STL: the bits of a NaN in a facet's second corner
  TriangleMesh triangle;
  triangle.positions_mm = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.indices = {0, 1, 2};
  std::string stl = testing::StlBinary(triangle);
  const std::uint32_t nan_bits = 0x7fc00000;
  std::memcpy(&stl[84 + 12 + 12 + 4], &nan_bits, 4);
  const std::string stl_path = Write("nan.stl", stl);
  const std::string message = ImportError(stl_path);
  EXPECT_EQ(message.substr(0, kAt.size() + stl_path.size()), kAt + stl_path) << message;
  EXPECT_NE(message.find(" vertex 1 is not finite (1, nan, 0)"), std::string::npos) << message;
}

TEST(MeshIoBadFiles, IndicesOutOfRange) {
  // OBJ and PLY: assimp's loader or its validation says so, in its words
  const std::string obj = Write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  ExpectAssimpText(ImportError(obj), kAt + obj + ": mesh import failed: ");
  EXPECT_NE(ImportError(obj).find("out of range"), std::string::npos) << ImportError(obj);
  const std::string ply = Write("bad_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                 "property float y\nproperty float z\nelement face 1\nproperty list "
                                                 "uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  ExpectAssimpText(ImportError(ply), kAt + ply + ": mesh import failed: ");
  EXPECT_NE(ImportError(ply).find("out of range"), std::string::npos) << ImportError(ply);
  // glb: an index past the three vertices
  TriangleMesh bad;
  bad.positions_mm = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad.indices = {0, 1, 7};
  GlbBuilder glb;
  glb.AddNode("bad", "\"mesh\":" + std::to_string(glb.AddMesh("bad", {bad})));
  const std::string glb_path = Write("bad_index.glb", glb.Build(0));
  ExpectAssimpText(ImportError(glb_path), kAt + glb_path + ": mesh import failed: ");
}

TEST(MeshIoBadFiles, NodeNotInTheFileListsItsNodesAndSuggestsTheNearest) {
  const std::string path = Write("nodes.glb", RootAndTwoChildren("assembly", "rib", "hub", "\"mesh\":0"));
  EXPECT_EQ(ImportError(path, "rbi"),
            kAtNode + path + ": no node named 'rbi'; did you mean 'rib'? (the file's nodes: assembly, rib, hub)");
  EXPECT_EQ(ImportError(path, "reflector"),
            kAtNode + path + ": no node named 'reflector' (the file's nodes: assembly, rib, hub)");
}

TEST(MeshIoBadFiles, NodeNameThatIsNotUnique) {
  const std::string path =
      Write("two_bolts.glb", RootAndTwoChildren("assembly", "bolt", "bolt", "\"mesh\":0,\"translation\":[5,0,0]"));
  EXPECT_EQ(ImportError(path, "bolt"), kAtNode + path + ": 2 nodes are named 'bolt'; 'node' must pick one");
}

TEST(MeshIoBadFiles, BinaryStlHeaderClaimingBillionsOfTriangles) {
  const std::string path = Write("billions.stl", BinaryStlHeader(0xFFFFFFFFu));
  EXPECT_EQ(ImportError(path), kAt + path +
                                   ": binary STL header declares 4294967295 triangles (214748364834 bytes) but "
                                   "the file has 84 bytes: truncated or corrupt");
  // a count whose size, computed in 32 bits as assimp does, wraps round to the file's 88 bytes
  const std::string wrap = Write("wraps.stl", BinaryStlHeader(85899346u) + std::string(4, '\0'));
  EXPECT_EQ(ImportError(wrap), kAt + wrap +
                                   ": binary STL header declares 85899346 triangles (4294967384 bytes) but the "
                                   "file has 88 bytes: truncated or corrupt");
}

TEST(MeshIoBadFiles, PlyHeaderClaimingBillionsOfVertices) {
  const std::string header = "element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string binary = Write("billions_binary.ply", "ply\nformat binary_little_endian 1.0\n" + header +
                                                              std::string(36, '\0'));
  EXPECT_EQ(ImportError(binary), kAt + binary +
                                     ": PLY header declares 4000000000 'vertex', 1 'face' elements (at least "
                                     "48000000001 bytes) but the file has 36 bytes after the header: truncated "
                                     "or corrupt");
  const std::string ascii = Write("billions_ascii.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0\n");
  EXPECT_EQ(ImportError(ascii), kAt + ascii +
                                    ": PLY header declares 4000000000 'vertex', 1 'face' elements (at least "
                                    "24000000002 bytes) but the file has 6 bytes after the header: truncated or "
                                    "corrupt");
}

TEST(MeshIoBadFiles, MeshTooLargeForTheMemory) {
  // a whole, honest file, and less memory than reading it takes: 684 bytes and 12 triangles of 448
  const std::string path = Write("cube.stl", testing::StlBinary(Cube(1.0f)));
  EXPECT_EQ(ImportError(path, "", 1000),
            kAt + path + ": reading this mesh needs about 5.9 KiB of memory, more than the 1000 bytes available");
  EXPECT_EQ(ImportError(path, "", 1 << 20), "(no error)");
  EXPECT_GT(AvailableMemoryBytes(), 0u);
}

TEST(MeshIoBadFiles, DegenerateTrianglesAreDroppedWithAWarning) {
  // a good triangle, one with a corner repeated, one with its corners in a line
  const std::string path = Write("degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 1\nf 1 2 4\n");
  std::vector<std::string> warnings;
  const ScopedWarningSink sink([&](const std::string& line) { warnings.push_back(line); });
  const TriangleMesh mesh = ImportMesh(path, kFileLoc);
  EXPECT_EQ(mesh.triangle_count(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "scenes/s.toml:12:8: warning: " + path +
                             ": dropped 2 degenerate triangles (zero area or a repeated vertex) of 3");
  // nothing but degenerate ones
  const std::string flat = Write("all_degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  EXPECT_EQ(ImportError(flat), kAt + flat + ": file holds no triangles (all 2 are degenerate)");
}

}  // namespace
}  // namespace unfurl
