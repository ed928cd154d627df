// One run's part meshes: each mesh file parsed by assimp once, however many parts take nodes of it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "assets/mesh_io.h"

namespace unfurl {

// What one part asks of a mesh file.
struct MeshRequest {
  std::string path;         // resolved against the scene file's folder
  SourceLoc file_loc;       // the scene line that names the file: blamed for its errors
  MeshSelection selection;  // node, units, crease

  // the same for two requests exactly when they give the same mesh: (file, node, units, crease)
  std::string Key() const;
};

class MeshCache {
 public:
  // `memory_bytes` bounds each file's import (0: what the machine has available at the time)
  explicit MeshCache(std::uint64_t memory_bytes = 0) : memory_bytes_(memory_bytes) {}

  // The requested mesh, from the file parsed at the first request that names it (the same file by
  // another spelling of its path counts as the same). Throws what MeshFile::Read and
  // MeshFile::Extract throw.
  TriangleMesh Build(const MeshRequest& request);

  // how many files assimp has parsed
  std::size_t files_parsed() const { return files_.size(); }

 private:
  std::uint64_t memory_bytes_;
  std::map<std::string, std::unique_ptr<MeshFile>> files_;  // by canonical path
};

}  // namespace unfurl
