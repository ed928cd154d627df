// Reading and writing part meshes through assimp: the one place assimp is included.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"

namespace unfurl {

// Which part of a file a mesh is taken from, and how.
struct MeshSelection {
  // a node's name: only its subtree, in the node's own frame (its own transform left out, its
  // children's composed); empty: the whole file, from its root, root transform included
  std::string node;
  SourceLoc node_loc;         // blamed when the node is not in the file
  double mm_per_unit = 1.0;   // the file's length unit: 1 mm, 10 cm, 1000 m, 25.4 in
  // normals are generated, with this crease angle, for meshes that have none and for STL (whose
  // normals are one per facet); a file's own per-vertex normals are kept
  double crease_deg = 30.0;
};

// One mesh file parsed by assimp (in a child process; what comes back is plain data), kept so that
// several parts can take nodes of it without parsing it again.
class MeshFile {
 public:
  // Reads the file at `path` (any format assimp reads). `memory_bytes` bounds the memory the import
  // may need (0: what the machine has available now). Throws InputError at `blame` (the scene line
  // that named the file), the message naming the path:
  //   "<path>: cannot open mesh file", "<path>: mesh file is empty",
  //   a header whose declared sizes the file cannot hold or the memory cannot (assets/mesh_precheck.h),
  //   "<path>: mesh import failed: <assimp's text>" (corrupt, truncated, indices out of range),
  //   and, as assimp runs in a child process (assets/mesh_import_boundary.h), "<path>: mesh import
  //   failed: the importer crashed (SIGSEGV)", "...: timed out after 30 s", "...: needs more than
  //   N MiB", "...: node tree deeper than 1000", "...(buffer.bin is a FIFO; only regular files are read)".
  // A file the import names and can do without (an OBJ's mtllib) that is not a regular file is
  // skipped with a warning at `blame`. Throws SystemError if memory runs out all the same, or no
  // child process can be started.
  static std::unique_ptr<MeshFile> Read(const std::string& path, const SourceLoc& blame,
                                        std::uint64_t memory_bytes = 0);
  ~MeshFile();
  MeshFile(const MeshFile&) = delete;
  MeshFile& operator=(const MeshFile&) = delete;

  const std::string& path() const;
  // every node's name, depth first in the file's order (unnamed nodes left out)
  std::vector<std::string> NodeNames() const;

  // The triangles of the selection flattened into one mesh in frame M (the node's frame, or the
  // file's root frame), millimetres: node transforms composed, every mesh of every node, winding
  // turned where a transform mirrors. Degenerate triangles are dropped with a warning at `blame`:
  //   "<path>: dropped N degenerate triangles (zero area or a repeated vertex) of T".
  // Throws InputError at `blame` (or at selection.node_loc for node errors), naming the path:
  //   "<path>: no node named 'x'; did you mean 'y'? (the file's nodes: a, b, c)",
  //   "<path>: N nodes are named 'x'; 'node' must pick one",
  //   "<path>: file holds no mesh" / "<path>: node 'x' holds no mesh",
  //   "<path>: file holds no triangles" (only points or lines, or every triangle degenerate),
  //   "<path>: mesh 'm' vertex V is not finite (x, y, z)",
  //   "<path>: mesh 'm' face F uses vertex I, but the mesh has V vertices".
  TriangleMesh Extract(const MeshSelection& selection, const SourceLoc& blame) const;

 private:
  struct Impl;
  explicit MeshFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Reads one file and extracts `selection` from it: MeshFile::Read then Extract.
TriangleMesh ImportMesh(const std::string& path, const SourceLoc& blame,
                        const MeshSelection& selection = MeshSelection{});

// Encodes one mesh as binary glTF 2.0 (.glb) with assimp's exporter. Deterministic bytes.
// Throws SystemError if assimp's exporter fails.
std::vector<std::uint8_t> ExportGlb(const TriangleMesh& mesh);

}  // namespace unfurl
