// The importer's boundary: a mesh file is parsed in a child process with bounded memory, time and
// open files, and its result comes back through a pipe as plain data that the parent checks as
// untrusted input. Whatever assimp does inside (crash, abort, hang, blow-up) ends as an InputError.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {

// what one import may use by default: address space beyond what the process already maps (the
// smaller of this and the memory available), wall-clock time, descriptors, and any one file's size
constexpr std::uint64_t kImportMemoryCapBytes = std::uint64_t{8} << 30;
constexpr std::uint64_t kImportMemoryFloorBytes = std::uint64_t{64} << 20;
constexpr double kImportTimeS = 30.0;
constexpr double kImportSecondsPerMiB = 1.0;  // and this much more for each MiB of the file
constexpr int kImportOpenFiles = 64;
constexpr std::uint64_t kImportFileCapBytes = std::uint64_t{4} << 30;
// the deepest node tree an import may return (each level is a frame the file composes)
constexpr std::size_t kMaxNodeDepth = 1000;

struct ImportLimits {
  std::uint64_t memory_bytes = kImportMemoryCapBytes;  // address space the child may add
  double time_s = kImportTimeS;                        // wall clock, from a request to its answer
  int open_files = kImportOpenFiles;                   // descriptors the child may hold
};

// One node of an imported file, in depth-first order: every node's parent comes before it.
struct ImportedNode {
  std::string name;
  Eigen::Matrix4d T_PN = Eigen::Matrix4d::Identity();  // the node in its parent's frame
  std::int32_t parent = -1;                            // index of the parent; -1 for the root
  std::vector<std::uint32_t> children;                 // indices, in the file's order (rebuilt)
  std::vector<std::uint32_t> meshes;                   // indices into ImportedScene::meshes, unchecked
};

// One mesh as the file holds it, in the file's units; indices unchecked.
struct ImportedMesh {
  std::string name;
  bool triangles = false;                    // has triangles (else only points or lines)
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;      // empty, or one per position
  std::vector<std::uint32_t> indices;        // three a triangle
};

struct ImportedScene {
  std::vector<ImportedNode> nodes;  // [0] the root; empty: the file has no root node
  std::vector<ImportedMesh> meshes;
  bool root_is_unit = false;        // COLLADA: the root's transform converts to metres
  std::vector<std::string> refused;  // files the importer asked for and was refused, with why
};

// The child's answer: a scene, or the text of a failure (what follows "<path>: " in the message).
std::string EncodeImportedScene(const ImportedScene& scene);
std::string EncodeImportFailure(const std::string& text);

// Decodes a child's answer, checked as untrusted (every length and count against the bytes left,
// parents before children). Throws InputError at `blame`: "<path>: <text>" for a failure answer,
// "<path>: mesh import failed: the importer's answer is malformed (<what>)" for one that does not parse.
ImportedScene DecodeImportAnswer(const std::string& answer, const std::string& path, const SourceLoc& blame);

// A child process that runs `body` on each request, under `limits`: forked at the first Call and
// kept for the next ones (one fork a run, not one a file: on this project's machines each fork
// costs the parent a page fault for every page it writes after), started again after a failure.
// The child's stdin and stdout are /dev/null; its stderr is kept for the message. The child is a
// fork without exec, so start it while the process has one thread (unfurl loads its parts before
// any thread starts: the GL context and the frame writer come after); in a process with more,
// glibc keeps malloc and stdio usable in the child, and a lock held by another thread would end
// as the time limit, never a hang. Not thread-safe: one Call at a time.
class IsolatedWorker {
 public:
  using Body = std::function<std::string(const std::string& request)>;
  IsolatedWorker(Body body, const ImportLimits& limits);
  ~IsolatedWorker();  // ends the child
  IsolatedWorker(const IsolatedWorker&) = delete;
  IsolatedWorker& operator=(const IsolatedWorker&) = delete;

  // The child's answer to `request`, within limits.time_s of wall clock. Throws InputError at
  // `blame`, "<path>: mesh import failed: " and
  //   "the importer crashed (SIGSEGV)" (or with its last stderr line: "(SIGABRT: ai_assert failure ...)"),
  //   "timed out after 30 s", "needs more than N MiB", "the importer failed (exit N)";
  // the child is gone after any of these. SystemError if no child can be started.
  // `time_s` > 0 replaces limits.time_s for this call.
  std::string Call(const std::string& request, const std::string& path, const SourceLoc& blame, double time_s = 0);

  const ImportLimits& limits() const { return limits_; }
  int pid() const { return pid_; }  // 0 while no child runs

 private:
  void Start(const std::string& path);
  void Stop();
  Body body_;
  ImportLimits limits_;
  std::uint64_t budget_ = 0;  // what memory_bytes came to under the process's own limit
  int pid_ = 0;
  int socket_ = -1;  // requests out, answers in
  int stderr_ = -1;
};

// Runs `body` once in a child of its own under `limits` (an IsolatedWorker for one Call).
std::string RunIsolated(const std::function<std::string()>& body, const ImportLimits& limits,
                        const std::string& path, const SourceLoc& blame);

}  // namespace unfurl
