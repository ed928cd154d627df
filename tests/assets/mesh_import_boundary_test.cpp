// Tests of the importer's boundary: what a child that crashes, aborts, hangs, runs out of memory
// or answers garbage becomes in the parent, the limits it runs under, and MeshFile::Read on files
// that assimp survives but that break a rule of ours (a tree too deep, a file it may not open).
#include "assets/mesh_import_boundary.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <thread>

#include "assets/hostile_mesh_files.h"
#include "assets/mesh_files.h"
#include "assets/mesh_io.h"
#include "core/warning.h"

namespace unfurl {
namespace {

const SourceLoc kAt{"s.toml", 3, 8};
const std::string kPrefix = "s.toml:3:8: error: part.x: mesh import failed: ";

// the message of the InputError that running `body` under `limits` throws; "" if none
std::string FailureOf(const std::function<std::string()>& body, const ImportLimits& limits = ImportLimits{}) {
  try {
    RunIsolated(body, limits, "part.x", kAt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path Scratch() {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_tmp" / "mesh_import_boundary" /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RunIsolated, ReturnsWhatTheChildReturned) {
  const std::string big(3 << 20, 'x');  // more than a pipe holds: the parent reads as it comes
  EXPECT_EQ(RunIsolated([&] { return big; }, ImportLimits{}, "part.x", kAt), big);
}

TEST(RunIsolated, ACrashIsNamedBySignal) {
  EXPECT_EQ(FailureOf([]() -> std::string {
              std::raise(SIGSEGV);
              return "";
            }),
            kPrefix + "the importer crashed (SIGSEGV)");
}

TEST(RunIsolated, AnAbortKeepsTheLastLineTheChildWroteToStderr) {
  EXPECT_EQ(FailureOf([]() -> std::string {
              std::fputs("a warning\nai_assert failure in x.cpp(170): p != nullptr\n", stderr);
              std::abort();
            }),
            kPrefix + "the importer crashed (SIGABRT: ai_assert failure in x.cpp(170): p != nullptr)");
}

TEST(RunIsolated, AHangEndsAtTheDeadline) {
  ImportLimits limits;
  limits.time_s = 0.5;
  EXPECT_EQ(FailureOf(
                []() -> std::string {
                  while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
                },
                limits),
            kPrefix + "timed out after 0.5 s");
}

TEST(RunIsolated, MemoryBeyondTheBudgetIsRefusedAndNamed) {
  ImportLimits limits;
  limits.memory_bytes = std::uint64_t{64} << 20;
  EXPECT_EQ(FailureOf(
                [] {
                  std::string huge(std::size_t{256} << 20, 'x');
                  return huge.substr(0, 1);
                },
                limits),
            kPrefix + "needs more than 64 MiB");
  // within it, the same allocation is fine
  limits.memory_bytes = std::uint64_t{1} << 30;
  EXPECT_EQ(RunIsolated([] { return std::string(std::size_t{256} << 20, 'x').substr(0, 1); }, limits, "part.x", kAt), "x");
}

TEST(RunIsolated, TheChildHoldsFewDescriptorsAndWritesNoFile) {
  ImportLimits limits;
  limits.open_files = 16;
  const std::string opened = RunIsolated(
      [] {
        int n = 0;
        while (n < 100 && ::open("/proc/self/stat", O_RDONLY) >= 0) ++n;
        return std::to_string(n);
      },
      limits, "part.x", kAt);
  EXPECT_LE(std::stoi(opened), 16 - 4);  // stdin, stdout, stderr and the parent's socket are open
  const std::filesystem::path file = Scratch() / "written";
  EXPECT_EQ(FailureOf([&]() -> std::string {
              std::FILE* f = std::fopen(file.c_str(), "wb");
              std::fputs("x", f);
              std::fflush(f);
              return "";
            }),
            kPrefix + "the importer crashed (SIGXFSZ)");
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
}

TEST(RunIsolated, AnExitWithoutAnswerIsAFailure) {
  EXPECT_EQ(FailureOf([]() -> std::string { ::_exit(5); }), kPrefix + "the importer failed (exit 5)");
}

TEST(IsolatedWorker, OneChildAnswersRequestAfterRequestAndAFailureStartsAnother) {
  IsolatedWorker worker(
      [](const std::string& request) {
        if (request == "crash") std::raise(SIGSEGV);
        return request + " from " + std::to_string(::getpid());
      },
      ImportLimits{});
  const std::string first = worker.Call("a", "part.x", kAt);
  const int pid = worker.pid();
  EXPECT_EQ(first, "a from " + std::to_string(pid));
  EXPECT_EQ(worker.Call("b", "part.x", kAt), "b from " + std::to_string(pid));
  try {
    worker.Call("crash", "part.x", kAt);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kPrefix + "the importer crashed (SIGSEGV)");
  }
  EXPECT_EQ(worker.pid(), 0);
  const std::string again = worker.Call("c", "part.x", kAt);
  EXPECT_NE(worker.pid(), pid);
  EXPECT_EQ(again, "c from " + std::to_string(worker.pid()));
}

ImportedScene TwoNodeScene() {
  ImportedScene scene;
  scene.nodes.resize(2);
  scene.nodes[0].name = "root";
  scene.nodes[1].name = "arm";
  scene.nodes[1].parent = 0;
  scene.nodes[1].T_PN(0, 3) = 5.0;
  scene.nodes[1].meshes = {0};
  ImportedMesh mesh;
  mesh.name = "tri";
  mesh.triangles = true;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2};
  scene.meshes.push_back(mesh);
  return scene;
}

TEST(DecodeImportAnswer, RoundTrips) {
  const ImportedScene back = DecodeImportAnswer(EncodeImportedScene(TwoNodeScene()), "part.x", kAt);
  ASSERT_EQ(back.nodes.size(), 2u);
  EXPECT_EQ(back.nodes[1].name, "arm");
  EXPECT_EQ(back.nodes[0].children, std::vector<std::uint32_t>{1});
  EXPECT_EQ(back.nodes[1].T_PN(0, 3), 5.0);
  ASSERT_EQ(back.meshes.size(), 1u);
  EXPECT_EQ(back.meshes[0].positions[1], Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(back.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

std::string DecodeFailure(const std::string& answer) {
  try {
    DecodeImportAnswer(answer, "part.x", kAt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DecodeImportAnswer, AFailureAnswerIsTheMessage) {
  EXPECT_EQ(DecodeFailure(EncodeImportFailure("file holds no mesh")), "s.toml:3:8: error: part.x: file holds no mesh");
}

TEST(DecodeImportAnswer, EveryTruncationAndAnyTrailingByteIsMalformed) {
  const std::string answer = EncodeImportedScene(TwoNodeScene());
  for (std::size_t n = 0; n < answer.size(); ++n) {
    EXPECT_EQ(DecodeFailure(answer.substr(0, n)).rfind(kPrefix + "the importer's answer is malformed (", 0), 0u) << n;
  }
  EXPECT_EQ(DecodeFailure(answer + "x"), kPrefix + "the importer's answer is malformed (bytes after the end)");
}

TEST(DecodeImportAnswer, CountsBeyondTheBytesAndForwardParentsAreMalformed) {
  ImportedScene scene = TwoNodeScene();
  std::string answer = EncodeImportedScene(scene);
  // the node count (after magic, kind, unit flag and an empty refused list) claims 2^60 nodes
  answer[4 + 1 + 1 + 8 + 7] = 0x10;
  EXPECT_EQ(DecodeFailure(answer), kPrefix + "the importer's answer is malformed (the nodes count 1152921504606846978 "
                                             "exceeds the answer)");
  scene.nodes[1].parent = 1;  // its own parent: a cycle
  EXPECT_EQ(DecodeFailure(EncodeImportedScene(scene)),
            kPrefix + "the importer's answer is malformed (node 1 has parent 1)");
}

// MeshFile::Read on files that assimp reads, but that a rule of ours refuses

std::string ReadFailure(const std::string& path) {
  try {
    MeshFile::Read(path, kAt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFileBoundary, ANodeTreeDeeperThanTheLimitIsRefused) {
  const std::string path = (Scratch() / "deep.gltf").string();
  testing::WriteBytes(path, testing::DeepGltf(static_cast<int>(kMaxNodeDepth) + 1));
  EXPECT_EQ(ReadFailure(path), "s.toml:3:8: error: " + path + ": mesh import failed: node tree deeper than 1000");
  // at the limit, it reads
  testing::WriteBytes(path, testing::DeepGltf(static_cast<int>(kMaxNodeDepth)));
  EXPECT_EQ(MeshFile::Read(path, kAt)->NodeNames().size(), kMaxNodeDepth);
}

TEST(MeshFileBoundary, ABufferThatIsADeviceIsRefused) {
  // a private character device (/dev/zero's numbers) in a scratch folder, never the real /dev
  const std::filesystem::path dir = Scratch();
  const std::string device = (dir / "zero.bin").string();
  ASSERT_EQ(::mknod(device.c_str(), S_IFCHR | 0600, makedev(1, 5)), 0);
  const std::string path = (dir / "device.gltf").string();
  testing::WriteBytes(path, testing::DeepGltf(1, "zero.bin"));
  EXPECT_EQ(ReadFailure(path), "s.toml:3:8: error: " + path +
                                   ": mesh import failed: GLTF: could not open referenced file \"zero.bin\" "
                                   "(zero.bin is a character device; only regular files are read)");
}

TEST(MeshFileBoundary, AnObjMaterialLibraryThatIsAFifoIsSkippedWithAWarning) {
  const std::filesystem::path dir = Scratch();
  testing::MakeFifo(dir / "part.mtl");
  const std::string path = (dir / "part.obj").string();
  testing::WriteBytes(path, testing::ObjWithMtllib("part.mtl"));
  std::vector<std::string> warnings;
  TriangleMesh mesh;
  {
    const ScopedWarningSink sink([&](const std::string& w) { warnings.push_back(w); });
    mesh = ImportMesh(path, kAt);
  }
  EXPECT_EQ(mesh.triangle_count(), 1u);
  EXPECT_EQ(warnings, std::vector<std::string>{"s.toml:3:8: warning: " + path +
                                               ": skipped a file it names: part.mtl is a FIFO (only regular files are read)"});
}

}  // namespace
}  // namespace unfurl
